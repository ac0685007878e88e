// Private to bsp/: the mutable fragments of a build, the pools the build tasks share, and the two
// geometric kernels that classify and cut fragments — ExactKernel (the product: filtered exact
// predicates, enclosed split vertices) and DoubleKernel (plain double arithmetic, a benchmark
// baseline only: its decisions may be wrong and it may lose fragments).
#pragma once

#include <tbb/concurrent_vector.h>

#include <boost/container/small_vector.hpp>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <limits>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "core/exact_predicates.hpp"

namespace sightline::bsp::detail {

inline constexpr std::uint32_t kConstructed = kNone;

struct BuildCorner {
  glm::dvec3 point{0.0};
  float radius = 0.0f;                 // the exact vertex is within this of point (max norm)
  std::uint32_t input = kConstructed;  // scene vertex index for input vertices
  PlaneRef edge;                       // plane of the edge to the next corner
};

struct BuildFragment {
  std::uint32_t triangle = 0;
  std::uint32_t lineage = kNone;  // index into BuildPools::steps
  boost::container::small_vector<BuildCorner, 4> corners;
};

// A corner copied for scoring candidates: what estimate() needs, laid out contiguously so that
// the K candidates of a node scan the sample from cache.
struct SampleCorner {
  glm::dvec3 point{0.0};
  float radius = 0.0f;
  std::uint32_t input = kConstructed;
  std::uint32_t triangle = 0;
  PlaneRef previous, edge;  // the planes of the corner's two edges
};

struct BuildNode {
  std::uint32_t splitter = 0;
  std::array<std::uint32_t, 2> child{kNone, kNone};
  std::uint32_t depth = 1;
  std::vector<std::uint32_t> coplanar;  // fragment pool indices
};

// Shared by all build tasks; elements never move, so tasks keep references while others append.
struct BuildPools {
  tbb::concurrent_vector<BuildFragment> fragments;
  tbb::concurrent_vector<BuildNode> nodes;
  tbb::concurrent_vector<Chord> chords;
  tbb::concurrent_vector<LineageStep> steps;
  std::uint32_t root = kNone;
};

struct SplitterPlane {
  std::uint32_t triangle = 0;
  Triangle vertices{};
  FilteredPlane plane;
};

// Read-only inputs of the build.
struct BuildGeometry {
  const Scene* scene = nullptr;
  std::vector<glm::dvec3> apex;  // apex_point per triangle (unused for degenerate ones)

