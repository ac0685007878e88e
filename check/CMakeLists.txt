# check/ — the per-pixel visibility check: exact classification of a frame against the Embree
# reference (edge, depth tie, error), the colour check for translucency, view sets, diff images.
sightline_layer(check
  SOURCES
    check_results.cpp
    certified_reference.cpp
    check_views.cpp
    color_comparison.cpp
    diff_image.cpp
    external_frame_check.cpp
    frame_comparison.cpp
    pixel_classifier.cpp
    plane_samples.cpp
    stored_depth.cpp
  DEPS fmt::fmt TBB::tbb)
