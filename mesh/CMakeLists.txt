# sightline::mesh — scene input: mesh files (OpenMesh for PLY), glTF (tinygltf), scene and camera
# JSON, reports.
sightline_layer(mesh
  SOURCES
    camera_fit.cpp
    camera_json.cpp
    generated_scenes.cpp
    gltf_accessor_p.cpp
    gltf_container_p.cpp
    gltf_primitive_p.cpp
    gltf_scene_p.cpp
    json_read.cpp
    mesh_file.cpp
    mesh_report.cpp
    openmesh_importer_p.cpp
    read_file.cpp
    read_gltf.cpp
    read_obj.cpp
    read_off.cpp
    read_ply.cpp
    read_stl.cpp
    scene_builder.cpp
    scene_bytes.cpp
    scene_hash.cpp
    scene_limits.cpp
    scene_loader.cpp
    scene_validate.cpp
    tinygltf_impl.cpp
    transform_check.cpp
    triangulate.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json OpenMeshCore sightline_tinygltf_headers)
