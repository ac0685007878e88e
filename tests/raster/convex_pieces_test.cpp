// Convex piece subtraction: the intersection and the parts of the difference tile the piece
// (areas add up, and random points fall in exactly one of them).
#include <gtest/gtest.h>
#include <cmath>
#include <random>

#include "raster/convex_pieces.hpp"
#include "core/pixel_filter.hpp"

namespace sightline::raster {
namespace {

bool contains(const ConvexPiece& p, glm::dvec2 q) {
  if (p.n < 3) return false;
  for (std::uint32_t i = 0; i < p.n; ++i) {
    const glm::dvec2 a = p.v[i], b = p.v[(i + 1) % p.n];
    if ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x) < 0.0) return false;
  }
  return true;
}

TEST(ConvexPieces, SquareMinusTriangleTilesTheSquare) {
  const ConvexPiece square = square_piece(0.0, 0.0, 1.0);
  const std::vector<glm::dvec2> tri{{0.2, 0.1}, {1.5, 0.4}, {0.3, 0.9}};
  std::vector<ConvexPiece> rest;
  const ConvexPiece inside = subtract_convex(square, tri.data(), tri.size(), 0.0, rest);
  EXPECT_GE(rest.size(), 2u);
  double total = inside.area();
  for (const ConvexPiece& p : rest) total += p.area();
  EXPECT_NEAR(total, 1.0, 1e-15);
  EXPECT_NEAR(inside.area(), intersect_convex(square, tri.data(), tri.size()).area(), 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const glm::dvec2 q{u(rng), u(rng)};
    int hits = contains(inside, q);
    for (const ConvexPiece& p : rest) hits += contains(p, q);
    EXPECT_EQ(hits, 1) << q.x << "," << q.y;  // boundaries have measure zero; none sampled here
  }
}

TEST(ConvexPieces, DisjointPolygonLeavesThePieceWhole) {
  const ConvexPiece square = square_piece(0.0, 0.0, 1.0);
  const std::vector<glm::dvec2> far{{2.0, 0.0}, {3.0, 0.0}, {2.0, 1.0}};
  std::vector<ConvexPiece> rest;
  EXPECT_EQ(subtract_convex(square, far.data(), far.size(), 0.0, rest).n, 0u);
  ASSERT_EQ(rest.size(), 1u);
  EXPECT_EQ(rest[0].n, 4u);
  EXPECT_DOUBLE_EQ(rest[0].area(), 1.0);
}

TEST(ConvexPieces, CoveringPolygonLeavesNothing) {
  const ConvexPiece square = square_piece(0.0, 0.0, 1.0);
  const std::vector<glm::dvec2> big{{-5.0, -5.0}, {5.0, -5.0}, {0.0, 5.0}};
  std::vector<ConvexPiece> rest;
  EXPECT_DOUBLE_EQ(subtract_convex(square, big.data(), big.size(), 1e-15, rest).area(), 1.0);
  EXPECT_TRUE(rest.empty());
}

TEST(ConvexPieces, FanOfManyTrianglesAroundOneVertexKeepsPiecesSmall) {
  // 512 wedges meeting at the pixel centre (a zone plate's middle): vertices on the clip lines
  // must not pile up, and the wedges' visible areas add up to the pixel.
  std::vector<ConvexPiece> pieces{square_piece(0.0, 0.0, 1.0)}, next;
  double visible = 0.0;
  const int n = 512;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2.0 * 3.141592653589793 * i / n, a1 = 2.0 * 3.141592653589793 * (i + 1) / n;
    const std::vector<glm::dvec2> wedge{{0.5, 0.5}, {0.5 + 2 * std::cos(a0), 0.5 + 2 * std::sin(a0)}, {0.5 + 2 * std::cos(a1), 0.5 + 2 * std::sin(a1)}};
    next.clear();
    for (const ConvexPiece& p : pieces) {
      const ConvexPiece v = subtract_convex(p, wedge.data(), wedge.size(), 1e-15, next);
      visible += v.area();
      EXPECT_LE(v.n, 8u);
    }
    pieces.swap(next);
    for (const ConvexPiece& p : pieces) EXPECT_LE(p.n, 8u);
  }
  EXPECT_NEAR(visible, 1.0, 1e-12);
  EXPECT_TRUE(pieces.empty());
}

TEST(ConvexPieces, SubtractReturnsExactlyTheIntersectionOnRandomPiecesAndTriangles) {
  // The covered and missed shortcuts must give what the clips give: the visible part is
  // intersect_convex's, vertex for vertex, and a missed piece comes back whole.
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> u(-0.5, 1.5);
  int covered = 0, missed = 0, crossed = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    // A piece: the unit square cut by a random triangle (its first peeled part), or the square.
    const ConvexPiece square = square_piece(0.0, 0.0, 1.0);
    std::vector<glm::dvec2> cut{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
    if (polygon_area(cut.data(), 3) < 0.0) std::swap(cut[1], cut[2]);
    std::vector<ConvexPiece> parts;
    subtract_convex(square, cut.data(), 3, 1e-15, parts);
    const ConvexPiece piece = trial % 3 == 0 || parts.empty() ? square : parts.front();
    // A triangle of any size: small ones miss or cross, large ones cover.
    const double scale = std::pow(10.0, 2.0 * (u(rng) - 0.5));
    const glm::dvec2 c{u(rng), u(rng)};
    std::vector<glm::dvec2> tri{c + scale * glm::dvec2(u(rng), u(rng)), c + scale * glm::dvec2(u(rng), u(rng)),
                                c + scale * glm::dvec2(u(rng), u(rng))};
    if (polygon_area(tri.data(), 3) < 0.0) std::swap(tri[1], tri[2]);
    if (!(polygon_area(tri.data(), 3) > 0.0)) continue;
    std::vector<ConvexPiece> rest;
    const ConvexPiece visible = subtract_convex(piece, tri.data(), 3, 1e-15, rest);
    const ConvexPiece expected = intersect_convex(piece, tri.data(), 3);
    if (expected.n == 0 || !(expected.area() > 1e-15)) {
      ++missed;
      EXPECT_EQ(visible.n, 0u);
      ASSERT_EQ(rest.size(), 1u);
      EXPECT_EQ(rest[0].n, piece.n);
      for (std::uint32_t k = 0; k < piece.n; ++k) EXPECT_EQ(rest[0].v[k], piece.v[k]);
      continue;
    }
    rest.empty() ? ++covered : ++crossed;
    ASSERT_EQ(visible.n, expected.n) << trial;
    for (std::uint32_t k = 0; k < visible.n; ++k) EXPECT_EQ(visible.v[k], expected.v[k]) << trial;
  }
  EXPECT_GT(covered, 50);
  EXPECT_GT(missed, 50);
  EXPECT_GT(crossed, 50);
}

}  // namespace
}  // namespace sightline::raster
