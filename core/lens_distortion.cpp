#include "core/lens_distortion.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include <sightline/error.hpp>

namespace sightline {
namespace {

struct Radial {
  double value, derivative;  // radial(r^2) and d radial / d(r^2)
};

// The OpenCV model's rational radial factor and its derivative in r^2.
Radial opencv_radial(const Distortion& d, double r2) {
  const double r4 = r2 * r2, r6 = r4 * r2;
  const double a = 1.0 + d.k1 * r2 + d.k2 * r4 + d.k3 * r6, b = 1.0 + d.k4 * r2 + d.k5 * r4 + d.k6 * r6;
  const double da = d.k1 + 2.0 * d.k2 * r2 + 3.0 * d.k3 * r4, db = d.k4 + 2.0 * d.k5 * r2 + 3.0 * d.k6 * r4;
  return {a / b, (da * b - a * db) / (b * b)};
}

// Kannala-Brandt: the distorted angle a_d of the angle a off axis, and d a_d / d a.
Radial fisheye_angle(const Distortion& d, double a) {
  const double a2 = a * a, a4 = a2 * a2, a6 = a4 * a2, a8 = a4 * a4;
  return {a * (1.0 + d.k1 * a2 + d.k2 * a4 + d.k3 * a6 + d.k4 * a8),
          1.0 + 3.0 * d.k1 * a2 + 5.0 * d.k2 * a4 + 7.0 * d.k3 * a6 + 9.0 * d.k4 * a8};
}

std::optional<glm::dvec2> undistort_opencv(const Distortion& d, glm::dvec2 target) {
  glm::dvec2 p = target;
  const double tolerance = 1e-14 * std::max(1.0, std::abs(target.x) + std::abs(target.y));
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double x = p.x, y = p.y, r2 = x * x + y * y;
    const Radial radial = opencv_radial(d, r2);
    // distort_normalized(d, p) - target, with the radial factor already at hand.
    const glm::dvec2 residual(x * radial.value + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x) - target.x,
                              y * radial.value + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y - target.y);
    if (std::abs(residual.x) + std::abs(residual.y) <= tolerance) return p;
    // The Jacobian of distort_normalized at p.
    const double dxx = radial.value + 2.0 * x * x * radial.derivative + 2.0 * d.p1 * y + 6.0 * d.p2 * x;
    const double dxy = 2.0 * x * y * radial.derivative + 2.0 * d.p1 * x + 2.0 * d.p2 * y;
    const double dyy = radial.value + 2.0 * y * y * radial.derivative + 6.0 * d.p1 * y + 2.0 * d.p2 * x;
    const double det = dxx * dyy - dxy * dxy;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return std::nullopt;
    p -= glm::dvec2(dyy * residual.x - dxy * residual.y, dxx * residual.y - dxy * residual.x) / det;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  }
  return std::nullopt;
}

std::optional<glm::dvec2> undistort_fisheye(const Distortion& d, glm::dvec2 target) {
  const double rd = std::hypot(target.x, target.y);
  if (rd < 1e-300) return target;
  // Solve a_d(a) = rd for the angle a off axis, then r = tan(a).
  double a = std::min(rd, 1.5);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Radial f = fisheye_angle(d, a);
    const double step = (f.value - rd) / f.derivative;
    if (!std::isfinite(step)) return std::nullopt;
    a = std::clamp(a - step, 0.0, 0.5 * std::numbers::pi * (1.0 - 1e-12));
    if (std::abs(step) <= 1e-15 * std::max(1.0, a)) {
      const double r = std::tan(a);
      return target * (r / rd);
    }
  }
  return std::nullopt;
}

// The largest distorted normalized radius among the image's corners (pixel corners, in the Half
// convention where the image spans [0, width] x [0, height]).
double corner_radius(const Camera& camera) {
  const Pinhole k = pinhole_of(camera, PixelCenters::Half);
  double largest = 0.0;
  for (const double u : {0.0, double(camera.width)})
    for (const double v : {0.0, double(camera.height)}) largest = std::max(largest, std::hypot((u - k.cx) / k.fx, (v - k.cy) / k.fy));
  return largest;
}

}  // namespace

