#include "bsp/hull_support.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace sightline::bsp {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;  // exact predicates, no constructions used
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

Point point(const glm::dvec3& p) { return {p.x, p.y, p.z}; }

struct PointHash {
  std::size_t operator()(const Point& p) const { return PointKeyHash{}(glm::dvec3(p.x(), p.y(), p.z())); }
};

std::uint32_t find(std::vector<std::uint32_t>& parent, std::uint32_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

bool spans_space(std::span<const glm::dvec3> points) {
  if (points.size() < 4) return false;
  const Point a = point(points[0]);
  std::size_t i = 1;
  for (; i < points.size() && point(points[i]) == a; ++i) {}
  if (i == points.size()) return false;
  const Point b = point(points[i]);
  for (; i < points.size() && CGAL::collinear(a, b, point(points[i])); ++i) {}
  if (i == points.size()) return false;
  const Point c = point(points[i]);
  for (; i < points.size(); ++i)
    if (CGAL::orientation(a, b, c, point(points[i])) != CGAL::COPLANAR) return true;
  return false;
}

}  // namespace

struct ConvexHull::Impl {
  Mesh hull;
  bool valid = false;
  // Faces in one plane form one group (a hull face is triangulated); each group keeps a witness,
  // a hull vertex strictly behind its plane, which tells the two facings of a triangle apart.
  std::vector<std::uint32_t> group;
  std::vector<Mesh::Vertex_index> witness;
  std::unordered_map<Point, Mesh::Vertex_index, PointHash> vertex_at;

  std::array<Point, 3> corners(Mesh::Face_index f) const {
    const Mesh::Halfedge_index h = hull.halfedge(f);
    return {hull.point(hull.source(h)), hull.point(hull.target(h)), hull.point(hull.target(hull.next(h)))};
  }

  explicit Impl(std::span<const glm::dvec3> points) {
    if (!spans_space(points)) return;
    std::vector<Point> input;
    input.reserve(points.size());
    for (const glm::dvec3& p : points) input.push_back(point(p));
    CGAL::convex_hull_3(input.begin(), input.end(), hull);
    if (hull.number_of_faces() < 4 || !CGAL::is_closed(hull)) return;
    const auto face_count = static_cast<std::uint32_t>(hull.number_of_faces());
    std::vector<std::uint32_t> parent(face_count);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<Mesh::Vertex_index> face_witness(face_count, Mesh::null_vertex());
    for (const Mesh::Halfedge_index h : hull.halfedges()) {
      const Mesh::Face_index f = hull.face(h), g = hull.face(hull.opposite(h));
      const Mesh::Vertex_index beyond = hull.target(hull.next(hull.opposite(h)));  // g's vertex off the edge
      const auto p = corners(f);
      switch (CGAL::orientation(p[0], p[1], p[2], hull.point(beyond))) {
        case CGAL::COPLANAR: parent[find(parent, f.idx())] = find(parent, g.idx()); break;
        case CGAL::NEGATIVE: face_witness[f.idx()] = beyond; break;
        case CGAL::POSITIVE: return;  // not convex and outward as CGAL promises: decide nothing
      }
    }
    group.resize(face_count);
    witness.assign(face_count, Mesh::null_vertex());
    for (std::uint32_t f = 0; f < face_count; ++f) group[f] = find(parent, f);
    for (std::uint32_t f = 0; f < face_count; ++f)
      if (face_witness[f] != Mesh::null_vertex()) witness[group[f]] = face_witness[f];
    vertex_at.reserve(hull.number_of_vertices());
    for (const Mesh::Vertex_index v : hull.vertices()) vertex_at.emplace(hull.point(v), v);
    valid = true;
  }

  Mesh::Vertex_index hull_vertex(const Point& p) const {
    const auto found = vertex_at.find(p);
    return found == vertex_at.end() ? Mesh::null_vertex() : found->second;
  }
};

ConvexHull::ConvexHull(std::span<const glm::dvec3> points) : impl_(std::make_unique<Impl>(points)) {}
ConvexHull::~ConvexHull() = default;

bool ConvexHull::three_dimensional() const { return impl_->valid; }

bool ConvexHull::is_vertex(const glm::dvec3& p) const {
  return impl_->valid && impl_->hull_vertex(point(p)) != Mesh::null_vertex();
}

HullSupport ConvexHull::support(const PointTriangle& tri) const {
  const Impl& h = *impl_;
  if (!h.valid) return {};
  const Point a = point(tri[0]), b = point(tri[1]), c = point(tri[2]);
  if (CGAL::collinear(a, b, c)) return {};  // no plane
  // A supporting plane through a triangle touches the hull in a face with the triangle's
  // vertices on it, so a face incident to any hull vertex of the triangle is in that plane: one
  // hull vertex decides.
  for (const Point* corner : {&a, &b, &c}) {
    const Mesh::Vertex_index v = h.hull_vertex(*corner);
    if (v == Mesh::null_vertex()) continue;
    for (const Mesh::Face_index f : h.hull.faces_around_target(h.hull.halfedge(v))) {
      if (f == Mesh::null_face()) continue;
      const auto p = h.corners(f);
      if (CGAL::orientation(p[0], p[1], p[2], a) != CGAL::COPLANAR ||
          CGAL::orientation(p[0], p[1], p[2], b) != CGAL::COPLANAR ||
          CGAL::orientation(p[0], p[1], p[2], c) != CGAL::COPLANAR)
        continue;
      const std::uint32_t group = h.group[f.idx()];
      if (h.witness[group] == Mesh::null_vertex()) return {};  // a closed 3D hull always has one
      return {group, CGAL::orientation(a, b, c, h.hull.point(h.witness[group])) == CGAL::NEGATIVE ? -1 : +1};
    }
    return {};
  }
  return {};
}

bool ConvexHull::vertices_beyond(const PointTriangle& tri, int side, std::size_t limit,
                                 std::vector<glm::dvec3>& out) const {
  out.clear();
  const Impl& h = *impl_;
  if (!h.valid) return false;
  const Point a = point(tri[0]), b = point(tri[1]), c = point(tri[2]);
  const auto beyond = [&](Mesh::Vertex_index v) {
    const int s = static_cast<int>(CGAL::orientation(a, b, c, h.hull.point(v)));
    return s * side;  // > 0 beyond, 0 on the plane
  };
  // Breadth first from the triangle's hull vertices through vertices on the plane or beyond it.
  std::vector<Mesh::Vertex_index> queue;
  std::unordered_set<std::uint32_t> seen;
  for (const Point* corner : {&a, &b, &c})
    if (const Mesh::Vertex_index v = h.hull_vertex(*corner); v != Mesh::null_vertex() && seen.insert(v.idx()).second)
      queue.push_back(v);
  if (queue.empty()) return false;
  const std::size_t walk_limit = 16 * limit + 64;  // vertices on the plane count too
  for (std::size_t i = 0; i < queue.size(); ++i) {
    for (const Mesh::Vertex_index w : h.hull.vertices_around_target(h.hull.halfedge(queue[i]))) {
      if (seen.count(w.idx())) continue;
      const int s = beyond(w);
      if (s < 0) continue;
      seen.insert(w.idx());
      queue.push_back(w);
      if (s > 0) {
        const Point& p = h.hull.point(w);
        out.push_back({p.x(), p.y(), p.z()});
        if (out.size() > limit) return false;
      }
      if (queue.size() > walk_limit) return false;
    }
  }
  return true;
}

}  // namespace sightline::bsp
