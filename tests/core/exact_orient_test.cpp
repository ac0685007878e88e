#include "core/exact_predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>
#include <cmath>
#include <random>

#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

int rational_orient(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const auto q = [](double v) { return mpq_class(v); };
  const mpq_class m[3][3] = {{q(b.x) - q(a.x), q(b.y) - q(a.y), q(b.z) - q(a.z)},
                             {q(c.x) - q(a.x), q(c.y) - q(a.y), q(c.z) - q(a.z)},
                             {q(d.x) - q(a.x), q(d.y) - q(a.y), q(d.z) - q(a.z)}};
  const mpq_class det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return sgn(det);
}

TEST(ExactOrient, SignsOfASimpleTetrahedron) {
  EXPECT_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1);
  EXPECT_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -1}), -1);
  EXPECT_EQ(orient3d({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 7, 0}), 0);
}

TEST(ExactOrient, AgreesWithRationalArithmeticOnNearlyCoplanarPoints) {
  // Integer points exactly on the plane z = 3x + 5y + k, about 2^26 from the origin, so the
  // products of differences (~2^78) round in double; then d nudged by a few ulps off the plane.
  // The double determinant cannot decide these, so the filter must hand them to the exact path.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> coord(-(std::int64_t{1} << 24), std::int64_t{1} << 24);
  std::uniform_int_distribution<int> nudge(-3, 3);
  PredicateStats stats;
  int nonzero = 0;
  const int cases = 5000 * sightline::testing::test_scale();
  for (int i = 0; i < cases; ++i) {
    const auto on_plane = [&] {
      const double x = double(coord(rng)), y = double(coord(rng));
      return glm::dvec3(x, y, 3 * x + 5 * y + 12345);
    };
    const glm::dvec3 a = on_plane(), b = on_plane(), c = on_plane();
    glm::dvec3 d = on_plane();
    for (int k = nudge(rng); k != 0; k += k > 0 ? -1 : 1) d.z = std::nextafter(d.z, k > 0 ? 1e300 : -1e300);
    const int expected = rational_orient(a, b, c, d);
    ASSERT_EQ(orient3d(a, b, c, d, &stats), expected) << "case " << i;
    nonzero += expected != 0;
  }
  EXPECT_GT(stats.exact, static_cast<std::uint64_t>(cases / 2));  // the filter did defer
  EXPECT_GT(nonzero, cases / 3);                                            // and the nudges count
}

TEST(ExactOrient, RepeatedPointsAreExactlyCoplanar) {
  const glm::dvec3 a{0.1, 0.2, 0.3}, b{1e8, 3, -2}, c{-4, 5e-9, 6};
  EXPECT_EQ(orient3d(a, b, c, a), 0);
  EXPECT_EQ(orient3d(a, b, c, c), 0);
  EXPECT_EQ(orient3d(a, a, b, c), 0);
}

}  // namespace
}  // namespace sightline
