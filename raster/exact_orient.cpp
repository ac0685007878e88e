#include "raster/exact_orient.hpp"

#include <cmath>
#include <gmpxx.h>

#include "mesh/error.hpp"

namespace sightline::raster {
namespace {

// Shewchuk's bound for a 3x3 determinant of differences (Robust Adaptive Floating-Point
// Geometric Predicates, 1997: o3derrboundA = (7 + 56 eps) eps), rounded up to 8 eps.
constexpr double kErrorBound = 8.0 * 0x1p-53;

int exact_sign(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const mpq_class ax(a.x), ay(a.y), az(a.z);
  const mpq_class ux = mpq_class(b.x) - ax, uy = mpq_class(b.y) - ay, uz = mpq_class(b.z) - az;
  const mpq_class vx = mpq_class(c.x) - ax, vy = mpq_class(c.y) - ay, vz = mpq_class(c.z) - az;
  const mpq_class wx = mpq_class(d.x) - ax, wy = mpq_class(d.y) - ay, wz = mpq_class(d.z) - az;
  const mpq_class det = ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx);
  return sgn(det);
}

}  // namespace

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d, OrientStats* stats) {
  if (stats) ++stats->calls;
  // A repeated point makes the determinant exactly zero: common (shared vertices), and the
  // filter below could never decide it.
  if (d == a || d == b || d == c || a == b || a == c || b == c) return 0;
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  const double m0 = vy * wz, m1 = vz * wy, m2 = vz * wx, m3 = vx * wz, m4 = vx * wy, m5 = vy * wx;
  const double det = ux * (m0 - m1) + uy * (m2 - m3) + uz * (m4 - m5);
  const double permanent = std::abs(ux) * (std::abs(m0) + std::abs(m1)) + std::abs(uy) * (std::abs(m2) + std::abs(m3)) +
                           std::abs(uz) * (std::abs(m4) + std::abs(m5));
  const double bound = kErrorBound * permanent;
  if (det > bound) return 1;
  if (det < -bound) return -1;
  if (stats) ++stats->exact_fallbacks;
  // GMP cannot take NaN or infinity (it raises SIGFPE); those are a caller's bug.
  for (const glm::dvec3* p : {&a, &b, &c, &d})
    SL_CHECK(std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->z));
  return exact_sign(a, b, c, d);
}

}  // namespace sightline::raster
