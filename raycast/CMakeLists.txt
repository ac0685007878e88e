# sightline::raycast — the Embree 3 primary-ray caster (Embree stays private to this folder).
sightline_layer(raycast
  SOURCES
    all_hits.cpp
    embree_device.cpp
    ray_caster.cpp
    ray_range.cpp
    supersample_raycast.cpp
  DEPS embree fmt::fmt TBB::tbb)
