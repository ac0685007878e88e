// pixel_ray_coverage and pixel_centre_near_segment against an independent oracle: the pixel-centre
// ray and every quantity computed directly in GMP rationals (gmpxx), on random triangles, triangles
// with an edge exactly through a pixel centre, centres a few ulps off an edge, and hits at the clip
// planes; look-at and calibrated (off-centre) cameras.
#include "core/exact_predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>
#include <random>

#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using Q = mpq_class;
Q fraction(long numerator, long denominator) {
  Q q(numerator, denominator);
  q.canonicalize();
  return q;
}
struct QV {
  Q x, y, z;
};
QV qv(const glm::dvec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
QV operator-(const QV& a, const QV& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QV operator+(const QV& a, const QV& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
QV operator*(const QV& a, const Q& s) { return {a.x * s, a.y * s, a.z * s}; }
Q dot(const QV& a, const QV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QV cross(const QV& a, const QV& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// The ray through the centre of pixel (x, y), with forward component 1, in rationals.
QV centre_ray(const ViewTransform& v, int x, int y) {
  const Q ndc_x = fraction(2 * x + 1, v.width) - 1, ndc_y = 1 - fraction(2 * y + 1, v.height);
  return qv(v.forward) + qv(v.right) * Q((ndc_x - Q(v.shift_x)) / Q(v.scale_x)) + qv(v.up) * Q((ndc_y - Q(v.shift_y)) / Q(v.scale_y));
}

RayCoverage oracle_coverage(const ViewTransform& v, int x, int y, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const QV d = centre_ray(v, x, y), e = qv(v.eye), ea = qv(a) - e, eb = qv(b) - e, ec = qv(c) - e;
  const int s0 = sgn(dot(cross(ea, eb), d)), s1 = sgn(dot(cross(eb, ec), d)), s2 = sgn(dot(cross(ec, ea), d));
  if (!(s0 >= 0 && s1 >= 0 && s2 >= 0) && !(s0 <= 0 && s1 <= 0 && s2 <= 0)) return RayCoverage::Outside;
  const QV n = cross(qv(b) - qv(a), qv(c) - qv(a));
  const Q denominator = dot(n, d);
  if (denominator == 0) return RayCoverage::Outside;
  const Q depth = dot(n, ea) / denominator;  // d . forward = 1
  if (depth < Q(v.near) || depth > Q(v.far)) return RayCoverage::Outside;
  return (s0 == 0 || s1 == 0 || s2 == 0 || depth == Q(v.near) || depth == Q(v.far)) ? RayCoverage::OnBoundary
                                                                                    : RayCoverage::Inside;
}

// Points on the centre ray of pixel (x, y) at depth t, exactly, when the ray's components are dyadic.
glm::dvec3 on_centre_ray(const ViewTransform& v, int x, int y, double t) {
  const QV d = centre_ray(v, x, y), p = qv(v.eye) + d * Q(t);
  return {p.x.get_d(), p.y.get_d(), p.z.get_d()};
}

// A camera at the origin looking down -Z with a 90-degree field of view on a power-of-two image:
// its centre rays have dyadic components, so points on them are exact doubles.
Camera dyadic_camera(double shift) {
  Camera c;
  c.eye = {0, 0, 0};
  c.target = {0, 0, -1};
  c.width = c.height = 16;
  c.near = 0.5;
  c.far = 64;
  if (shift != 0.0) c.pinhole = Pinhole{8.0, 8.0, 8.0 + shift, 8.0 - shift, PixelCenters::Half};
  else c.fov_y_deg = 90.0;
  return c;
}

TEST(PixelRayPredicates, CoverageMatchesRationalsOnRandomAndExactlyDegenerateTriangles) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pixel(0, 15), ulps(-2, 2);
  int boundary = 0, inside = 0, outside = 0;
  for (const double shift : {0.0, 2.0}) {
    const ViewTransform view = make_view_transform(dyadic_camera(shift));
    for (int i = 0; i < 1500 * testing::test_scale(); ++i) {
      const int x = pixel(rng), y = pixel(rng);
      glm::dvec3 a, b, c;
      switch (i % 4) {
        case 0:  // random
          a = {unit(rng) * 8, unit(rng) * 8, -4 + unit(rng) * 3};
          b = {unit(rng) * 8, unit(rng) * 8, -4 + unit(rng) * 3};
          c = {unit(rng) * 8, unit(rng) * 8, -4 + unit(rng) * 3};
          break;
        case 1: {  // an edge exactly through the centre ray
          const glm::dvec3 p = on_centre_ray(view, x, y, 4.0), u{0.25 * unit(rng), 0.5, 0.125};
          a = p + u;
          b = p - u;
          c = p + glm::dvec3{unit(rng), unit(rng), 0.5 * unit(rng)};
          break;
        }
        case 2: {  // ... then a vertex moved a few ulps off it
          const glm::dvec3 p = on_centre_ray(view, x, y, 2.0), u{0.5, 0.25 * unit(rng), 0.25};
          a = p + u;
          b = p - u;
          b.x = std::nextafter(b.x, ulps(rng) > 0 ? 1e9 : -1e9);
          c = p + glm::dvec3{unit(rng), unit(rng), 0.5 * unit(rng)};
          break;
        }
        default: {  // a triangle through the near or far plane exactly at the centre ray
          const double t = i % 8 == 3 ? view.near : view.far;
          const glm::dvec3 p = on_centre_ray(view, x, y, t), q = on_centre_ray(view, x, y, t * 0.5);
          a = p + glm::dvec3{0.5, 0, 0};
          b = p + glm::dvec3{-0.25, 0.5, 0};
          c = q + glm::dvec3{unit(rng), -0.5, unit(rng)};
          if (i % 3 == 0) c = (a + b) * 0.5 + glm::dvec3{0, 0, 1};  // and the near point is on an edge
        }
      }
      const RayCoverage expected = oracle_coverage(view, x, y, a, b, c);
      ASSERT_EQ(pixel_ray_coverage(view, x, y, a, b, c), expected) << "case " << i << " shift " << shift;
      boundary += expected == RayCoverage::OnBoundary;
      inside += expected == RayCoverage::Inside;
      outside += expected == RayCoverage::Outside;
    }
  }
  EXPECT_GT(boundary, 300);  // the degenerate constructions really are degenerate
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 300);
}

// The squared distance from the centre to the projection of the part of ab within the depth range.
bool oracle_near_segment(const ViewTransform& v, int x, int y, const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
  const QV e = qv(v.eye), f = qv(v.forward);
  QV p0 = qv(a), p1 = qv(b);
  const Q d0 = dot(p0 - e, f), d1 = dot(p1 - e, f);
  Q lo = 0, hi = 1;
  for (const auto& [plane, above] : {std::pair{Q(v.near), true}, std::pair{Q(v.far), false}}) {
    const Q s0 = above ? d0 - plane : plane - d0, s1 = above ? d1 - plane : plane - d1;
    if (s0 < 0 && s1 < 0) return false;
    if (s0 < 0) lo = std::max(lo, Q(s0 / (s0 - s1)));
    if (s1 < 0) hi = std::min(hi, Q(s0 / (s0 - s1)));
  }
  if (lo > hi) return false;
  const auto project = [&](const QV& p) {
    const QV r = p - e;
    const Q w = dot(r, f);
    return std::pair<Q, Q>{Q((dot(r, qv(v.right)) * Q(v.scale_x) / w + Q(v.shift_x) + 1) * fraction(v.width, 2)),
                           Q((1 - dot(r, qv(v.up)) * Q(v.scale_y) / w - Q(v.shift_y)) * fraction(v.height, 2))};
  };
  const auto [x0, y0] = project(p0 + (p1 - p0) * lo);
  const auto [x1, y1] = project(p0 + (p1 - p0) * hi);
  const Q px = fraction(2 * x + 1, 2), py = fraction(2 * y + 1, 2), ex = x1 - x0, ey = y1 - y0, fx = px - x0, fy = py - y0;
  const Q length2 = ex * ex + ey * ey, along = fx * ex + fy * ey;
  Q distance2;
  if (length2 == 0 || along <= 0) distance2 = fx * fx + fy * fy;
  else if (along >= length2) distance2 = (px - x1) * (px - x1) + (py - y1) * (py - y1);
  else distance2 = (fx * ey - fy * ex) * (fx * ey - fy * ex) / length2;
  return distance2 <= Q(tolerance) * Q(tolerance);
}

TEST(PixelRayPredicates, NearSegmentMatchesRationalsAtAndAroundTheTolerance) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pixel(0, 15);
  int near = 0, far = 0;
  for (const double shift : {0.0, 2.0}) {
    const ViewTransform view = make_view_transform(dyadic_camera(shift));
    for (int i = 0; i < 1500 * testing::test_scale(); ++i) {
      const int x = pixel(rng), y = pixel(rng);
      const double tolerance = std::ldexp(1.0, -(1 + i % 12));
      // A segment at depth 4 offset sideways from the centre ray by about the tolerance (2 px per
      // unit at depth 4 on this camera): vertical on screen, it is exactly the tolerance away every
      // fifth case, a hair nearer or farther in the others; every third case it is oblique.
      const glm::dvec3 p = on_centre_ray(view, x, y, 4.0);
      const double offset = (i % 5 == 0 ? 1.0 : 1.0 + 1e-12 * unit(rng)) * tolerance * 0.5 * (i % 2 ? 1 : -1);
      const glm::dvec3 u = i % 3 == 0 ? glm::dvec3{unit(rng), unit(rng), 0.25 * unit(rng)} : glm::dvec3{0, unit(rng), 0};
      glm::dvec3 a = p + glm::dvec3{offset, 0, 0} + u, b = p + glm::dvec3{offset, 0, 0} - u;
      if (i % 7 == 0) a = p + glm::dvec3{unit(rng) * 8, unit(rng) * 8, -unit(rng) * 6};  // anywhere, even behind the eye
      const bool expected = oracle_near_segment(view, x, y, a, b, tolerance);
      ASSERT_EQ(pixel_centre_near_segment(view, x, y, a, b, tolerance), expected) << "case " << i << " shift " << shift;
      (expected ? near : far) += 1;
    }
  }
  EXPECT_GT(near, 200);
  EXPECT_GT(far, 200);
}


// sign(t_b - t_a) along the exact centre ray; 0 when the ray is parallel to either plane.
int oracle_nearer(const ViewTransform& v, int x, int y, const PlanePoints& a, const PlanePoints& b) {
  const QV d = centre_ray(v, x, y), e = qv(v.eye);
  const auto parameter = [&](const PlanePoints& p, Q& t) {
    const QV n = cross(qv(p[1]) - qv(p[0]), qv(p[2]) - qv(p[0]));
    const Q dn = dot(n, d);
    if (dn == 0) return false;
    t = dot(n, qv(p[0]) - e) / dn;
    return true;
  };
  Q ta, tb;
  if (!parameter(a, ta) || !parameter(b, tb)) return 0;
  return sgn(Q(tb - ta));
}

TEST(PixelRayPredicates, NearerPlaneMatchesRationalsOnTiesNearTiesAndFarFromTheOrigin) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> pixel(0, 15);
  // A level-like camera far from the origin, calibrated off-centre, beside the dyadic ones.
  Camera far_camera;
  far_camera.eye = {1335.25, 212.5, -803.75};
  far_camera.target = far_camera.eye + glm::dvec3{0.3, -0.1, 1.0};
  far_camera.width = far_camera.height = 16;
  far_camera.near = 0.5;
  far_camera.far = 4000;
  far_camera.pinhole = Pinhole{9.5, 8.25, 7.0, 9.0, PixelCenters::Integer};
  int ties = 0, a_first = 0, b_first = 0;
  const Camera cameras[] = {dyadic_camera(0.0), dyadic_camera(2.0), far_camera};
  for (int which = 0; which < 3; ++which) {
    const ViewTransform view = make_view_transform(cameras[which]);
    const bool dyadic = which < 2;
    for (int i = 0; i < 1500 * testing::test_scale(); ++i) {
      const int x = pixel(rng), y = pixel(rng);
      const glm::dvec3 d = view.pixel_ray_direction(x, y);
      const auto around = [&](double t, double size) {
        const glm::dvec3 c = view.eye + d * t;
        return PlanePoints{c + size * glm::dvec3{unit(rng), unit(rng), unit(rng)}, c + size * glm::dvec3{unit(rng), unit(rng), unit(rng)},
                           c + size * glm::dvec3{unit(rng), unit(rng), unit(rng)}};
      };
      PlanePoints a, b;
      switch (i % 5) {
        case 0:  // two small triangles near the ray at similar depths
          a = around(3.0, 0.3), b = around(3.0 + 0.01 * unit(rng), 0.3);
          break;
        case 1:  // the same plane through other points of it
          a = around(2.0, 1.0);
          b = {a[1], a[2], a[0]};
          if (i % 2) b = {a[0], a[0] + (a[1] - a[0]) * 0.5, a[0] + (a[2] - a[0]) * 0.25};
          break;
        case 2:  // both through one point of the (dyadic) centre ray: a tie at the centre
          if (!dyadic) {
            a = around(10.0, 1.0), b = around(10.0, 1.0);
            break;
          }
          {
            const glm::dvec3 p = on_centre_ray(view, x, y, 4.0);
            a = {p, p + glm::dvec3{unit(rng), unit(rng), unit(rng)}, p + glm::dvec3{unit(rng), unit(rng), unit(rng)}};
            b = {p, p + glm::dvec3{unit(rng), unit(rng), unit(rng)}, p + glm::dvec3{unit(rng), unit(rng), unit(rng)}};
          }
          break;
        case 3: {  // ... then one vertex a few ulps off
          a = around(4.0, 0.5);
          b = {a[0], a[1], a[2]};
          b[2].z = std::nextafter(std::nextafter(b[2].z, 1e9), 1e9);
          break;
        }
        default:  // anywhere, large and small
          a = around(1.0 + 5.0 * std::abs(unit(rng)), 3.0), b = around(1.0 + 5.0 * std::abs(unit(rng)), 0.01);
      }
      const int expected = oracle_nearer(view, x, y, a, b);
      ASSERT_EQ(nearer_plane_along_pixel_ray(view, x, y, a, b), expected) << "case " << i;
      (expected == 0 ? ties : expected > 0 ? a_first : b_first) += 1;
    }
  }
  EXPECT_GT(ties, 300);
  EXPECT_GT(a_first, 300);
  EXPECT_GT(b_first, 300);
}

}  // namespace
}  // namespace sightline
