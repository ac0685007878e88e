# core/ — the bottom layer: errors, cameras, frames, the view transform, memory budget, clock,
# shading and compositing, sampling patterns and pixel filters, and the exact predicates (CGAL, in
# core/exact_predicates.cpp only).
sightline_layer(core
  SOURCES
    camera.cpp
    camera_intrinsics.cpp
    cgroup_memory.cpp
    composite.cpp
    error.cpp
    exact_predicates.cpp
    frame.cpp
    lens_distortion.cpp
    large_buffer.cpp
    memory_budget.cpp
    output_file.cpp
    pixel_filter.cpp
    reconstruction.cpp
    sample_pattern.cpp
    shading.cpp
    version.cpp
    view_transform.cpp
    pixel_ray_table.cpp
  DEPS fmt::fmt TBB::tbb CGAL::CGAL)
# Interval arithmetic changes the rounding mode: keep the compiler from moving arithmetic across it.
set_source_files_properties(exact_predicates.cpp PROPERTIES COMPILE_OPTIONS -frounding-math)
