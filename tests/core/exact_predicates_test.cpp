// The filtered predicates against CGAL's exact kernel: the filter is never wrong when it decides,
// the exact fallbacks agree, and every enclosing box holds its exact point.
#include <gtest/gtest.h>

#include <random>

#include "core/exact_predicates.hpp"
#include <sightline/error.hpp>
#include "tests/bsp/exact_oracle.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::bsp {
namespace {

using testing::EPlane;
using testing::EPoint;
using testing::exact_point;

int epeck_orientation(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  // CGAL's orientation is the sign of det[b - a, c - a, d - a], the convention of orient3d.
  return static_cast<int>(CGAL::orientation(exact_point(a), exact_point(b), exact_point(c), exact_point(d)));
}

// Points on, near and far from planes, at several scales and offsets; many land exactly on them.
struct Case {
  glm::dvec3 a, b, c, p;
};

std::vector<Case> hard_cases(unsigned seed, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Case> cases;
  for (int i = 0; i < count; ++i) {
    const double offset = (i % 3 == 0) ? 1e6 : (i % 3 == 1) ? 0.0 : 3.7;
    const double scale = std::pow(10.0, -(i % 7));
    const glm::dvec3 o(offset, -offset, offset);
    const glm::dvec3 a = o + scale * glm::dvec3(u(rng), u(rng), u(rng)), b = o + scale * glm::dvec3(u(rng), u(rng), u(rng)),
                     c = o + scale * glm::dvec3(u(rng), u(rng), u(rng));
    // p = a + s (b - a) + t (c - a), rounded: on the plane or within rounding of it.
    const double s = u(rng), t = u(rng);
    glm::dvec3 p = a + s * (b - a) + t * (c - a);
    if (i % 5 == 0) p += scale * 1e-13 * glm::dvec3(u(rng), u(rng), u(rng));
    if (i % 11 == 0) p = b;
    if (i % 13 == 0) p = 0.5 * (a + b);  // on the plane exactly when the sum does not round
    cases.push_back({a, b, c, p});
  }
  return cases;
}

TEST(ExactGeometry, FilterIsNeverWrongWhenItDecidesAndOrient3dIsExact) {
  std::size_t decided = 0, zero = 0;
  for (const Case& k : hard_cases(1, 4000 * testing::test_scale())) {
    const int exact = epeck_orientation(k.a, k.b, k.c, k.p);
    const FilteredPlane plane = make_filtered_plane({k.a, k.b, k.c});
    const int filtered = filtered_side(plane, k.p, 0.0);
    if (filtered != kUndecided) {
      ++decided;
      EXPECT_EQ(filtered, exact);
    }
    PredicateStats stats;
    EXPECT_EQ(side_of_point(plane, k.p, stats), exact);
    EXPECT_EQ(orient3d(k.a, k.b, k.c, k.p), exact);
    EXPECT_EQ(orient3d_exact(k.a, k.b, k.c, k.p), exact);
    EXPECT_EQ(stats.exact, filtered == kUndecided ? 1u : 0u);
    zero += exact == 0;
  }
  EXPECT_GT(decided, 1000u);
  EXPECT_GT(zero, 100u) << "the cases should include points exactly on their planes";
}

TEST(ExactGeometry, BoxFilterHoldsForEveryPointOfTheBox) {
  // A box whose corners lie on both sides of the plane must stay undecided.
  const FilteredPlane plane = make_filtered_plane({glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)});
  EXPECT_EQ(filtered_side(plane, {0.3, 0.3, 1e-9}, 0.0), 1);
  EXPECT_EQ(filtered_side(plane, {0.3, 0.3, 1e-9}, 2e-9), kUndecided);
  EXPECT_EQ(filtered_side(plane, {0.3, 0.3, -1e-3}, 1e-6), -1);
  EXPECT_EQ(filtered_side(plane, {0.3, 0.3, 1.0}, HUGE_VAL), kUndecided);
}

// Three random planes through double points, sometimes nearly parallel.
std::array<PlanePoints, 4> random_planes(std::mt19937_64& rng, int i) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto point = [&] { return glm::dvec3(u(rng), u(rng), u(rng)); };
  std::array<PlanePoints, 4> planes;
  for (auto& p : planes) p = {point(), point(), point()};
  if (i % 4 == 0) {
    // Nearly parallel second plane: the first one tilted by about 1e-10.
    planes[1] = {planes[0][0] + glm::dvec3(0, 0, 1e-10), planes[0][1], planes[0][2] + glm::dvec3(1e-10, 0, 0)};
  }
  if (i % 4 == 1) planes[3] = {planes[0][0], planes[1][0], planes[2][0]};  // query through defining points
  return planes;
}

TEST(ExactGeometry, PlaneIntersectionSideAndBoxMatchTheExactKernel) {
  std::mt19937_64 rng(5);
  int exact_boxes = 0;
  for (int i = 0; i < 600 * testing::test_scale(); ++i) {
    const auto planes = random_planes(rng, i);
    const auto meet = CGAL::intersection(testing::exact_plane(planes[0]), testing::exact_plane(planes[1]),
                                         testing::exact_plane(planes[2]));
    const EPoint* x = meet ? boost::get<EPoint>(&*meet) : nullptr;
    ASSERT_NE(x, nullptr);
    const int expected = static_cast<int>(testing::exact_plane(planes[3]).oriented_side(*x));
    EXPECT_EQ(side_of_plane_intersection(planes[0], planes[1], planes[2], planes[3]), expected) << i;
    const VertexBox box = enclose_plane_intersection(planes[0], planes[1], planes[2]);
    exact_boxes += box.exact_fallback;
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(CGAL::abs((*x)[a] - box.center[a]), box.radius) << i << " axis " << a;
      EXPECT_LT(box.radius, 1e-6 * (1.0 + std::abs(box.center[a])));
    }
  }
  EXPECT_GT(exact_boxes, 0) << "nearly parallel planes should need the exact construction";
}

TEST(ExactGeometry, DependentPlanesAreAnInternalError) {
  const PlanePoints p{glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
  const PlanePoints q{glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 1), glm::dvec3(0, 1, 1)};  // parallel to p
  const PlanePoints r{glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 1, 0)};
  EXPECT_THROW(side_of_plane_intersection(p, q, r, r), InternalError);
  EXPECT_THROW(enclose_plane_intersection(p, q, r), InternalError);
}

TEST(ExactGeometry, CollinearIsExact) {
  EXPECT_TRUE(collinear({0, 0, 0}, {1, 1, 1}, {3, 3, 3}));
  EXPECT_TRUE(collinear({1, 2, 3}, {1, 2, 3}, {5, 5, 5}));
  EXPECT_FALSE(collinear({0, 0, 0}, {1, 1, 1}, {3, 3, std::nextafter(3.0, 4.0)}));
  // 0.1 + 0.2 != 0.3 in doubles: these three are not collinear exactly.
  EXPECT_FALSE(collinear({0, 0, 0}, {0.1, 0.2, 0}, {0.3, 0.1 + 0.2 + 0.3, 0}));
}

}  // namespace
}  // namespace sightline::bsp
