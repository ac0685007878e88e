// Generated benchmark scenes of any size: closed tessellated spheres (depth complexity ~2) and
// soups of large overlapping triangles (depth complexity grows with the count). Deterministic.
#pragma once

#include <cstddef>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace sightline::bench {

// A UV sphere of about `triangles` triangles (closed, outward), radius 1 at the origin.
Scene make_sphere_scene(std::size_t triangles);

// `triangles` random triangles, each about a fifth of the view across, in a slab in front of the
// camera: about triangles / 25 layers cover each pixel on average.
Scene make_soup_scene(std::size_t triangles, unsigned seed = 1);

// A camera that frames the generated scenes (both fit in the unit sphere).
Camera generated_scene_camera(int width, int height);

}  // namespace sightline::bench
