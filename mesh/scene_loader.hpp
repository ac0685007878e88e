// Loading a scene: a scene JSON file, or a bare mesh file (one mesh, identity transform).
//
// Scene JSON (paths relative to the scene file):
//   {"meshes": [{"file": "torus.obj", "name": "torus",
//                "transform": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]     (4x4, rows as written)
//                          or {"translate": [x,y,z], "rotate_deg": [rx,ry,rz], "scale": s or [sx,sy,sz]},
//                "color": [r,g,b] (0..1), "opacity": 1.0}, ...],
//    "cameras": {"main": {camera JSON}, ...}}
// The composed transform is T * Rz * Ry * Rx * S (scale first, then rotate about X, Y, Z, then translate).
#pragma once

#include <filesystem>

#include <sightline/scene.hpp>

namespace sightline {

// Throws Error naming the scene file (or the mesh file) and the problem: JSON syntax errors with
// line and column, wrong types with the JSON path of the field, missing mesh files, and every
// error of read_mesh_file. A scene with zero triangles is an error.
Scene load_scene(const std::filesystem::path& path);

}  // namespace sightline
