// find_self_intersection: the pairs of triangles whose boxes meet (mesh/box_pairs_p.hpp), each
// pair is decided with exact orientations, by what its triangles share: nothing (they
// meet when an edge of one meets the other, or, in one plane, when they overlap there), a vertex
// (they meet beyond it when an edge of one meets the other, or an edge from the vertex runs into
// the other's corner there), or an edge (only in one plane, folded onto each other).
#include "mesh/self_intersection.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <vector>

#include "core/exact_predicates.hpp"
#include "mesh/box_pairs_p.hpp"
#include "mesh/vertex_stars_p.hpp"

namespace sightline {
namespace {

using Point = glm::dvec3;

struct Point2 {
  double x, y;
};

// The point seen along coordinate axis k (dropped).
Point2 drop(const Point& p, int k) {
  if (k == 0) return {p.y, p.z};
  if (k == 1) return {p.z, p.x};
  return {p.x, p.y};
}

int orient(const Point2& a, const Point2& b, const Point2& c) { return orient2d(a.x, a.y, b.x, b.y, c.x, c.y); }

// An axis along which the plane of the non-degenerate triangle abc is seen without collapsing:
// the projection keeps every orientation of points in that plane.
int projection_axis(const Point& a, const Point& b, const Point& c) {
  for (int k = 0; k < 3; ++k)
    if (orient(drop(a, k), drop(b, k), drop(c, k)) != 0) return k;
  return 2;  // unreachable for a non-degenerate triangle
}

// Closed segments pq and rs of one plane.
bool segments_meet(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  const int o1 = orient(p, q, r), o2 = orient(p, q, s);
  if (o1 != 0 && o1 == o2) return false;
  const int o3 = orient(r, s, p), o4 = orient(r, s, q);
  if (o3 != 0 && o3 == o4) return false;
  if (o1 == 0 && o2 == 0)  // on one line: they meet when their boxes do
    return std::max(std::min(p.x, q.x), std::min(r.x, s.x)) <= std::min(std::max(p.x, q.x), std::max(r.x, s.x)) &&
           std::max(std::min(p.y, q.y), std::min(r.y, s.y)) <= std::min(std::max(p.y, q.y), std::max(r.y, s.y));
  return true;
}

// p in the closed (non-degenerate) triangle abc.
bool inside(const Point2& p, const Point2& a, const Point2& b, const Point2& c) {
  const int o = orient(a, b, c);
  return orient(a, b, p) * o >= 0 && orient(b, c, p) * o >= 0 && orient(c, a, p) * o >= 0;
}

// The ray from the apex u towards d against the closed corner of triangle (u, a, b) at u (an angle
// under 180 degrees): d on a's side of ub and on b's side of ua, or on either.
bool ray_in_corner(const Point2& u, const Point2& a, const Point2& b, const Point2& d) {
  const int o = orient(u, a, b);
  return orient(u, a, d) * o >= 0 && orient(u, d, b) * o >= 0;
}

bool segment_meets_triangle_in_plane(const Point2& p, const Point2& q, const Point2& a, const Point2& b, const Point2& c) {
  return inside(p, a, b, c) || inside(q, a, b, c) || segments_meet(p, q, a, b) || segments_meet(p, q, b, c) ||
         segments_meet(p, q, c, a);
}

using Corners = std::array<Point, 3>;

// A triangle with its plane's double filter made once: the normal (b - a) x (c - a) as computed
// and the permanent that bounds its error (filtered_side's, core/exact_predicates.hpp).
struct Facet {
  Corners corner;
  Point normal, permanent;
  bool usable = false;  // every edge difference within 2^300: the filter's range
};

Facet facet_of(const Corners& c) {
  Facet f;
  f.corner = c;
  const Point u = c[1] - c[0], v = c[2] - c[0];
  f.normal = {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
  f.permanent = {std::abs(u.y * v.z) + std::abs(u.z * v.y), std::abs(u.z * v.x) + std::abs(u.x * v.z),
                 std::abs(u.x * v.y) + std::abs(u.y * v.x)};
  const Point m = glm::max(glm::abs(u), glm::abs(v));
  f.usable = std::max(m.x, std::max(m.y, m.z)) <= 0x1p300;
  return f;
}

// orient3d(corner 0, 1, 2, p): the filter of filtered_side (12 eps * sum(permanent_i |w_i|)),
// decided unless the bound is out of range (huge, or so small that an underflowed product could
// matter; NaN fails both tests), then exactly.
int side_of(const Facet& f, const Point& p) {
  const Point w = p - f.corner[0];
  const double value = (f.normal.x * w.x + f.normal.y * w.y) + f.normal.z * w.z;
  const double bound =
      12.0 * 0x1p-53 * ((f.permanent.x * std::abs(w.x) + f.permanent.y * std::abs(w.y)) + f.permanent.z * std::abs(w.z));
  if (f.usable && bound >= 0x1p-700 && bound <= 0x1p900) {
    if (value > bound) return 1;
    if (-value > bound) return -1;
  }
  return orient3d(f.corner[0], f.corner[1], f.corner[2], p);
}

// orient3d(a, b, c, d) through the same filter, for the tests whose plane is no triangle's.
int side(const Point& a, const Point& b, const Point& c, const Point& d) { return side_of(facet_of({a, b, c}), d); }

// Closed segment pq against the closed non-degenerate triangle f.
bool segment_meets_triangle(const Point& p, const Point& q, const Facet& f) {
  const int sp = side_of(f, p), sq = side_of(f, q);
  if (sp != 0 && sp == sq) return false;
  const Point &a = f.corner[0], &b = f.corner[1], &c = f.corner[2];
  if (sp == 0 && sq == 0) {
    const int k = projection_axis(a, b, c);
    return segment_meets_triangle_in_plane(drop(p, k), drop(q, k), drop(a, k), drop(b, k), drop(c, k));
  }
  // The segment reaches the plane: its line passes through the triangle when it passes each
  // directed edge on the same side (or on it).
  const int o1 = side(p, q, a, b), o2 = side(p, q, b, c), o3 = side(p, q, c, a);
  return (o1 >= 0 && o2 >= 0 && o3 >= 0) || (o1 <= 0 && o2 <= 0 && o3 <= 0);
}

// The corners all strictly on one side of the plane: the triangle cannot meet it.
bool on_one_side(const int (&sides)[3]) { return sides[0] != 0 && sides[0] == sides[1] && sides[1] == sides[2]; }

// The second triangle's facet is made only when its corners do not all lie on one side of the
// first's plane (most pairs of a mesh are told apart there).
bool disjoint_triangles_meet(const Facet& t, const Corners& u_corners) {
  int u_sides[3], t_sides[3];
  for (int i = 0; i < 3; ++i) u_sides[i] = side_of(t, u_corners[i]);
  if (on_one_side(u_sides)) return false;
  const Facet u = facet_of(u_corners);
  for (int i = 0; i < 3; ++i) t_sides[i] = side_of(u, t.corner[i]);
  if (on_one_side(t_sides)) return false;
  if (t_sides[0] == 0 && t_sides[1] == 0 && t_sides[2] == 0) {
    // One plane: they overlap when edges cross, or when one holds the other (then it holds a corner).
    const int k = projection_axis(u.corner[0], u.corner[1], u.corner[2]);
    Point2 a[3], b[3];
    for (int i = 0; i < 3; ++i) a[i] = drop(t.corner[i], k), b[i] = drop(u.corner[i], k);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (segments_meet(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3])) return true;
    return inside(a[0], b[0], b[1], b[2]) || inside(b[0], a[0], a[1], a[2]);
  }
  // Otherwise their intersection is a segment whose ends lie on edges of one or the other.
  for (int i = 0; i < 3; ++i)
    if (segment_meets_triangle(t.corner[i], t.corner[(i + 1) % 3], u) ||
        segment_meets_triangle(u.corner[i], u.corner[(i + 1) % 3], t))
      return true;
  return false;
}

// Triangles t = (v, a1, b1) and u = (v, a2, b2) (corners rotated so) sharing the vertex v: do
// they meet elsewhere? u's facet is made only past the first test, as above.
bool meet_beyond_vertex(const Facet& t, const Corners& u_corners, const Point& v, const Point& a1, const Point& b1,
                        const Point& a2, const Point& b2) {
  const int sa2 = side_of(t, a2), sb2 = side_of(t, b2);
  if (sa2 != 0 && sa2 == sb2) return false;  // u touches t's plane at v alone
  const Facet u = facet_of(u_corners);
  const int sa1 = side_of(u, a1), sb1 = side_of(u, b1);
  if (sa1 != 0 && sa1 == sb1) return false;
  const auto in_corner = [](const Point& apex, const Point& a, const Point& b, const Point& d) {
    const int k = projection_axis(apex, a, b);
    return ray_in_corner(drop(apex, k), drop(a, k), drop(b, k), drop(d, k));
  };
  if (sa1 == 0 && sb1 == 0)  // one plane: near v they overlap when either corner holds a side of the other
    return in_corner(v, a1, b1, a2) || in_corner(v, a1, b1, b2) || in_corner(v, a2, b2, a1) || in_corner(v, a2, b2, b1);
  // Their intersection is a segment from v along the planes' line; its far end lies on an edge
  // opposite v, or on an edge from v that lies in the other's plane and runs into its corner.
  if (segment_meets_triangle(a1, b1, u) || segment_meets_triangle(a2, b2, t)) return true;
  return (sa1 == 0 && in_corner(v, a2, b2, a1)) || (sb1 == 0 && in_corner(v, a2, b2, b1)) ||
         (sa2 == 0 && in_corner(v, a1, b1, a2)) || (sb2 == 0 && in_corner(v, a1, b1, b2));
}

// Triangles t = (u, w, a) and (u, w, b) sharing the edge uw: they meet beyond it only folded
// onto each other, in one plane with a and b on one side of the edge.
bool meet_beyond_edge(const Facet& t, const Point& u, const Point& w, const Point& a, const Point& b) {
  if (side_of(t, b) != 0) return false;
  const int k = projection_axis(u, w, a);
  return orient(drop(u, k), drop(w, k), drop(a, k)) == orient(drop(u, k), drop(w, k), drop(b, k));
}

// Distinct non-degenerate triangles with vertex indices t and u (its corners cu): do they meet
// beyond the vertices they share?
bool pair_meets(const Triangle& t, const Facet& ft, const Triangle& u, const Corners& cu) {
  int shared = 0, in_t[3], in_u[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (t[i] == u[j]) in_t[shared] = i, in_u[shared] = j, ++shared;
  const Corners& ct = ft.corner;
  if (shared == 0) return disjoint_triangles_meet(ft, cu);
  if (shared == 1) {
    const int i = in_t[0], j = in_u[0];
    return meet_beyond_vertex(ft, cu, ct[i], ct[(i + 1) % 3], ct[(i + 2) % 3], cu[(j + 1) % 3], cu[(j + 2) % 3]);
  }
  if (shared == 2)
    return meet_beyond_edge(ft, ct[in_t[0]], ct[in_t[1]], ct[3 - in_t[0] - in_t[1]], cu[3 - in_u[0] - in_u[1]]);
  return true;  // the same three corners
}

}  // namespace

SelfIntersection find_self_intersection(std::span<const glm::dvec3> positions, std::span<const Triangle> triangles) {
  // Every triangle's box, in parallel (the collinearity test is most of this pass); those that take
  // no part keep an empty one, which meets nothing.
  const std::uint32_t n = static_cast<std::uint32_t>(triangles.size());
  std::unique_ptr<FloatBox[]> boxes(new FloatBox[n]);  // not zeroed: every box is written below
  struct Extent {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    std::size_t taking_part = 0;
    bool finite = true;
  };
  const Extent extent = tbb::parallel_reduce(
      tbb::blocked_range<std::uint32_t>(0, n, 4096), Extent{},
      [&](const tbb::blocked_range<std::uint32_t>& r, Extent e) {
        for (std::uint32_t t = r.begin(); t != r.end(); ++t) {
          const Triangle& tri = triangles[t];
          const Point &a = positions[tri[0]], &b = positions[tri[1]], &c = positions[tri[2]];
          if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || collinear(a, b, c)) {
            boxes[t] = kEmptyFloatBox;
            continue;
          }
          const Point box_lo = glm::min(a, glm::min(b, c)), box_hi = glm::max(a, glm::max(b, c));
          e.finite = e.finite && std::isfinite(box_lo.x + box_lo.y + box_lo.z + box_hi.x + box_hi.y + box_hi.z);
          e.lo = glm::min(e.lo, box_lo);
          e.hi = glm::max(e.hi, box_hi);
          ++e.taking_part;
          boxes[t] = float_box_around(box_lo, box_hi);
        }
        return e;
      },
      [](Extent a, const Extent& b) {
        return Extent{glm::min(a.lo, b.lo), glm::max(a.hi, b.hi), a.taking_part + b.taking_part, a.finite && b.finite};
      });
  if (extent.taking_part < 2) return SelfIntersection::None;
  const glm::dvec3 lo = extent.lo, hi = extent.hi;
  if (!extent.finite || !(std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) < 1e30))
    return SelfIntersection::Undecided;  // beyond float boxes

