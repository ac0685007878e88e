// triangulate_faces: polygons to triangles, n - 2 per face, in face order.
//
// Convex faces are fanned from their first vertex (v0 v1 v2, v0 v2 v3, ...), so primitive ids
// follow the file. Non-convex faces are ear-clipped (Eberly, "Triangulation by Ear Clipping") in
// the plane of their Newell normal, so a concave polygon never covers area outside itself.
// Degenerate faces (a repeated index, or no area at all) have no plane to work in and are fanned.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <numbers>
#include <span>

#include "mesh/mesh_file.hpp"

namespace sightline {
namespace {

// Twice the signed area of triangle abc (> 0 when counter-clockwise).
double area2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool has_repeated_index(std::span<const std::uint32_t> face, std::vector<std::uint32_t>& scratch) {
  scratch.assign(face.begin(), face.end());
  std::sort(scratch.begin(), scratch.end());
  return std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
}

// Newell's normal: the polygon's area vector, robust for non-planar polygons. Computed relative
// to the first vertex so far-from-origin faces keep their precision.
glm::dvec3 newell_normal(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> face) {
  glm::dvec3 n(0.0);
  const glm::dvec3 origin = positions[face[0]];
  for (std::size_t i = 0; i < face.size(); ++i) {
    const glm::dvec3 a = positions[face[i]] - origin;
    const glm::dvec3 b = positions[face[(i + 1) % face.size()]] - origin;
    n += glm::cross(a, b);
  }
  return n;
}

// The face in 2D: coordinates in an orthonormal basis (u, v) of the plane with u x v along the
// normal, so the polygon is counter-clockwise.
void project(std::span<const glm::dvec3> positions, std::span<const std::uint32_t> face, const glm::dvec3& normal,
             std::vector<glm::dvec2>& out) {
  const glm::dvec3 w = glm::normalize(normal);
  const glm::dvec3 helper = std::abs(w.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, w));
  const glm::dvec3 v = glm::cross(w, u);
  const glm::dvec3 origin = positions[face[0]];
  out.clear();
  for (const std::uint32_t index : face) {
    const glm::dvec3 p = positions[index] - origin;
    out.push_back({glm::dot(p, u), glm::dot(p, v)});
  }
}

// Convex: no right turn (beyond rounding) and the boundary turns exactly once around, which
// rules out stars whose turns are all left.
bool is_convex(const std::vector<glm::dvec2>& q) {
  const std::size_t n = q.size();
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 e0 = q[i] - q[(i + n - 1) % n];
    const glm::dvec2 e1 = q[(i + 1) % n] - q[i];
    const double cross = e0.x * e1.y - e0.y * e1.x;
    if (cross < -1e-12 * glm::length(e0) * glm::length(e1)) return false;
    turning += std::atan2(cross, glm::dot(e0, e1));
  }
  return turning < 3.0 * std::numbers::pi;
}

// Ear clipping of a counter-clockwise polygon q whose vertices are face[0..n).
//
// An ear (prev, i, next) is valid when no other vertex lies in it, and it is enough to test the
// non-convex vertices (a convex one inside would bring a non-convex one with it). Those sit in a
// uniform grid over the polygon, so each test looks only at the cells the ear overlaps: a random
// 65k-vertex star takes 0.3 s. Still quadratic in bad cases, e.g. thousands of collinear
// vertices along one edge (a 65k-vertex comb: 2.6 s).
class EarClipper {
 public:
  void clip(const std::vector<glm::dvec2>& q, std::span<const std::uint32_t> face, std::vector<Triangle>& out) {
    const std::size_t n = q.size();
    prev_.resize(n);
    next_.resize(n);
    convex_.assign(n, false);
    removed_.assign(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = (i + n - 1) % n;
      next_[i] = (i + 1) % n;
    }
    build_grid(q);
    for (std::size_t i = 0; i < n; ++i) update_convexity(q, i);

    std::size_t remaining = n;
    std::size_t current = 0;
    while (remaining > 3) {
      // Find the next ear, walking forward from the last clip.
      std::size_t ear = current;
      bool found = false;
      for (std::size_t step = 0; step < remaining; ++step, ear = next_[ear])
        if (is_ear(q, ear)) {
          found = true;
          break;
        }
      // No ear (self-intersecting or numerically flat): clip the most convex corner so the face
      // still gives n - 2 triangles.
      if (!found) ear = most_convex_corner(q, current, remaining);
      out.push_back({face[prev_[ear]], face[ear], face[next_[ear]]});
      removed_[ear] = true;
      next_[prev_[ear]] = next_[ear];
      prev_[next_[ear]] = prev_[ear];
      update_convexity(q, prev_[ear]);
      update_convexity(q, next_[ear]);
      current = next_[ear];
      --remaining;
    }
    out.push_back({face[prev_[current]], face[current], face[next_[current]]});
  }

