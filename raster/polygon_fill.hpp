// Scanline polygon fill with an edge table and an active edge list (Wylie, Romney, Evans and
// Erdahl 1967; Foley & van Dam 3.6), for any polygon: convex, concave or self-intersecting, under
// the even-odd or the non-zero winding rule.
//
// Sampling. Vertices are continuous pixel coordinates (raster/canvas.hpp); pixel (x, y) is inside
// when its centre (x + 0.5, y + 0.5) is inside. A centre exactly on the boundary follows the
// triangle rasterizer's top-left rule (raster/triangle_setup.hpp): on a left or top edge it is
// inside, on a right or bottom edge outside. Equivalently, the centre is nudged right by an
// infinitesimal e and down by e^2. In scanline terms: an edge is active on rows whose centre y
// lies in [y_top, y_bottom) (horizontal edges never are), and a crossing at x counts for every
// centre with x_centre >= x.
//
// Exactness. Vertices are snapped to 1/256 pixel (kPolygonSubpixelBits, round to nearest, ties to
// even), the rasterizer's default grid; from there every decision is exact integer arithmetic:
// each active edge steps its crossing from row to row as an integer pixel index plus a remainder
// (a Bresenham-style DDA on the rational crossing), so no sample is ever misjudged by rounding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <span>
#include <type_traits>
#include <utility>

#include "raster/canvas.hpp"

namespace sightline::raster {

enum class FillRule { EvenOdd, NonZero };

inline constexpr int kPolygonSubpixelBits = 8;
// Largest |coordinate| of a polygon vertex, in pixels (keeps exact products within int64).
inline constexpr double kMaxPolygonCoordinate = 1 << 21;

struct PolygonFillStats {
  std::uint64_t edges = 0;        // non-horizontal edges that reach a row of the canvas
  std::uint64_t spans = 0;
  std::uint64_t pixels = 0;
  std::uint64_t max_active = 0;   // longest active edge list
};

// Receives span(y, x_first, x_last) for each maximal run of inside pixels, clipped to the canvas.
class SpanSink {
 public:
  // Refers to f, which must outlive the sink (a lambda passed straight to a call does).
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, SpanSink>)
  SpanSink(F&& f)  // NOLINT: implicit, so a lambda can be passed directly
      : context_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* c, int y, int x0, int x1) { (*static_cast<std::remove_reference_t<F>*>(c))(y, x0, x1); }) {}
  void operator()(int y, int x_first, int x_last) const { call_(context_, y, x_first, x_last); }

 private:
  void* context_;
  void (*call_)(void*, int, int, int);
};

// Visits the inside spans of the polygon on a width x height canvas: rows top to bottom, spans
// left to right, each inside pixel in exactly one span. Fewer than 3 points cover nothing.
// Throws Error(InvalidArgument, "polygon", ...) when a coordinate is not finite or exceeds
// kMaxPolygonCoordinate.
PolygonFillStats for_each_polygon_span(std::span<const glm::dvec2> points, FillRule rule, int width, int height,
                                       SpanSink span);

// Fills the polygon into the canvas.
PolygonFillStats fill_polygon(Canvas& canvas, std::span<const glm::dvec2> points, FillRule rule, Rgba8 color);

// The vertex as the fill sees it: snapped to 1/256 pixel, in those units.
std::pair<std::int64_t, std::int64_t> snap_polygon_vertex(const glm::dvec2& p);

}  // namespace sightline::raster
