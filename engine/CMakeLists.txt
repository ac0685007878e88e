# engine/ — the public API (include/sightline/): Renderer, Checker, BspTree, methods and statistics,
# over the layers below.
sightline_layer(engine
  SOURCES
    bsp_tree.cpp
    checker.cpp
    method.cpp
    render_methods.cpp
    renderer.cpp
    stats.cpp
    visibility.cpp
    exact_visibility.cpp
  DEPS fmt::fmt TBB::tbb)