 private:
  // About two vertices per cell.
  void build_grid(const std::vector<glm::dvec2>& q) {
    lo_ = hi_ = q[0];
    for (const glm::dvec2& p : q) {
      lo_ = glm::min(lo_, p);
      hi_ = glm::max(hi_, p);
    }
    side_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(static_cast<double>(q.size()) / 2.0)));
    const glm::dvec2 extent = hi_ - lo_;
    scale_ = {extent.x > 0 ? static_cast<double>(side_) / extent.x : 0.0,
              extent.y > 0 ? static_cast<double>(side_) / extent.y : 0.0};
    cells_.assign(side_ * side_, {});
    in_grid_.assign(q.size(), false);
  }

  std::size_t cell(double v, double lo, double scale) const {
    return std::min(side_ - 1, static_cast<std::size_t>(std::max(0.0, (v - lo) * scale)));
  }

  // Recomputes whether vertex i is convex; a vertex that is not goes into the grid (once).
  void update_convexity(const std::vector<glm::dvec2>& q, std::size_t i) {
    convex_[i] = area2(q[prev_[i]], q[i], q[next_[i]]) > 0.0;
    if (convex_[i] || in_grid_[i]) return;
    in_grid_[i] = true;
    cells_[cell(q[i].y, lo_.y, scale_.y) * side_ + cell(q[i].x, lo_.x, scale_.x)].push_back(i);
  }

  bool is_ear(const std::vector<glm::dvec2>& q, std::size_t i) const {
    if (!convex_[i]) return false;
    const glm::dvec2& a = q[prev_[i]];
    const glm::dvec2& b = q[i];
    const glm::dvec2& c = q[next_[i]];
    // No remaining non-convex vertex inside or on the ear (corners at the same position excepted).
    const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    for (std::size_t y = cell(lo.y, lo_.y, scale_.y); y <= cell(hi.y, lo_.y, scale_.y); ++y)
      for (std::size_t x = cell(lo.x, lo_.x, scale_.x); x <= cell(hi.x, lo_.x, scale_.x); ++x)
        for (const std::size_t j : cells_[y * side_ + x]) {
          if (removed_[j] || convex_[j]) continue;
          const glm::dvec2& p = q[j];
          if (p == a || p == b || p == c) continue;
          if (area2(a, b, p) >= 0.0 && area2(b, c, p) >= 0.0 && area2(c, a, p) >= 0.0) return false;
        }
    return true;
  }

  std::size_t most_convex_corner(const std::vector<glm::dvec2>& q, std::size_t start, std::size_t remaining) const {
    std::size_t best = start;
    double best_area = -INFINITY;
    std::size_t i = start;
    for (std::size_t step = 0; step < remaining; ++step, i = next_[i]) {
      const double a = area2(q[prev_[i]], q[i], q[next_[i]]);
      if (a > best_area) {
        best_area = a;
        best = i;
      }
    }
    return best;
  }

  std::vector<std::size_t> prev_, next_;
  std::vector<bool> convex_, removed_, in_grid_;
  std::vector<std::vector<std::size_t>> cells_;
  glm::dvec2 lo_{0.0}, hi_{0.0}, scale_{0.0};
  std::size_t side_ = 1;
};

}  // namespace

std::vector<Triangle> triangulate_faces(const MeshData& mesh) {
  std::size_t total = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) total += mesh.face_starts[f + 1] - mesh.face_starts[f] - 2;
  std::vector<Triangle> triangles;
  triangles.reserve(total);

  const std::span<const glm::dvec3> positions(mesh.positions);
  std::vector<std::uint32_t> scratch;
  std::vector<glm::dvec2> projected;
  EarClipper clipper;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::span<const std::uint32_t> face(mesh.face_indices.data() + mesh.face_starts[f],
                                              mesh.face_starts[f + 1] - mesh.face_starts[f]);
    // Triangles, degenerate and convex faces: the fan, in order.
    bool fan = face.size() == 3 || has_repeated_index(face, scratch);
    glm::dvec3 normal(0.0);
    if (!fan) {
      normal = newell_normal(positions, face);
      fan = !(glm::length(normal) > 0.0);
    }
    if (!fan) {
      project(positions, face, normal, projected);
      fan = is_convex(projected);
    }
    if (fan) {
      for (std::size_t k = 1; k + 1 < face.size(); ++k) triangles.push_back({face[0], face[k], face[k + 1]});
      continue;
    }
    clipper.clip(projected, face, triangles);
  }
  return triangles;
}

}  // namespace sightline
