#include "core/pixel_ray_table.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline {

LensKey LensKey::of(const ViewTransform& view) {
  return {*view.distortion, view.scale_x, view.scale_y, view.shift_x, view.shift_y, view.width, view.height};
}

bool LensKey::fit(const ViewTransform& view) const {
  return view.distortion && *view.distortion == distortion && view.scale_x == scale_x && view.scale_y == scale_y &&
         view.shift_x == shift_x && view.shift_y == shift_y && view.width == width && view.height == height;
}

LensPoints make_lens_points(const ViewTransform& view) {
  LensPoints lens{LensKey::of(view), {}};
  lens.points.resize(static_cast<std::size_t>(view.width) * static_cast<std::size_t>(view.height));
  tbb::parallel_for(tbb::blocked_range<int>(0, view.height, 4), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < view.width; ++x)
        lens.points[static_cast<std::size_t>(y) * static_cast<std::size_t>(view.width) + static_cast<std::size_t>(x)] =
            view.undistorted_point(x, y);
  });
  return lens;
}

ViewTransform with_lens(ViewTransform view, std::shared_ptr<const LensPoints> lens) {
  if (lens && lens->fit(view)) view.lens = std::move(lens);
  return view;
}

double widest_ray_tangent(const ViewTransform& view) {
  if (view.orthographic) return 0.0;
  double widest = 0.0;
  const auto look = [&](int x, int y) {
    const glm::dvec3 d = view.pixel_ray_direction(x, y);  // forward component 1
    widest = std::max(widest, std::hypot(glm::dot(d, view.right), glm::dot(d, view.up)));
  };
  for (int x = 0; x < view.width; ++x) look(x, 0), look(x, view.height - 1);
  for (int y = 0; y < view.height; ++y) look(0, y), look(view.width - 1, y);
  return widest;
}

PixelRayTable::PixelRayTable(const ViewTransform& view, const LensPoints* lens) : view_(view) {
  if (view.distortion) {
    if (lens && lens->fit(view)) lens_ = lens;
    else if (view.lens) lens_ = view.lens.get();
    return;
  }
  if (view.orthographic) return;  // every direction is forward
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
