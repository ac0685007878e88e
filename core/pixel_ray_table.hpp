// The pixel-centre ray directions of a view, bit for bit as ViewTransform::pixel_ray_direction
// computes them, for one vector sum per pixel instead of four divisions: pixel_ray_direction is
// forward + right s(x) + up t(y) evaluated left to right, so forward + right s(x) is kept per
// column and up t(y) per row. A distorted view reads each pixel's undistorted point from a
// LensPoints when one is given (each is otherwise a Newton solve); an orthographic one keeps no
// table (every direction is forward).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "core/view_transform.hpp"

namespace sightline {

// What a distorted view's per-pixel rays depend on: the lens, the intrinsics and the image size,
// not the pose. Whatever is made from them is kept between the frames of one calibrated camera.
struct LensKey {
  Distortion distortion;
  double scale_x = 0.0, scale_y = 0.0, shift_x = 0.0, shift_y = 0.0;
  int width = 0, height = 0;

  // Precondition: view.distortion set.
  static LensKey of(const ViewTransform& view);
  // True when `view` has a lens and this is its key.
  bool fit(const ViewTransform& view) const;
};

// A distorted view's ViewTransform::undistorted_point for every pixel, row by row.
struct LensPoints {
  LensKey key;
  std::vector<glm::dvec2> points;

  bool fit(const ViewTransform& view) const { return key.fit(view); }
};

// Precondition: view.distortion set. Computed on all threads.
LensPoints make_lens_points(const ViewTransform& view);

// `view` with `lens` attached (ViewTransform::lens), so that every undistorted point is read, not
// solved; a lens that does not fit the view (or none) leaves it as it is.
ViewTransform with_lens(ViewTransform view, std::shared_ptr<const LensPoints> lens);

// The largest |(X / Z, Y / Z)| of a pixel-centre ray of a pinhole or distorted view (0 for an
// orthographic one): the tangent of the widest ray's angle off axis. A validated lens maps the
// image one to one, so the largest is on its border, where this looks.
double widest_ray_tangent(const ViewTransform& view);

class PixelRayTable {
 public:
  // `lens`: the view's points, when they fit it (else the view's own attached ones, else a
  // distorted view solves per pixel).
  explicit PixelRayTable(const ViewTransform& view, const LensPoints* lens = nullptr);

  // Pixel (x, y) inside the view's image.
  glm::dvec3 operator()(int x, int y) const {
    if (lens_) {
      const glm::dvec2 p = lens_->points[static_cast<std::size_t>(y) * static_cast<std::size_t>(view_.width) + static_cast<std::size_t>(x)];
      return view_.forward + view_.right * p.x - view_.up * p.y;  // pixel_ray_direction's expression
    }
    return columns_.empty() ? view_.pixel_ray_direction(x, y) : columns_[static_cast<std::size_t>(x)] + rows_[static_cast<std::size_t>(y)];
  }

 private:
  ViewTransform view_;
  const LensPoints* lens_ = nullptr;
  std::vector<glm::dvec3> columns_, rows_;
};

}  // namespace sightline
