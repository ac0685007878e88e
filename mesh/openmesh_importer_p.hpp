// Reading a PLY or OFF stream through OpenMesh's readers into a verbatim record.
//
// The importer behind this records every add_vertex and add_face call in order and builds no
// half-edge mesh, so OpenMesh cannot drop or reorder anything. OpenMesh's readers are not
// hardened against bad input: callers must pre-scan the bytes first (see read_ply.cpp).
#pragma once

#include <string>
#include <string_view>

#include "mesh/mesh_file.hpp"

namespace sightline {

// Runs OpenMesh's reader for `extension` ("ply" or "off") on `bytes`, which must stay alive and
// unchanged for the call. Returns positions and faces exactly as OpenMesh reported them (format
// left empty); OpenMesh reads coordinates as float. Throws Error(FileFormat, subject, ...) with
// OpenMesh's own messages when its reader fails. Serialised by a lock: OpenMesh's readers are
// singletons with per-file state, and its error stream is global.
MeshData read_with_openmesh(std::string_view bytes, const std::string& extension, const std::string& subject);

}  // namespace sightline
