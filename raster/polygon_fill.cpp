#include "raster/polygon_fill.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <vector>

#include <sightline/error.hpp>
#include "raster/exact_int_p.hpp"

namespace sightline::raster {
namespace {

using detail::ceil_div;
using detail::floor_div;
using detail::Int128;

constexpr std::int64_t kUnit = std::int64_t{1} << kPolygonSubpixelBits;  // one pixel
constexpr std::int64_t kHalf = kUnit / 2;                                // a pixel centre's offset

// An edge of the edge table: where it is active and its crossing with the current row.
// The crossing is kept as an exact rational: N = x * D - remainder, 0 <= remainder < D, where x
// is the first pixel whose centre is at or right of the crossing (see make_edge).
struct Edge {
  int first_row = 0, last_row = -1;  // rows whose centre y is in [y_top, y_bottom)
  int wind = 0;                      // +1 for an edge going down, -1 going up
  std::int64_t x = 0, remainder = 0;
  std::int64_t step_x = 0, step_remainder = 0;  // one row: kUnit * dx = step_x * D + step_remainder
  std::int64_t denominator = 0;                 // D = kUnit * dy > 0

  void next_row() {
    x += step_x;
    remainder -= step_remainder;
    if (remainder < 0) {  // carry
      remainder += denominator;
      ++x;
    }
  }
};

// The edge from a to b (snapped units), clipped to rows [0, height); nullopt-like empty rows
// (first_row > last_row) when it is horizontal or misses every row.
Edge make_edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, int height) {
  Edge e;
  if (ay == by) return e;
  e.wind = by > ay ? 1 : -1;
  if (by < ay) {
    std::swap(ax, bx);
    std::swap(ay, by);
  }
  // Row j's centre is at (2j + 1) * kHalf; active while y_top <= centre < y_bottom.
  const std::int64_t first = ceil_div(ay - kHalf, kUnit), last = floor_div(by - 1 - kHalf, kUnit);
  e.first_row = static_cast<int>(std::clamp<std::int64_t>(first, 0, height));
  e.last_row = static_cast<int>(std::clamp<std::int64_t>(last, -1, height - 1));
  if (e.first_row > e.last_row) return e;

  // Pixel i's centre (2i + 1) kHalf is at or right of the crossing at row centre yc iff
  //   kUnit dy i >= ax dy + (yc - ay) dx - kHalf dy =: N,   so x = ceil(N / D), D = kUnit dy.
  const std::int64_t dx = bx - ax, dy = by - ay;
  const std::int64_t yc = (2 * std::int64_t{e.first_row} + 1) * kHalf;
  const Int128 n = Int128{ax} * dy + Int128{yc - ay} * dx - Int128{kHalf} * dy;
  e.denominator = kUnit * dy;
  const Int128 x = ceil_div<Int128>(n, e.denominator);
  e.x = static_cast<std::int64_t>(x);
  e.remainder = static_cast<std::int64_t>(x * e.denominator - n);
  // From one row to the next, N grows by kUnit dx.
  e.step_x = floor_div(kUnit * dx, e.denominator);
  e.step_remainder = kUnit * dx - e.step_x * e.denominator;
  return e;
}

bool inside(int winding, FillRule rule) { return rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0; }

// Emits the inside runs of one row from its active edges, sorted by crossing.
void emit_row(int y, const std::vector<Edge>& active, FillRule rule, int width, SpanSink& span,
              PolygonFillStats& stats) {
  int winding = 0;
  bool was_inside = false;
  std::int64_t open = 0;
  for (std::size_t k = 0; k < active.size(); ++k) {
    winding += active[k].wind;
    if (k + 1 < active.size() && active[k + 1].x == active[k].x) continue;  // crossings at one pixel act together
    const bool now_inside = inside(winding, rule);
    if (now_inside == was_inside) continue;
    was_inside = now_inside;
    if (now_inside) {
      open = active[k].x;
      continue;
    }
    const std::int64_t first = std::max<std::int64_t>(open, 0), last = std::min<std::int64_t>(active[k].x - 1, width - 1);
    if (first > last) continue;
    span(y, static_cast<int>(first), static_cast<int>(last));
    ++stats.spans;
    stats.pixels += static_cast<std::uint64_t>(last - first + 1);
  }
}

}  // namespace

std::pair<std::int64_t, std::int64_t> snap_polygon_vertex(const glm::dvec2& p) {
  return {std::llrint(std::ldexp(p.x, kPolygonSubpixelBits)), std::llrint(std::ldexp(p.y, kPolygonSubpixelBits))};
}

PolygonFillStats for_each_polygon_span(std::span<const glm::dvec2> points, FillRule rule, int width, int height,
                                       SpanSink span) {
  PolygonFillStats stats;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const double c : {points[i].x, points[i].y})
      if (!(std::abs(c) <= kMaxPolygonCoordinate))
        throw Error(ErrorKind::InvalidArgument, "polygon",
                    fmt::format("vertex {} has coordinate {} (must be finite and within +-{})", i, c,
                                kMaxPolygonCoordinate));
  if (points.size() < 3 || width <= 0 || height <= 0) return stats;

  // Edge table: every edge that reaches a row, by first row.
  std::vector<Edge> table;
  table.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto [ax, ay] = snap_polygon_vertex(points[i]);
    const auto [bx, by] = snap_polygon_vertex(points[(i + 1) % points.size()]);
    const Edge e = make_edge(ax, ay, bx, by, height);
    if (e.first_row <= e.last_row) table.push_back(e);
  }
  std::sort(table.begin(), table.end(), [](const Edge& a, const Edge& b) { return a.first_row < b.first_row; });
  stats.edges = table.size();

  // Rows top to bottom: update the active edge list, sort it by crossing, emit, step.
  std::vector<Edge> active;
  std::size_t next = 0;
  for (int y = table.empty() ? height : table.front().first_row; y < height;) {
    std::erase_if(active, [y](const Edge& e) { return e.last_row < y; });
    for (; next < table.size() && table[next].first_row == y; ++next) active.push_back(table[next]);
    if (active.empty()) {
      if (next == table.size()) break;
      y = table[next].first_row;  // skip empty rows
      continue;
    }
    // Insertion sort: the order changes only where edges cross, so this is nearly linear; past a
    // budget of swaps (a star whose edges all cross each other made it quadratic a row), a stable
    // sort finishes it. Both keep equal crossings in their order: the same order either way.
    std::size_t budget = 4 * active.size() + 64;
    for (std::size_t i = 1; i < active.size() && budget > 0; ++i)
      for (std::size_t k = i; k > 0 && active[k].x < active[k - 1].x && budget > 0; --k, --budget) std::swap(active[k], active[k - 1]);
    if (budget == 0) std::stable_sort(active.begin(), active.end(), [](const Edge& a, const Edge& b) { return a.x < b.x; });
    stats.max_active = std::max<std::uint64_t>(stats.max_active, active.size());
    emit_row(y, active, rule, width, span, stats);
    for (Edge& e : active) e.next_row();
    ++y;
  }
  return stats;
}

PolygonFillStats fill_polygon(Canvas& canvas, std::span<const glm::dvec2> points, FillRule rule, Rgba8 color) {
  Rgba8* pixels = canvas.pixels.data();
  const std::size_t row = static_cast<std::size_t>(canvas.width);
  return for_each_polygon_span(points, rule, canvas.width, canvas.height, [&](int y, int x_first, int x_last) {
    Rgba8* begin = pixels + static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x_first);
    std::fill(begin, begin + (x_last - x_first + 1), color);
  });
}

}  // namespace sightline::raster