  // Every pair whose boxes meet, decided exactly, but for those sharing a vertex whose star is
  // certified embedded (on a mesh nearly all of them); the first triangle's facet made once for
  // all its partners in a call, when one needs it.
  const std::vector<std::uint8_t> certified = certified_vertex_stars(positions, triangles);
  const auto share_a_certified_vertex = [&](const Triangle& t, const Triangle& u) {
    for (const std::uint32_t v : t)
      if (certified[v] && (v == u[0] || v == u[1] || v == u[2])) return true;
    return false;
  };
  std::atomic<bool> found{false};
  const auto corners_of = [&](std::uint32_t t) {
    const Triangle& tri = triangles[t];
    return Corners{positions[tri[0]], positions[tri[1]], positions[tri[2]]};
  };
  const PairSearch search = for_each_meeting_pair(
      std::span<const FloatBox>(boxes.get(), n), lo, hi, [&](std::uint32_t i, std::span<const std::uint32_t> partners) {
        std::optional<Facet> fi;
        for (const std::uint32_t j : partners) {
          if (share_a_certified_vertex(triangles[i], triangles[j])) continue;
          if (!fi) fi = facet_of(corners_of(i));
          if (pair_meets(triangles[i], *fi, triangles[j], corners_of(j))) {
            found.store(true, std::memory_order_relaxed);
            return false;
          }
        }
        return true;
      });
  if (found.load()) return SelfIntersection::Found;  // exact, even where the search then gave up
  return search == PairSearch::TooMuchWork ? SelfIntersection::Undecided : SelfIntersection::None;
}

}  // namespace sightline
