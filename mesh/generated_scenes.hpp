// Generated scenes of any size for benchmarks and tests: closed tessellated spheres (depth
// complexity ~2) and soups of large overlapping triangles (depth complexity grows with the count).
// Deterministic.
#pragma once

#include <cstddef>
#include <string>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace sightline {

// A closed UV sphere of radius 1 at the origin, wound counter-clockwise from outside: `rings`
// bands of latitude (>= 3) and `segments` of longitude (>= 3), one vertex per pole,
// 2 segments (rings - 1) triangles.
Scene make_uv_sphere(int rings, int segments);

// A UV sphere of about `triangles` triangles (rings and 2 rings segments).
Scene make_sphere_scene(std::size_t triangles);

// `triangles` random triangles, each about a fifth of the view across, in a slab in front of the
// camera: about triangles / 25 layers cover each pixel on average.
Scene make_soup_scene(std::size_t triangles, unsigned seed = 1);

// A camera that frames the generated scenes (both fit in the unit sphere).
Camera generated_scene_camera(int width, int height);

}  // namespace sightline
