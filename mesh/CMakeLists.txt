# sightline::mesh — scene input: mesh files (OpenMesh for OFF/PLY), scene and camera JSON, reports.
sightline_library(mesh
  SOURCES
    error.cpp
    camera.cpp
    camera_fit.cpp
  PUBLIC_DEPS glm::glm
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json OpenMeshCore)
