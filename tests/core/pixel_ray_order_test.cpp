// nearer_plane_along_pixel_ray against a brute-force rational oracle (the ray parameters t = N / Dn
// of both planes computed by division along the unscaled pixel-centre ray), on planes at gaps from
// 1e-3 down to a few ulps, far from the origin, and on exactly coincident planes.
#include <gtest/gtest.h>

#include <CGAL/Exact_rational.h>

#include <random>

#include "core/exact_predicates.hpp"

namespace sightline {
namespace {

using Q = CGAL::Exact_rational;
struct QV {
  Q x, y, z;
};
QV qv(const glm::dvec3& v) { return {v.x, v.y, v.z}; }
QV sub(const QV& a, const QV& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Q dot(const QV& a, const QV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QV cross(const QV& a, const QV& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// The oracle: t of each plane along eye + t d, d = forward + right ndc_x / sx + up ndc_y / sy.
int oracle(const ViewTransform& v, int x, int y, const PlanePoints& a, const PlanePoints& b) {
  const Q ndc_x = Q(2 * x + 1) / Q(v.width) - 1, ndc_y = 1 - Q(2 * y + 1) / Q(v.height);
  const QV f = qv(v.forward), r = qv(v.right), u = qv(v.up), eye = qv(v.eye);
  const Q kx = ndc_x / Q(v.scale_x), ky = ndc_y / Q(v.scale_y);
  const QV d{f.x + r.x * kx + u.x * ky, f.y + r.y * kx + u.y * ky, f.z + r.z * kx + u.z * ky};
  const auto t_of = [&](const PlanePoints& p, Q* t) {
    const QV p0 = qv(p[0]);
    const QV n = cross(sub(qv(p[1]), p0), sub(qv(p[2]), p0));
    const Q dn = dot(n, d);
    if (dn == 0) return false;
    *t = dot(n, sub(p0, eye)) / dn;
    return true;
  };
  Q ta, tb;
  if (!t_of(a, &ta) || !t_of(b, &tb)) return 0;
  return ta < tb ? 1 : ta > tb ? -1 : 0;
}

ViewTransform far_view(double offset) {
  Camera camera;
  camera.eye = glm::dvec3(offset, offset * 0.5, offset + 10.0);
  camera.target = glm::dvec3(offset, offset * 0.5, offset);
  camera.width = 64;
  camera.height = 48;
  camera.near = 0.1;
  camera.far = 100.0;
  return make_view_transform(camera);
}

// A tilted plane through (offset, offset / 2, offset + shift), by three points near the view axis.
PlanePoints tilted_plane(double offset, double shift, double tilt, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlanePoints p;
  for (glm::dvec3& v : p) {
    const double dx = 3.0 * u(rng), dy = 3.0 * u(rng);
    v = glm::dvec3(offset + dx, offset * 0.5 + dy, offset + shift + tilt * (dx - 0.5 * dy));
  }
  return p;
}

TEST(PixelRayOrder, AgreesWithRationalOracleAtEveryGap) {
  std::mt19937_64 rng(19);
  int decided = 0;
  for (double offset : {0.0, 1e6}) {
    const ViewTransform view = far_view(offset);
    for (double gap : {1e-3, 1e-6, 1e-9, 1e-12, 1e-15, 0.0}) {
      for (int k = 0; k < 20; ++k) {
        const double tilt = (k % 4) * 0.1;
        const PlanePoints a = tilted_plane(offset, 0.0, tilt, rng), b = tilted_plane(offset, -gap, tilt, rng);
        for (int y = 0; y < view.height; y += 7)
          for (int x = 0; x < view.width; x += 5) {
            ASSERT_EQ(nearer_plane_along_pixel_ray(view, x, y, a, b), oracle(view, x, y, a, b))
                << "offset " << offset << " gap " << gap << " pixel " << x << "," << y;
            ASSERT_EQ(nearer_plane_along_pixel_ray(view, x, y, b, a), -oracle(view, x, y, a, b));
            ++decided;
          }
      }
    }
  }
  EXPECT_GT(decided, 1000);
}

TEST(PixelRayOrder, ParallelPlanesOneUlpApartAreOrdered) {
  // z = offset and z = the next double below it: b is farther from an eye above.
  const double offset = 1e6;
  const ViewTransform view = far_view(offset);
  const double below = std::nextafter(offset, 0.0);
  const PlanePoints a{glm::dvec3(offset - 5, offset * 0.5 - 5, offset), glm::dvec3(offset + 5, offset * 0.5 - 5, offset),
                      glm::dvec3(offset, offset * 0.5 + 5, offset)};
  const PlanePoints b{glm::dvec3(offset - 5, offset * 0.5 - 5, below), glm::dvec3(offset + 5, offset * 0.5 - 5, below),
                      glm::dvec3(offset, offset * 0.5 + 5, below)};
  PredicateStats stats;
  for (int y = 0; y < view.height; ++y)
    for (int x = 0; x < view.width; ++x) {
      EXPECT_EQ(nearer_plane_along_pixel_ray(view, x, y, a, b, &stats), 1);
      EXPECT_EQ(nearer_plane_along_pixel_ray(view, x, y, b, a, &stats), -1);
    }
  EXPECT_EQ(stats.calls, 2u * view.width * view.height);
}

TEST(PixelRayOrder, CoincidentPlanesByOtherPointsAreEqual) {
  // The same plane through different vertices (an exact duplicate and a shared-plane neighbour).
  const ViewTransform view = far_view(1e6);
  const double o = 1e6;
  const PlanePoints a{glm::dvec3(o - 4, o * 0.5 - 4, o + 1), glm::dvec3(o + 4, o * 0.5 - 4, o - 1),
                      glm::dvec3(o, o * 0.5 + 4, o)};
  const PlanePoints b{a[1], a[2], a[0]};
  const PlanePoints c{a[0], glm::dvec3(o + 8, o * 0.5 - 4, o - 3), a[1]};  // on a's line a[0]-a[1], reversed winding
  for (int y = 0; y < view.height; y += 3)
    for (int x = 0; x < view.width; x += 3) {
      EXPECT_EQ(nearer_plane_along_pixel_ray(view, x, y, a, b), 0);
      EXPECT_EQ(nearer_plane_along_pixel_ray(view, x, y, a, c), oracle(view, x, y, a, c));
    }
}

}  // namespace
}  // namespace sightline
