// The test patterns of `sightline aliasing`, as geometry the renderers draw (white surfaces over
// the background): a binary zone plate, whose local frequency grows linearly with the radius, and
// a rotated checkerboard on a ground plane in perspective, whose frequency grows to the horizon.
#pragma once

#include <string>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace sightline::app {

struct AliasingScene {
  std::string name;
  Scene scene;
  Camera camera;
};

// The zone plate sign(cos(k r^2)) on the square [-1, 1]^2 seen face on by an almost orthographic
// size x size camera, with k chosen so that the local frequency at r = 1 (the middle of each image
// side) is edge_cycles_per_pixel; white rings as 512-segment polygons. Precondition: size >= 16.
AliasingScene zone_plate_scene(int size, double edge_cycles_per_pixel);

// Unit squares of a checkerboard rotated by 30 degrees on the plane y = 0, seen from 1 unit above
// it towards the horizon with a 60 degree field of view, size x size.
AliasingScene checkerboard_scene(int size);

}  // namespace sightline::app