  PlanePoints support(std::uint32_t t) const { return triangle_plane(*scene, t); }
  PlanePoints points(std::uint32_t own, PlaneRef ref) const { return plane_points(*scene, own, ref, apex[own]); }
  SplitterPlane splitter(std::uint32_t t) const {
    return {t, scene->triangles[t], make_filtered_plane(support(t))};
  }
};

struct KernelStats {
  PredicateStats predicates;
  std::uint64_t estimates = 0;       // filter-only tests while scoring candidates
  PredicateStats constructions;
  std::uint64_t lost_fragments = 0;  // DoubleKernel only: splits that came out inconsistent
};

inline float radius_rounded_up(double r) {
  float f = static_cast<float>(r);
  if (static_cast<double>(f) < r) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

inline bool shares_vertex(const SplitterPlane& s, std::uint32_t v) {
  return v == s.vertices[0] || v == s.vertices[1] || v == s.vertices[2];
}

// True when `edge` is an edge of T whose two vertices are vertices of the splitter: a vertex on
// that edge lies on the splitter's plane (a cut carried across to a neighbour is the usual case).
inline bool on_shared_edge(const Scene& scene, std::uint32_t t, PlaneRef edge, const SplitterPlane& s) {
  if (!edge.is_edge()) return false;
  const auto e = static_cast<std::size_t>(edge.kind());
  const Triangle& tri = scene.triangles[t];
  return shares_vertex(s, tri[e]) && shares_vertex(s, tri[(e + 1) % 3]);
}

// The edge e of triangle t (vertices e, e + 1) whose two vertices are the splitter's too, or -1.
inline int shared_edge(const Scene& scene, std::uint32_t t, const SplitterPlane& s) {
  const Triangle& tri = scene.triangles[t];
  const bool shared[3] = {shares_vertex(s, tri[0]), shares_vertex(s, tri[1]), shares_vertex(s, tri[2])};
  for (int e = 0; e < 3; ++e)
    if (shared[e] && shared[(e + 1) % 3]) return e;
  return -1;
}

struct ExactKernel {
  static constexpr bool kExact = true;

  // Side (-1, 0, +1) of corner k of f with respect to the splitter, exactly.
  static int side(const BuildGeometry& g, const SplitterPlane& s, const BuildFragment& f, std::size_t k,
                  KernelStats& stats) {
    const BuildCorner& c = f.corners[k];
    ++stats.predicates.calls;
    if (c.input != kConstructed) {
      if (shares_vertex(s, c.input)) return 0;  // a vertex of the splitter itself: on it by definition
      const int filtered = filtered_side(s.plane, c.point, 0.0);
      if (filtered != kUndecided) return filtered;
      ++stats.predicates.exact;
      return orient3d_exact(s.plane.points[0], s.plane.points[1], s.plane.points[2], c.point, &stats.predicates);
    }
    const BuildCorner& previous = f.corners[(k + f.corners.size() - 1) % f.corners.size()];
    if (on_shared_edge(*g.scene, f.triangle, previous.edge, s) || on_shared_edge(*g.scene, f.triangle, c.edge, s)) return 0;
    const int filtered = filtered_side(s.plane, c.point, c.radius);
    if (filtered != kUndecided) return filtered;
    // The corner lies on T's plane and on the splitter planes among its two edges' planes; when
    // one of those planes shares an edge with U, decide on that plane instead (see below).
    const std::array<PlanePoints, 3> planes{g.support(f.triangle), g.points(f.triangle, previous.edge),
                                            g.points(f.triangle, c.edge)};
    for (const PlaneRef on : {PlaneRef::make(f.triangle, PlaneKind::SplitterFront), previous.edge, c.edge}) {
      if (on.is_edge()) continue;
      if (const int e = shared_edge(*g.scene, on.triangle(), s); e >= 0) return side_through_shared_edge(g, s, on.triangle(), e, c, planes, stats);
    }
    ++stats.predicates.exact;
    return side_of_plane_intersection(planes[0], planes[1], planes[2], s.plane.points, &stats.predicates);
  }

  // Side of a corner lying on the plane of triangle P, where P shares its edge e (vertices p, q)
  // with the splitter U. On P's plane both U's equation and that of P's edge plane E (through p,
  // q and P's apex) are linear and vanish on the line pq, so U = lambda E there, with lambda's
  // sign that of U(r) E(r) for P's third vertex r. This replaces one ill-conditioned test (U
  // nearly parallel to P: the two halves of a planar quad, a neighbour across a flat crease),
  // which defeats the filter, by two well-conditioned ones and one test of an input vertex.
  static int side_through_shared_edge(const BuildGeometry& g, const SplitterPlane& s, std::uint32_t p, int e,
                                      const BuildCorner& c, const std::array<PlanePoints, 3>& corner_planes,
                                      KernelStats& stats) {
    const Triangle& tri = g.scene->triangles[p];
    const std::uint32_t r = tri[static_cast<std::size_t>((e + 2) % 3)];
    if (shares_vertex(s, r)) return 0;  // U has P's three vertices: the corner is on U
    const int r_side = point_side(s.plane, g.scene->vertices[r], stats);
    if (r_side == 0) return 0;  // U's plane is P's plane
    const FilteredPlane edge = make_filtered_plane(g.points(p, PlaneRef::make(p, static_cast<PlaneKind>(e))));
    const int r_edge = point_side(edge, g.scene->vertices[r], stats);
    ++stats.predicates.calls;
    int c_edge = filtered_side(edge, c.point, c.radius);
    if (c_edge == kUndecided) {
      ++stats.predicates.exact;
      c_edge = side_of_plane_intersection(corner_planes[0], corner_planes[1], corner_planes[2], edge.points, &stats.predicates);
    }
    return r_side * r_edge * c_edge;
  }

  // orient3d(plane, p) for an input vertex p, counted.
  static int point_side(const FilteredPlane& plane, const glm::dvec3& p, KernelStats& stats) {
    ++stats.predicates.calls;
    const int filtered = filtered_side(plane, p, 0.0);
    if (filtered != kUndecided) return filtered;
    ++stats.predicates.exact;
    return orient3d_exact(plane.points[0], plane.points[1], plane.points[2], p, &stats.predicates);
  }

  // For scoring candidates only (the tree never stores these decisions): the double filter, then
  // the extended-precision stage, and what neither decides (values within about 2^-60 of zero,
  // nearly always exact zeros) counted as on the plane, so ranking never pays for Mpzf.
  static int estimate(const BuildGeometry& g, const SplitterPlane& s, const SampleCorner& c, KernelStats& stats) {
    ++stats.estimates;
    if (c.input != kConstructed) {
      if (shares_vertex(s, c.input)) return 0;
      const int filtered = filtered_side(s.plane, c.point, 0.0);
      if (filtered != kUndecided) return filtered;
      const int extended = orient3d_estimate(s.plane.points[0], s.plane.points[1], s.plane.points[2], c.point);
      return extended == kUndecided ? 0 : extended;
    }
    if (on_shared_edge(*g.scene, c.triangle, c.previous, s) || on_shared_edge(*g.scene, c.triangle, c.edge, s)) return 0;
    const int filtered = filtered_side(s.plane, c.point, c.radius);
    if (filtered != kUndecided) return filtered;
    const int extended = side_of_plane_intersection_estimate(g.support(c.triangle), g.points(c.triangle, c.previous),
                                                             g.points(c.triangle, c.edge), s.plane.points);
    return extended == kUndecided ? 0 : extended;
  }

  // The corner where the splitter crosses edge k of f (whose ends are strictly on opposite sides).
  static BuildCorner crossing(const BuildGeometry& g, const SplitterPlane& s, const BuildFragment& f, std::size_t k,
                              KernelStats& stats) {
    ++stats.constructions.calls;
    const VertexBox box = enclose_plane_intersection(g.support(f.triangle), g.points(f.triangle, f.corners[k].edge),
                                                     s.plane.points);
    if (box.exact_fallback) ++stats.constructions.exact;
    return {box.center, radius_rounded_up(box.radius), kConstructed, {}};
  }
};

struct DoubleKernel {
  static constexpr bool kExact = false;

  static int side(const BuildGeometry&, const SplitterPlane& s, const BuildFragment& f, std::size_t k,
                  KernelStats& stats) {
    const BuildCorner& c = f.corners[k];
    ++stats.predicates.calls;
    if (c.input != kConstructed && shares_vertex(s, c.input)) return 0;
    const double value = glm::dot(s.plane.normal, c.point - s.plane.points[0]);
    return (value > 0.0) - (value < 0.0);
  }

  static int estimate(const BuildGeometry&, const SplitterPlane& s, const SampleCorner& c, KernelStats& stats) {
    ++stats.estimates;
    if (c.input != kConstructed && shares_vertex(s, c.input)) return 0;
    const double value = glm::dot(s.plane.normal, c.point - s.plane.points[0]);
    return (value > 0.0) - (value < 0.0);
  }

  // Cramer's rule in double on the three planes (the same formula the exact kernel encloses).
  static BuildCorner crossing(const BuildGeometry& g, const SplitterPlane& s, const BuildFragment& f, std::size_t k,
                              KernelStats& stats) {
    ++stats.constructions.calls;
    const std::array<PlanePoints, 3> planes{g.support(f.triangle), g.points(f.triangle, f.corners[k].edge),
                                            s.plane.points};
    std::array<glm::dvec3, 3> n;
    for (int i = 0; i < 3; ++i) n[i] = glm::cross(planes[i][1] - planes[i][0], planes[i][2] - planes[i][0]);
    const glm::dvec3 o = planes[0][0];
    const double h1 = glm::dot(n[1], planes[1][0] - o), h2 = glm::dot(n[2], planes[2][0] - o);
    const double w = glm::dot(n[0], glm::cross(n[1], n[2]));
    const glm::dvec3 x = o + (h1 * glm::cross(n[2], n[0]) + h2 * glm::cross(n[0], n[1])) / w;
    return {x, 0.0f, kConstructed, {}};
  }
};

}  // namespace sightline::bsp::detail
