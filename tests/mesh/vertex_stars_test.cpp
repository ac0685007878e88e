// certified_vertex_stars: a certified star never passes through itself (CGAL's
// does_self_intersect on thousands of random stars, gentle to wildly folded), the stars of
// smooth closed meshes are certified, and open, pinched or twice-wound stars are not.
#include "mesh/vertex_stars_p.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

#include "mesh/generated_scenes.hpp"
#include "tests/mesh/cgal_self_intersection.hpp"

namespace sightline {
namespace {

using testing::cgal_self_intersects;

struct Star {
  std::vector<glm::dvec3> vertices;  // the centre first, then the ring
  std::vector<Triangle> triangles;   // (centre, ring i, ring i + 1), closed round
};

// A star round vertex 0 whose ring goes round `turns` times, each step turning by a random angle
// (backwards now and then when `folds`), at random radii and heights up to `height`.
Star random_star(std::mt19937& random, int size, int turns, bool folds, double height) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> steps(static_cast<std::size_t>(size));
  double total = 0.0;
  for (double& s : steps) total += s = 0.2 + unit(random);
  Star star;
  star.vertices.push_back(glm::dvec3(0.0));
  double angle = 0.0;
  for (int i = 0; i < size; ++i) {
    double step = steps[static_cast<std::size_t>(i)] / total * 6.283185307179586 * turns;
    if (folds && unit(random) < 0.15) step = -step;
    angle += step;
    const double radius = 0.5 + unit(random);
    star.vertices.push_back({radius * std::cos(angle), radius * std::sin(angle), height * (2.0 * unit(random) - 1.0)});
  }
  for (int i = 0; i < size; ++i)
    star.triangles.push_back({0, static_cast<std::uint32_t>(1 + i), static_cast<std::uint32_t>(1 + (i + 1) % size)});
  return star;
}

TEST(VertexStars, ACertifiedStarNeverPassesThroughItself) {
  std::mt19937 random(11);
  int certified = 0, intersecting = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int size = 3 + trial % 9, turns = trial % 17 == 0 ? 2 : 1;
    const bool folds = trial % 3 == 0;
    const double height = std::array{0.05, 0.5, 2.0, 8.0}[static_cast<std::size_t>(trial % 4)];
    const Star star = random_star(random, size, turns, folds, height);
    const bool is_certified = certified_vertex_stars(star.vertices, star.triangles)[0] != 0;
    const bool passes_through = cgal_self_intersects(star.vertices, star.triangles);
    if (is_certified) {
      EXPECT_FALSE(passes_through) << "trial " << trial;
    }
    certified += is_certified;
    intersecting += passes_through;
  }
  EXPECT_GT(certified, 1000);    // the certificate is useful...
  EXPECT_GT(intersecting, 300);  // ...and was tried on stars that do pass through themselves
}

TEST(VertexStars, SmoothClosedMeshesAreCertifiedAlmostEverywhere) {
  const Scene sphere = make_uv_sphere(24, 48);
  const std::vector<std::uint8_t> certified = certified_vertex_stars(sphere.vertices, sphere.triangles);
  std::size_t count = 0;
  for (const std::uint8_t c : certified) count += c;
  EXPECT_GE(count, sphere.vertices.size() - 2);  // the poles may be too crowded (48 wedges each)
}

TEST(VertexStars, OpenPinchedAndTwiceWoundStarsAreNotCertified) {
  std::mt19937 random(3);
  Star twice = random_star(random, 10, 2, false, 0.0);  // flat, round twice: overlapping
  EXPECT_EQ(certified_vertex_stars(twice.vertices, twice.triangles)[0], 0);
  Star open = random_star(random, 8, 1, false, 0.1);
  open.triangles.pop_back();  // a boundary vertex: the star is open
  EXPECT_EQ(certified_vertex_stars(open.vertices, open.triangles)[0], 0);
  // Two stars sharing the centre (a pinch): each goes round once, together twice.
  Star pinch = random_star(random, 6, 1, false, 0.1);
  const Star other = random_star(random, 6, 1, false, 0.1);
  const auto offset = static_cast<std::uint32_t>(pinch.vertices.size() - 1);
  pinch.vertices.insert(pinch.vertices.end(), other.vertices.begin() + 1, other.vertices.end());
  for (Triangle t : other.triangles) pinch.triangles.push_back({0, t[1] + offset, t[2] + offset});
  EXPECT_EQ(certified_vertex_stars(pinch.vertices, pinch.triangles)[0], 0);
  // A repeated index, and a collinear (degenerate) wedge.
  Star repeated = random_star(random, 5, 1, false, 0.1);
  repeated.triangles[0][2] = repeated.triangles[0][1];
  EXPECT_EQ(certified_vertex_stars(repeated.vertices, repeated.triangles)[0], 0);
  Star flat = random_star(random, 5, 1, false, 0.0);
  flat.vertices[2] = 2.0 * flat.vertices[1];  // ring 1 and 2 in line with the centre
  EXPECT_EQ(certified_vertex_stars(flat.vertices, flat.triangles)[0], 0);
}

}  // namespace
}  // namespace sightline
