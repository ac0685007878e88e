// Deterministic camera sets for checks: N viewpoints spread evenly on a sphere around the scene.
#pragma once

#include <cstdint>
#include <vector>

#include <sightline/bounds.hpp>
#include <sightline/camera.hpp>

namespace sightline::check {

// N cameras on a Fibonacci sphere around the bounds, each looking at the centre from the distance
// that frames the bounding sphere (as frame_bounds does), clip planes fitted to the bounds.
// The same N always gives the same cameras. Precondition: n >= 1, bounds not empty.
std::vector<Camera> sphere_views(const Bounds& bounds, int n, int width, int height, double fov_y_deg = 45.0);

// Camera i of those n, alone: a survey of millions of views makes each when it runs it.
// Precondition: i < n.
Camera sphere_view(const Bounds& bounds, std::uint64_t i, std::uint64_t n, int width, int height, double fov_y_deg = 45.0);

}  // namespace sightline::check
