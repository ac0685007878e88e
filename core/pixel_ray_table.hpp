// The pixel-centre ray directions of a view, bit for bit as ViewTransform::pixel_ray_direction
// computes them, for one vector sum per pixel instead of four divisions: pixel_ray_direction is
// forward + right s(x) + up t(y) evaluated left to right, so forward + right s(x) is kept per
// column and up t(y) per row. A distorted view keeps no table (each direction is a Newton solve),
// nor does an orthographic one (every direction is forward).
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "core/view_transform.hpp"

namespace sightline {

class PixelRayTable {
 public:
  explicit PixelRayTable(const ViewTransform& view);

  // Pixel (x, y) inside the view's image.
  glm::dvec3 operator()(int x, int y) const {
    return columns_.empty() ? view_.pixel_ray_direction(x, y) : columns_[static_cast<std::size_t>(x)] + rows_[static_cast<std::size_t>(y)];
  }

 private:
  ViewTransform view_;
  std::vector<glm::dvec3> columns_, rows_;
};

}  // namespace sightline
