// Keeping Scene::triangle_face as meshes are appended (sightline/scene.hpp: file face ids).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include <sightline/scene.hpp>

namespace sightline {

// Records the faces of the mesh whose `mesh_triangles` triangles were just appended to the scene:
// `face_starts` as MeshData holds them (face f is indices [face_starts[f], face_starts[f + 1])),
// or empty when every face of the mesh is a triangle. Scene::triangle_face stays empty until a
// polygon arrives, so triangle-only scenes pay nothing.
void append_face_ids(Scene& scene, std::size_t mesh_triangles, std::span<const std::uint32_t> face_starts = {});

// Throws Error(InvalidArgument, subject, ...) unless Scene::triangle_face is empty or one entry
// per triangle, from 0, non-decreasing in steps of at most 1.
void validate_face_ids(const Scene& scene, const std::string& subject);

}  // namespace sightline
