// Midpoint circles (Bresenham 1977; Pitteway): integer only, eight-way symmetric, any centre and
// radius (radius 0 is one pixel); outline and filled.
//
// Octant. From (0, r), for x = 0, 1, ... while x <= y, the algorithm picks y so that the pixel
// (x, y) is the one nearest the circle in column x: the decision d = (x+1)^2 + y^2 - y - r^2 is
// the implicit circle function at the midpoint (x + 1, y - 1/2) less 1/4, so d < 0 <=> the
// midpoint is inside <=> sqrt(r^2 - (x+1)^2) > y - 1/2. The 1/4 means the circle never passes
// exactly through a midpoint: there are no ties. The eight symmetric images (+-x, +-y), (+-y, +-x)
// of each octant point make the outline.
//
// Filled disc: row cy + dy spans [cx - X, cx + X], X the largest |dx| of the outline's pixels in
// that row, so the disc is the outline plus everything it encloses.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/canvas.hpp"

namespace sightline::raster {

// visit(x, y) for each point of the first octant, x = 0, 1, ... while x <= y.
template <class Visit>
void for_each_circle_octant_point(int r, Visit&& visit) {
  std::int64_t x = 0, y = r;
  std::int64_t d = 1 - std::int64_t{r};
  while (x <= y) {
    visit(static_cast<int>(x), static_cast<int>(y));
    if (d < 0) {
      d += 2 * x + 3;
    } else {
      d += 2 * (x - y) + 5;
      --y;
    }
    ++x;
  }
}

// plot(px, py) for every outline pixel of the circle, each exactly once.
template <class Plot>
void for_each_circle_pixel(int cx, int cy, int r, Plot&& plot) {
  for_each_circle_octant_point(r, [&](int x, int y) {
    if (x == 0) {  // the four axis points; r == 0 is the centre alone
      plot(cx, cy + y);
      if (y == 0) return;
      plot(cx, cy - y);
      plot(cx + y, cy);
      plot(cx - y, cy);
      return;
    }
    plot(cx + x, cy + y);
    plot(cx - x, cy + y);
    plot(cx + x, cy - y);
    plot(cx - x, cy - y);
    if (x == y) return;  // on the diagonal the other four images coincide with these
    plot(cx + y, cy + x);
    plot(cx - y, cy + x);
    plot(cx + y, cy - x);
    plot(cx - y, cy - x);
  });
}

// span(y, x_first, x_last) for every row of the filled disc, each row exactly once (rows in no
// particular order).
template <class Span>
void for_each_disc_span(int cx, int cy, int r, Span&& span) {
  const auto rows = [&](int dy, int half_width) {
    span(cy + dy, cx - half_width, cx + half_width);
    if (dy != 0) span(cy - dy, cx - half_width, cx + half_width);
  };
  int previous_x = 0, previous_y = r;
  bool first = true;
  for_each_circle_octant_point(r, [&](int x, int y) {
    // Rows +-y: emitted once y is final, with the last (widest) x of that row.
    if (!first && y != previous_y) rows(previous_y, previous_x);
    rows(x, y);  // rows +-x, one per octant column
    first = false;
    previous_x = x;
    previous_y = y;
  });
  if (previous_y != previous_x) rows(previous_y, previous_x);  // x == y: row x was just emitted
}

// Canvas versions, clipped to the canvas; they return the number of pixels written.
// Precondition for all functions here: r >= 0 and cx +- r, cy +- r fit in an int.
std::size_t draw_circle(Canvas& canvas, int cx, int cy, int r, Rgba8 color);
std::size_t fill_circle(Canvas& canvas, int cx, int cy, int r, Rgba8 color);

}  // namespace sightline::raster
