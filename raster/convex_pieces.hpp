// Convex pieces of a pixel and their Boolean operations with a convex polygon, by Sutherland-Hodgman
// clipping against the polygon's edges (core/clip_half_space.hpp): the intersection is the piece
// clipped to every edge, and the difference is split along the edges into convex parts (the part
// outside edge 1, then the part inside edge 1 and outside edge 2, ...), which are disjoint and
// tile piece minus polygon. This keeps what remains uncovered of a pixel as convex pieces while
// surfaces are visited front to back (bsp/exact_coverage.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <vector>

namespace sightline::raster {

// Most vertices a piece can have (a pixel square cut by many edges; tiny parts are dropped, see
// subtract_convex, so pieces stay small in practice).
inline constexpr std::size_t kMaxPieceVertices = 48;

struct ConvexPiece {
  std::array<glm::dvec2, kMaxPieceVertices> v{};
  std::uint32_t n = 0;

  double area() const;  // signed (positive for the orientation of the clip polygons)
};

// The axis-aligned square [x0, x0 + side]^2 ... as a piece with positive area.
ConvexPiece square_piece(double x0, double y0, double side);

// piece ∩ polygon; `polygon` is convex with positive signed area (m >= 3 vertices).
// Throws (SL_CHECK) if the result would exceed kMaxPieceVertices.
ConvexPiece intersect_convex(const ConvexPiece& piece, const glm::dvec2* polygon, std::size_t m);

// Appends the convex parts of piece \ polygon with area > min_area to `out` and returns the
// intersection piece ∩ polygon (as intersect_convex). Parts with area <= min_area are dropped:
// slivers that rounding leaves along shared edges. When the intersection has area <= min_area the
// piece itself is appended unchanged and an empty piece (n = 0) returned.
ConvexPiece subtract_convex(const ConvexPiece& piece, const glm::dvec2* polygon, std::size_t m, double min_area,
                            std::vector<ConvexPiece>& out);

}  // namespace sightline::raster
