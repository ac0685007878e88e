sightline_test_executable(mesh
  SOURCES
    bad_input_test.cpp
    camera_json_test.cpp
    camera_test.cpp
    corrupt_input_test.cpp
    mesh_file_test.cpp
    mesh_report_test.cpp
    read_obj_test.cpp
    read_off_test.cpp
    read_ply_test.cpp
    read_stl_test.cpp
    scene_hash_test.cpp
    scene_loader_test.cpp
    shared_meshes_test.cpp
    triangulate_test.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)
