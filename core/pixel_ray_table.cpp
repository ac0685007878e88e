#include "core/pixel_ray_table.hpp"

namespace sightline {

PixelRayTable::PixelRayTable(const ViewTransform& view) : view_(view) {
  if (view.distortion || view.orthographic) return;  // each direction a Newton solve, or all forward
  // The same expressions, in the same order, as pixel_ray_direction and ndc_ray_direction (the
  // build has no floating-point contraction, so each rounds the same way).
  columns_.resize(static_cast<std::size_t>(view.width));
  rows_.resize(static_cast<std::size_t>(view.height));
  for (int x = 0; x < view.width; ++x) {
    const double ndc_x = (2.0 * (x + 0.5)) / view.width - 1.0;
    columns_[static_cast<std::size_t>(x)] = view.forward + view.right * ((ndc_x - view.shift_x) / view.scale_x);
  }
  for (int y = 0; y < view.height; ++y) {
    const double ndc_y = 1.0 - (2.0 * (y + 0.5)) / view.height;
    rows_[static_cast<std::size_t>(y)] = view.up * ((ndc_y - view.shift_y) / view.scale_y);
  }
}

}  // namespace sightline
