// Which pixels a BSP fragment keeps of its triangle's, for the painter (bsp/render_painter.hpp):
// the pixel box its corners project to, the chords of its lineage as tests on pixel centres
// (decided once for a whole box where they can be), and the loop that applies them to a set-up
// triangle's covered pixels.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <limits>

#include <sightline/camera.hpp>

#include "bsp/bsp_tree.hpp"
#include "core/view_transform.hpp"
#include "raster/fixed_point.hpp"
#include "raster/rasterize_triangle.hpp"
#include "raster/triangle_setup.hpp"

namespace sightline::bsp::detail {

// One chord of a lineage as a screen-space test: the pixel is on the fragment's side when
// (a + b * px + c * py >= 0) == front, with (px, py) the pixel centre.
struct ChordTest {
  double a = 0.0, b = 0.0, c = 0.0;
  bool front = false;

  bool keeps(double px, double py) const { return ((a + b * px) + c * py >= 0.0) == front; }
};

// The test of a chord for the fragments of triangle t seen from the view. The plane through the
// eye and the chord's line, with normal N = (point - eye) x direction, separates the rays that hit
// t's plane on the front side of the splitter from those that hit the back side: front exactly
// when -sigma * N . d >= 0, where d is the pixel ray direction and sigma the side of t's plane the
// eye is on (the chord has the front on its left seen from t's front). N . d is affine in the
// pixel centre, and the coefficients depend on (chord, triangle, view) only, so every fragment of
// t on either side of the cut computes bit-identical values.
inline ChordTest chord_test(const Chord& chord, bool front, double sigma, const ViewTransform& view) {
  if (view.orthographic) {
    // Parallel rays o + t forward: the plane through the chord's line parallel to them, normal
    // N = forward x direction (the limit of the eye's plane as the eye recedes along -forward),
    // separates the rays by their origin: front exactly when -sigma N . (o - point) >= 0, with
    // o(px, py) = eye + right (2 px / W - 1) / scale_x + up (1 - 2 py / H) / scale_y.
    const glm::dvec3 m = glm::cross(view.forward, chord.direction) * -sigma;
    const double across = glm::dot(m, view.right) / view.scale_x, upward = glm::dot(m, view.up) / view.scale_y;
    return {glm::dot(m, view.eye - chord.point) - across + upward, 2.0 * across / view.width, -2.0 * upward / view.height,
            front};
  }
  const glm::dvec3 n = glm::cross(chord.point - view.eye, chord.direction) * -sigma;
  // d(px, py) = forward + right * (u - shift_x) / scale_x + up * (v - shift_y) / scale_y,
  // u = 2 px / W - 1, v = 1 - 2 py / H.
  const double along = glm::dot(n, view.forward), across = glm::dot(n, view.right) / view.scale_x,
               upward = glm::dot(n, view.up) / view.scale_y;
  return {along - across * (1.0 + view.shift_x) + upward * (1.0 - view.shift_y), 2.0 * across / view.width,
          -2.0 * upward / view.height, front};
}

// The pixel rectangle a fragment can cover: its corners projected, one pixel of margin (far more
// than the chord tests and snapping can move a boundary). Returns false when that cannot be
// trusted (a corner at or behind the eye plane, or a loose corner), and the triangle's own
// bounds should be used.
struct PixelBox {
  int min_x, max_x, min_y, max_y;
};

inline bool fragment_pixel_box(const Tree& tree, const Fragment& f, const ViewTransform& view, PixelBox& box) {
  double lo_x = HUGE_VAL, hi_x = -HUGE_VAL, lo_y = HUGE_VAL, hi_y = -HUGE_VAL;
  const double focal = 0.5 * std::max(view.width * view.scale_x, view.height * view.scale_y);
  for (std::uint32_t k = f.first_corner; k < f.first_corner + f.corner_count; ++k) {
    const FragmentCorner& c = tree.corners[k];
    const ClipPoint p = view.to_clip(c.point);
    if (!(p.depth > 0.5 * view.near)) return false;  // depth is w itself for a pinhole
    // A loose corner (nearly parallel planes) could sit noticeably off its centre on screen.
    if (static_cast<double>(c.radius) * 4.0 * focal > 0.25 * p.w) return false;
    const double x = (p.x / p.w + 1.0) * 0.5 * view.width, y = (1.0 - p.y / p.w) * 0.5 * view.height;
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  // Pixel i's centre is i + 0.5.
  const auto clamp_index = [](double v) { return static_cast<int>(std::clamp(v, -2.0, double(kMaxImageSide) + 2.0)); };
  box = {clamp_index(std::floor(lo_x - 1.5)), clamp_index(std::ceil(hi_x + 0.5)), clamp_index(std::floor(lo_y - 1.5)),
         clamp_index(std::ceil(hi_y + 0.5))};
  return true;
}

// What a chord test says over a box of pixel centres. The computed value (a + b px) + c py lies
// within margin = 2 eps (|a| + |b| max |px| + |c| max |py|) of the exact affine value at every
// centre of the box, and the exact value lies between its values at the four corners. So when the
// computed corner values all exceed 2 margin, every centre computes a positive value (and all
// fall below -2 margin: a negative one), and the test has one answer over the box: the same
// answer per pixel would give, since the fragments on both sides of the cut evaluate the same
// expression.
enum class BoxVerdict { AllPixels, NoPixel, PerPixel };

inline BoxVerdict test_over_box(const ChordTest& test, const PixelBox& box) {
  const double x0 = box.min_x + 0.5, x1 = box.max_x + 0.5, y0 = box.min_y + 0.5, y1 = box.max_y + 0.5;
  const auto value = [&](double px, double py) { return (test.a + test.b * px) + test.c * py; };
  const double v00 = value(x0, y0), v10 = value(x1, y0), v01 = value(x0, y1), v11 = value(x1, y1);
  const double margin = 2.0 * std::numeric_limits<double>::epsilon() *
                        (std::abs(test.a) + std::abs(test.b) * std::max(std::abs(x0), std::abs(x1)) +
                         std::abs(test.c) * std::max(std::abs(y0), std::abs(y1)));
  const double lo = std::min({v00, v10, v01, v11}), hi = std::max({v00, v10, v01, v11});
  if (lo > 2.0 * margin) return test.front ? BoxVerdict::AllPixels : BoxVerdict::NoPixel;
  if (hi < -2.0 * margin) return test.front ? BoxVerdict::NoPixel : BoxVerdict::AllPixels;
  return BoxVerdict::PerPixel;
}

// Calls visit(x, y, e0, e1, e2) for the pixels of rows [t.min_y, t.max_y] that the piece covers
// and that lie on the fragment's side of every chord, as for_each_covered_run with the chord tests
// would. A piece at most kMaskWidth pixels wide (most of them: the tree cuts triangles into small
// fragments) is tested a whole row at a time without branches into a bit mask (coverage and chord
// tests both depend on the pixel in ways no predictor follows), and only the kept pixels are
// visited. A wider one finds each row's run in closed form: three divisions a row pay for
// themselves beyond that width (a 200,000-needle fan's frame was 10-15% slower with 32).
inline constexpr int kMaskWidth = 16;

// Adds the covered pixels of the box (before the chord tests) to `covered_pixels`.
template <class Visit>
void for_each_kept_pixel(const raster::TriangleSetup& t, const raster::ScreenMapping& mapping, const ChordTest* tests,
                         std::uint32_t test_count, std::uint64_t& covered_pixels, Visit&& visit) {
  const int width = t.max_x - t.min_x + 1;
  if (width > kMaskWidth) {
    raster::for_each_covered_run(t, mapping, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      ++covered_pixels;
      const double px = x + 0.5, py = y + 0.5;
      for (std::uint32_t c = 0; c < test_count; ++c)
        if (!tests[c].keeps(px, py)) return;
      visit(x, y, e0, e1, e2);
    });
    return;
  }
  const std::int64_t step = std::int64_t{1} << mapping.subpixel_bits;
  const std::int64_t s0 = t.a[0] * step, s1 = t.a[1] * step, s2 = t.a[2] * step;
  const std::int64_t px0 = raster::sample_x(t.min_x, mapping);
  for (int y = t.min_y; y <= t.max_y; ++y) {
    const std::int64_t py_fixed = raster::sample_y(y, mapping);
    const std::int64_t r0 = t.edge(0, px0, py_fixed), r1 = t.edge(1, px0, py_fixed), r2 = t.edge(2, px0, py_fixed);
    std::uint32_t covered = 0, covered_count = 0;
    std::int64_t e0 = r0, e1 = r1, e2 = r2;
    for (int i = 0; i < width; ++i, e0 += s0, e1 += s1, e2 += s2) {
      const auto in = static_cast<std::uint32_t>((e0 >= t.bias[0]) & (e1 >= t.bias[1]) & (e2 >= t.bias[2]));
      covered |= in << i;
      covered_count += in;
    }
    if (covered == 0) continue;
    covered_pixels += covered_count;
    std::uint32_t kept = covered;
    const double py = y + 0.5;
    for (std::uint32_t c = 0; c < test_count; ++c) {
      std::uint32_t side = 0;
      for (int i = 0; i < width; ++i) side |= static_cast<std::uint32_t>(tests[c].keeps(t.min_x + i + 0.5, py)) << i;
      kept &= side;
    }
    for (; kept != 0; kept &= kept - 1) {
      const int i = std::countr_zero(kept);
      visit(t.min_x + i, y, r0 + s0 * i, r1 + s1 * i, r2 + s2 * i);
    }
  }
}

}  // namespace sightline::bsp::detail
