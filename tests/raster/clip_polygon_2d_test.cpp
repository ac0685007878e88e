// Sutherland-Hodgman against CGAL's exact 2D Boolean intersection (Epeck kernel) on random convex
// and concave polygons and windows. CGAL stays in this one test file: it compiles slowly.
#include "raster/clip_polygon_2d.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

#include <sightline/error.hpp>
#include "tests/support/test_paths.hpp"

namespace sightline::raster {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CgalPolygon = CGAL::Polygon_2<Kernel>;
using CgalPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using Points = std::vector<glm::dvec2>;

CgalPolygon to_cgal(const Points& points) {
  CgalPolygon p;
  for (const glm::dvec2& v : points) p.push_back(Kernel::Point_2(v.x, v.y));  // doubles convert exactly
  if (p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

struct ExactIntersection {
  double area = 0.0;
  Points vertices;
  std::size_t pieces = 0;
};

ExactIntersection exact_intersection(const Points& subject, const Points& window) {
  std::vector<CgalPolygonWithHoles> pieces;
  CGAL::intersection(to_cgal(subject), to_cgal(window), std::back_inserter(pieces));
  Kernel::FT area = 0;
  ExactIntersection result;
  for (const CgalPolygonWithHoles& piece : pieces) {
    area += piece.outer_boundary().area();
    for (const auto& hole : piece.holes()) area += hole.area();  // holes are clockwise: negative area
    for (auto v = piece.outer_boundary().vertices_begin(); v != piece.outer_boundary().vertices_end(); ++v)
      result.vertices.push_back({CGAL::to_double(v->x()), CGAL::to_double(v->y())});
  }
  result.area = CGAL::to_double(area);
  result.pieces = pieces.size();
  return result;
}

double distance_to_segment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 d = b - a;
  const double t = std::clamp(((p.x - a.x) * d.x + (p.y - a.y) * d.y) / (d.x * d.x + d.y * d.y), 0.0, 1.0);
  return std::hypot(p.x - a.x - t * d.x, p.y - a.y - t * d.y);
}

double distance_to_boundary(const glm::dvec2& p, const Points& window) {
  double best = INFINITY;
  for (std::size_t i = 0; i < window.size(); ++i)
    best = std::min(best, distance_to_segment(p, window[i], window[(i + 1) % window.size()]));
  return best;
}

bool near_any(const glm::dvec2& p, const Points& points, double tolerance) {
  return std::any_of(points.begin(), points.end(),
                     [&](const glm::dvec2& q) { return std::hypot(p.x - q.x, p.y - q.y) <= tolerance; });
}

Points rect_points(const ClipRect& r) { return {{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}}; }

// Compares one clip with the exact intersection: same area to 1e-12 relative; every exact vertex
// appears in the clip; every clip vertex is an exact vertex or, for a concave subject, a point of a
// zero-width bridge on the window's border.
// Returns the number of pieces of the exact intersection.
std::size_t expect_matches_cgal(const Points& subject, const Points& window, const Points& clipped, bool convex_subject,
                                const std::string& what) {
  const ExactIntersection exact = exact_intersection(subject, window);
  const double window_area = std::abs(twice_signed_area(window)) / 2;
  const double clipped_area = std::abs(twice_signed_area(clipped)) / 2;
  EXPECT_NEAR(clipped_area, exact.area, 1e-12 * window_area) << what << [&] {
    std::string s = "\nsubject:";
    for (const auto& v : subject) s += fmt::format(" ({:.17g}, {:.17g})", v.x, v.y);
    s += "\nwindow:";
    for (const auto& v : window) s += fmt::format(" ({:.17g}, {:.17g})", v.x, v.y);
    s += "\nclipped:";
    for (const auto& v : clipped) s += fmt::format(" ({:.17g}, {:.17g})", v.x, v.y);
    return s;
  }();
  const double tolerance = 1e-9 * std::sqrt(window_area);
  for (const glm::dvec2& v : exact.vertices)
    EXPECT_TRUE(near_any(v, clipped, tolerance)) << what << ": exact vertex (" << v.x << ", " << v.y << ") missing";
  for (const glm::dvec2& v : clipped) {
    const bool is_vertex = near_any(v, exact.vertices, tolerance);
    if (convex_subject)
      EXPECT_TRUE(is_vertex) << what << ": extra vertex (" << v.x << ", " << v.y << ")";
    else
      EXPECT_TRUE(is_vertex || distance_to_boundary(v, window) <= tolerance)
          << what << ": vertex (" << v.x << ", " << v.y << ") neither exact nor on the border";
  }
  return exact.pieces;
}

// Random simple polygons around a centre: convex (on a circle) or star-shaped concave. Angles are jittered around even steps so no gap reaches pi: each edge then stays in its
// own wedge around the centre, and the polygon is simple (as CGAL's Boolean operations require).
Points random_polygon(std::mt19937& rng, glm::dvec2 centre, double radius, int count, bool convex) {
  std::uniform_real_distribution<double> jitter(0.0, 0.4), scale(0.0, 1.0), turn(0.0, 2.0 * std::numbers::pi);
  const double start = turn(rng);
  Points points;
  for (int k = 0; k < count; ++k) {
    const double a = start + 2.0 * std::numbers::pi * (k + jitter(rng)) / count;
    // Concave: spikes and deep notches alternate, so windows often cut them into pieces.
    const double r = convex ? radius : radius * (k % 2 ? 0.1 + 0.3 * scale(rng) : 0.6 + 0.4 * scale(rng));
    points.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  if (rng() & 1) std::reverse(points.begin(), points.end());  // either orientation
  return points;
}

TEST(ClipPolygon2d, SquareAgainstARectangleIsCutExactlyOnTheBorder) {
  const Points square{{-1, -1}, {3, -1}, {3, 3}, {-1, 3}};
  const Points clipped = clip_polygon_to_rect(square, {0, 0, 2, 5});
  const Points expected{{0, 0}, {2, 0}, {2, 3}, {0, 3}};
  ASSERT_EQ(clipped.size(), 4u);
  // Up to rotation of the start vertex.
  for (const glm::dvec2& v : expected) EXPECT_TRUE(near_any(v, clipped, 0.0)) << v.x << ", " << v.y;
  // Crossings of a slanted edge lie exactly on the border.
  const Points triangle{{-1.3, 0.1}, {5.7, 0.9}, {0.3, 4.1}};
  for (const glm::dvec2& v : clip_polygon_to_rect(triangle, {0, 0, 2, 2})) {
    EXPECT_GE(v.x, 0.0);
    EXPECT_LE(v.x, 2.0);
    EXPECT_GE(v.y, 0.0);
    EXPECT_LE(v.y, 2.0);
  }
}

TEST(ClipPolygon2d, InsideOutsideAndCoveringCases) {
  const Points small{{1, 1}, {2, 1}, {1.5, 2}};
  EXPECT_EQ(clip_polygon_to_rect(small, {0, 0, 5, 5}), small);
  EXPECT_TRUE(clip_polygon_to_rect(small, {3, 3, 5, 5}).empty());
  const Points big{{-10, -10}, {10, -10}, {10, 10}, {-10, 10}};
  const Points window{{0, 0}, {1, 0}, {0.5, 1}};
  EXPECT_NEAR(std::abs(twice_signed_area(clip_polygon_to_convex(big, window))), 1.0, 1e-15);
}

TEST(ClipPolygon2d, ConcaveSubjectComesOutWithAZeroWidthBridge) {
  // A U whose two arms cross the window's top border: two pieces joined along that border.
  const Points u{{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}};
  const Points clipped = clip_polygon_to_rect(u, {-1, 3, 7, 7});
  EXPECT_NEAR(std::abs(twice_signed_area(clipped)) / 2, 2 * 2 * 3, 1e-12);
  expect_matches_cgal(u, rect_points({-1, 3, 7, 7}), clipped, false, "U");
}

TEST(ClipPolygon2d, WindowOrientationDoesNotMatter) {
  std::mt19937 rng(101);
  for (int i = 0; i < 50; ++i) {
    const Points subject = random_polygon(rng, {0, 0}, 10, 12, false);
    Points window = random_polygon(rng, {2, 1}, 8, 7, true);
    const Points a = clip_polygon_to_convex(subject, window);
    std::reverse(window.begin(), window.end());
    const Points b = clip_polygon_to_convex(subject, window);  // borders in the other order
    EXPECT_NEAR(std::abs(twice_signed_area(a)), std::abs(twice_signed_area(b)), 1e-12 * 64 * 8);
    for (const glm::dvec2& v : a) EXPECT_TRUE(near_any(v, b, 1e-9));
    for (const glm::dvec2& v : b) EXPECT_TRUE(near_any(v, a, 1e-9));
  }
}

TEST(ClipPolygon2d, RejectsWindowsThatAreNotConvexOrHaveNoArea) {
  const Points subject{{0, 0}, {1, 0}, {0, 1}};
  EXPECT_THROW(clip_polygon_to_convex(subject, Points{{0, 0}, {1, 0}}), Error);
  EXPECT_THROW(clip_polygon_to_convex(subject, Points{{0, 0}, {1, 1}, {2, 2}}), Error);
  EXPECT_THROW(clip_polygon_to_convex(subject, Points{{0, 0}, {4, 0}, {1, 1}, {0, 4}}), Error);  // a dart
  // A pentagram turns the same way at every vertex but is not convex.
  Points star;
  for (int k = 0; k < 5; ++k) star.push_back({std::cos(4 * std::numbers::pi * k / 5), std::sin(4 * std::numbers::pi * k / 5)});
  EXPECT_THROW(clip_polygon_to_convex(subject, star), Error);
  // A bowtie's lobes cancel to zero area: named for crossing, not for having no area.
  const auto message = [&](const Points& window) {
    try {
      (void)clip_polygon_to_convex(subject, window);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({{0, 0}, {10, 10}, {0, 10}, {10, 0}}).find("not convex (its edges cross"), std::string::npos);
  EXPECT_NE(message({{0, 0}, {1, 1}, {2, 2}}).find("the window has no area"), std::string::npos);
}

TEST(ClipPolygon2d, MatchesCgalOnRandomPolygonsAgainstRectangles) {
  std::mt19937 rng(102);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0), size(1.0, 30.0);
  std::uniform_int_distribution<int> count(3, 24);
  int split = 0;  // cases where the exact intersection has several pieces (bridged by the clip)
  for (int i = 0; i < 400 * sightline::testing::test_scale(); ++i) {
    const bool convex = i % 2 == 0;
    const Points subject = random_polygon(rng, {coordinate(rng), coordinate(rng)}, size(rng), count(rng), convex);
    ClipRect rect{coordinate(rng), coordinate(rng), 0, 0};
    rect.xmax = rect.xmin + size(rng);
    rect.ymax = rect.ymin + size(rng);
    split += expect_matches_cgal(subject, rect_points(rect), clip_polygon_to_rect(subject, rect), convex,
                                 "rectangle case " + std::to_string(i)) > 1;
  }
  EXPECT_GT(split, 10);
}

TEST(ClipPolygon2d, MatchesCgalOnRandomPolygonsAgainstConvexWindows) {
  std::mt19937 rng(103);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0), size(2.0, 25.0);
  std::uniform_int_distribution<int> count(3, 24), window_count(3, 10);
  int split = 0;
  for (int i = 0; i < 400 * sightline::testing::test_scale(); ++i) {
    const bool convex = i % 2 == 0;
    const Points subject = random_polygon(rng, {coordinate(rng), coordinate(rng)}, size(rng), count(rng), convex);
    const Points window = random_polygon(rng, {coordinate(rng), coordinate(rng)}, size(rng), window_count(rng), true);
    split += expect_matches_cgal(subject, window, clip_polygon_to_convex(subject, window), convex,
                                 "convex window case " + std::to_string(i)) > 1;
  }
  EXPECT_GT(split, 10);
}

}  // namespace
}  // namespace sightline::raster
