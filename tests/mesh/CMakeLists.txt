sightline_test_executable(mesh
  SOURCES
    bad_input_test.cpp
    box_pairs_test.cpp
    camera_files/camera_files_agreement_test.cpp
    camera_files/colmap_model_test.cpp
    camera_files/colmap_program_test.cpp
    camera_files/nerfstudio_transforms_test.cpp
    camera_files/open3d_camera_test.cpp
    camera_files/read_camera_file_test.cpp
    camera_json_test.cpp
    camera_test.cpp
    corrupt_input_test.cpp
    mesh_file_test.cpp
    mesh_report_test.cpp
    read_obj_test.cpp
    read_off_test.cpp
    read_ply_test.cpp
    read_gltf_bad_input_test.cpp
    read_gltf_test.cpp
    read_stl_test.cpp
    scene_arrays_test.cpp
    scene_bytes_test.cpp
    scene_camera_test.cpp
    scene_faces_test.cpp
    scene_hash_test.cpp
    scene_loader_gltf_test.cpp
    scene_loader_test.cpp
    scene_validate_test.cpp
    shared_meshes_test.cpp
    triangulate_test.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)

# gltfpack's output of shared meshes read back and drawn against the PLY originals: the z-buffer
# is the oracle, so this one links raster (and mesh_tests stays a test of mesh alone).
sightline_test_executable(gltfpack
  LABEL agreement
  SOURCES
    gltfpack_roundtrip_test.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json)

# find_self_intersection and its vertex-star certificate against CGAL's does_self_intersect: its
# own executable, since CGAL is slow to compile and the mesh library itself never sees it.
sightline_test_executable(self_intersection
  SOURCES
    self_intersection_test.cpp
    vertex_stars_test.cpp
  DEPS CGAL::CGAL TBB::tbb)
