sightline_test_executable(engine
  SOURCES
    bsp_tree_test.cpp
    checker_test.cpp
    exact_visibility_test.cpp
    memory_budget_test.cpp
    method_test.cpp
    renderer_test.cpp
    visibility_test.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
