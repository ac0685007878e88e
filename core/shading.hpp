// Flat Lambert shading with a head light, shared by every renderer so colours derive from ids.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include <sightline/frame.hpp>

namespace sightline {

// Linear RGB of primitive `id` lit by a light at the eye: mesh colour * (ambient + diffuse *
// |cos|), with cos between the face normal and the direction to the eye (two-sided, so visible
// back faces of open meshes are lit too). Degenerate triangles get the ambient term.
glm::vec3 shade_primitive(const Scene& scene, std::uint32_t id, const glm::dvec3& eye);

// Linear [0, 1] -> 8-bit sRGB.
std::uint8_t linear_to_srgb8(float linear);

// Fills frame.color from frame.id: shaded, opaque, linear RGB; kBackground where there is no hit.
void resolve_colors(const Scene& scene, const Camera& camera, Frame& frame);

// The same colours as resolve_colors, bit for bit, computed on all threads (TBB, rows split
// among tasks) with a small per-task cache of shaded ids: neighbouring pixels mostly show the
// same triangle. frame.color must already have frame.pixel_count() entries.
void resolve_colors_parallel(const Scene& scene, const Camera& camera, Frame& frame);

}  // namespace sightline
