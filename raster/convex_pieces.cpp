#include "raster/convex_pieces.hpp"

#include <cmath>

#include "core/invariant.hpp"
#include "core/clip_half_space.hpp"
#include "core/pixel_filter.hpp"

namespace sightline::raster {
namespace {

// Vertices closer than this (pixel units, per axis) are one: far below any area that matters.
constexpr double kSameVertex = 1e-14;

// The part of `in` on the left of the directed line a -> b (left = true) or on its right, into
// `out` (not `in`): written in place, as a piece is 776 bytes and clearing one costs more than
// clipping its few vertices.
void clip_to_edge(const ConvexPiece& in, glm::dvec2 a, glm::dvec2 b, bool left, ConvexPiece& out) {
  SL_CHECK(in.n < kMaxPieceVertices);  // room for one more vertex (a convex polygon gains at most one)
  const glm::dvec2 d = b - a;
  const double sign = left ? 1.0 : -1.0;
  const auto distance = [&](const glm::dvec2& v) { return sign * (d.x * (v.y - a.y) - d.y * (v.x - a.x)); };
  const auto lerp = [](const glm::dvec2& u, const glm::dvec2& w, double t) { return u + t * (w - u); };
  const std::size_t n = clip_to_half_space(in.v.data(), in.n, out.v.data(), distance, lerp);
  // A vertex on the line comes out twice (as itself and as the crossing at t = 1); drop repeats,
  // or a fan of triangles around one vertex would add a copy of it per triangle.
  std::uint32_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 d2 = out.v[i] - (kept ? out.v[kept - 1] : out.v[n - 1]);
    if (std::abs(d2.x) <= kSameVertex && std::abs(d2.y) <= kSameVertex && (kept || n > 1)) continue;
    out.v[kept++] = out.v[i];
  }
  out.n = kept;
}

ConvexPiece clip_to_edge(const ConvexPiece& in, glm::dvec2 a, glm::dvec2 b, bool left) {
  ConvexPiece out;
  clip_to_edge(in, a, b, left, out);
  return out;
}

// How a convex polygon meets a piece, from the piece's vertices alone: wholly outside one edge,
// strictly inside every edge, or anything else. The first two are what peeling would find (its
// clips keep every vertex of a covered piece as it is, and reach an empty part at the edge that
// misses the piece), decided without copying the piece through 2 m clips.
enum class Overlap { Missed, Covered, Crossed };

Overlap classify_piece(const ConvexPiece& piece, const glm::dvec2* polygon, std::size_t m) {
  bool covered = true;
  for (std::size_t i = 0; i < m; ++i) {
    const glm::dvec2 a = polygon[i], d = polygon[(i + 1) % m] - a;
    std::uint32_t outside = 0;
    for (std::uint32_t k = 0; k < piece.n; ++k) {
      const double distance = d.x * (piece.v[k].y - a.y) - d.y * (piece.v[k].x - a.x);  // clip_to_edge's, left side
      outside += distance < 0.0;
      covered &= distance > 0.0;
    }
    if (outside == piece.n) return Overlap::Missed;
  }
  return covered ? Overlap::Covered : Overlap::Crossed;
}

}  // namespace

double ConvexPiece::area() const { return polygon_area(v.data(), n); }

ConvexPiece square_piece(double x0, double y0, double side) {
  ConvexPiece p;
  p.v[0] = {x0, y0};
  p.v[1] = {x0 + side, y0};
  p.v[2] = {x0 + side, y0 + side};
  p.v[3] = {x0, y0 + side};
  p.n = 4;
  return p;
}

ConvexPiece intersect_convex(const ConvexPiece& piece, const glm::dvec2* polygon, std::size_t m) {
  ConvexPiece inside = piece;
  for (std::size_t i = 0; i < m && inside.n >= 3; ++i) inside = clip_to_edge(inside, polygon[i], polygon[(i + 1) % m], true);
  if (inside.n < 3) inside.n = 0;
  return inside;
}

ConvexPiece subtract_convex(const ConvexPiece& piece, const glm::dvec2* polygon, std::size_t m, double min_area,
                            std::vector<ConvexPiece>& out) {
  switch (classify_piece(piece, polygon, m)) {  // decided from the vertices alone
    case Overlap::Missed: out.push_back(piece); return {};
    case Overlap::Covered: if (piece.area() > min_area) return piece; break;
    case Overlap::Crossed: break;
  }
  // Peel off the part outside each edge in turn; what is left inside every edge is the
  // intersection (the very clips intersect_convex makes, so it is not computed twice). The part
  // inside goes back and forth between two buffers kept per thread.
  thread_local ConvexPiece buffers[3];
  ConvexPiece& outside = buffers[2];
  const ConvexPiece* inside = &piece;
  ConvexPiece* next = &buffers[0];
  const std::size_t kept = out.size();
  for (std::size_t i = 0; i < m && inside->n >= 3; ++i) {
    const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % m];
    clip_to_edge(*inside, a, b, false, outside);
    if (outside.n >= 3 && outside.area() > min_area) out.push_back(outside);
    clip_to_edge(*inside, a, b, true, *next);
    inside = next;
    next = next == &buffers[0] ? &buffers[1] : &buffers[0];
  }
  // A piece the polygon misses stays whole (peeling would cut it up for nothing).
  if (inside->n < 3 || !(inside->area() > min_area)) {
    out.resize(kept);
    out.push_back(piece);
    return {};
  }
  return *inside;
}

}  // namespace sightline::raster