const char* distortion_model_name(Distortion::Model model) {
  return model == Distortion::Model::Fisheye ? "fisheye" : "opencv";
}

glm::dvec2 distort_normalized(const Distortion& d, glm::dvec2 p) {
  const double x = p.x, y = p.y, r2 = x * x + y * y;
  if (d.model == Distortion::Model::Fisheye) {
    const double r = std::sqrt(r2);
    // As cv2.fisheye: no division at the axis.
    const double scale = r > 1e-8 ? fisheye_angle(d, std::atan(r)).value / r : 1.0;
    return p * scale;
  }
  const double radial = opencv_radial(d, r2).value;
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x), y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

std::optional<glm::dvec2> undistort_normalized(const Distortion& d, glm::dvec2 distorted) {
  return d.model == Distortion::Model::Fisheye ? undistort_fisheye(d, distorted) : undistort_opencv(d, distorted);
}

void validate_distortion(const Camera& camera, const std::string& subject) {
  const Distortion& d = *camera.distortion;
  for (const double c : {d.k1, d.k2, d.k3, d.k4, d.k5, d.k6, d.p1, d.p2})
    if (!std::isfinite(c)) throw Error(ErrorKind::InvalidArgument, subject, "the distortion has a non-finite coefficient");
  if (d.model == Distortion::Model::Fisheye && (d.k5 != 0.0 || d.k6 != 0.0 || d.p1 != 0.0 || d.p2 != 0.0))
    throw Error(ErrorKind::InvalidArgument, subject, "the fisheye model has the coefficients k1..k4 only");
  const double reach = corner_radius(camera) * (1.0 + 1e-9);
  // Walk outwards from the axis: the distorted radius must keep increasing until it passes the
  // image's farthest corner, or two rays would meet in one pixel (the image folds).
  if (d.model == Distortion::Model::Fisheye) {
    for (double a = 0.0;; a += 1e-4) {
      if (a >= 0.5 * std::numbers::pi)
        throw Error(ErrorKind::InvalidArgument, subject,
                    "the fisheye image reaches 90 degrees off axis or more: not supported yet");
      const Radial f = fisheye_angle(d, a);
      if (!(f.derivative > 0.0))
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("the fisheye distortion folds the image: its angle stops increasing {:.4g} degrees off "
                                "axis, inside the image", a * 180.0 / std::numbers::pi));
      if (f.value >= reach) break;
    }
  } else {
    for (double r = 0.0;; r += 2e-4 * std::max(1.0, r)) {
      if (r > 1e4)
        throw Error(ErrorKind::InvalidArgument, subject, "the distortion does not reach the image's corners");
      const Radial radial = opencv_radial(d, r * r);
      // d(r radial(r^2)) / dr; the rational factor's denominator must keep its sign too.
      const double slope = radial.value + 2.0 * r * r * radial.derivative;
      if (!(slope > 0.0) || !(radial.value > 0.0))
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("the distortion folds the image: its radius stops increasing at r = {:.4g} (X/Z, Y/Z "
                                "units), inside the image",
                                r));
      if (r * radial.value >= reach) break;
    }
  }
  // Every border pixel's centre must undistort (tangential terms can still fold a corner).
  const Pinhole k = pinhole_of(camera, PixelCenters::Half);
  const auto check = [&](int x, int y) {
    const glm::dvec2 distorted(((x + 0.5) - k.cx) / k.fx, ((y + 0.5) - k.cy) / k.fy);
    const auto p = undistort_normalized(d, distorted);
    if (!p) throw Error(ErrorKind::InvalidArgument, subject, fmt::format("the distortion cannot be inverted at pixel ({}, {})", x, y));
  };
  for (int x = 0; x < camera.width; ++x) check(x, 0), check(x, camera.height - 1);
  for (int y = 0; y < camera.height; ++y) check(0, y), check(camera.width - 1, y);
}

}  // namespace sightline
