# sightline::mesh — scene input: mesh files (OpenMesh for PLY), scene and camera JSON, reports.
sightline_layer(mesh
  SOURCES
    camera_fit.cpp
    camera_json.cpp
    json_read.cpp
    mesh_file.cpp
    mesh_report.cpp
    openmesh_importer_p.cpp
    read_file.cpp
    read_obj.cpp
    read_off.cpp
    read_ply.cpp
    read_stl.cpp
    scene_builder.cpp
    scene_hash.cpp
    scene_limits.cpp
    scene_loader.cpp
    triangulate.cpp
  DEPS fmt::fmt nlohmann_json::nlohmann_json OpenMeshCore)
