// Midpoint lines (Bresenham 1965; Pitteway 1967): integer only, every octant, endpoints inclusive.
//
// Pixel rule. The major axis is x when |dx| >= |dy|, else y. Each major coordinate from the
// first endpoint to the second gets exactly one pixel: the one whose minor coordinate is nearest
// the exact line through the two endpoint pixels (treated as points, raster/canvas.hpp).
// Tie rule: when the line passes exactly through the midpoint between two candidate pixels, the
// one with the smaller minor coordinate wins (the upper one for x-major lines, the left one for
// y-major lines). The rule depends on the line only, not on its direction, so A -> B and B -> A
// set the same pixels; a diagonal (|dx| == |dy|) never ties.
//
// Integer form. With k steps along the major axis from the first endpoint, du = major length,
// a = |minor length|, the minor offset is m(k) = floor((2 k a + c) / (2 du)), where c = du - 1
// when the minor coordinate grows (round half down) and c = du when it shrinks (so the smaller
// coordinate still wins). The loop keeps the remainder of that division: adding 2a per step and
// taking one minor step whenever it reaches 2 du is exactly the midpoint decision (the sign of the
// implicit line function at the midpoint between the two candidates), started so the tie rule
// holds. Any step can be started directly from the closed form, which is how a line is clipped
// to the canvas without changing one of its pixels.
#pragma once

#include <cstddef>
#include <cstdint>

#include "raster/canvas.hpp"

namespace sightline::raster {

// A line in the midpoint algorithm's canonical form.
struct MidpointLine {
  int x0 = 0, y0 = 0;            // first pixel
  bool x_major = true;
  int major_step = 1;            // +1 or -1 along the major axis
  int minor_step = 1;            // +1 or -1 along the minor axis
  std::int64_t steps = 0;        // du: pixels - 1
  std::int64_t two_major = 0;    // 2 du
  std::int64_t two_minor = 0;    // 2 a
  std::int64_t offset = 0;       // c: the tie rule (see the file comment)
};

MidpointLine setup_midpoint_line(int x0, int y0, int x1, int y1);

// plot(x, y) for each pixel of the line from (x0, y0) to (x1, y1), in that order, each once.
template <class Plot>
void for_each_midpoint_line_pixel(int x0, int y0, int x1, int y1, Plot&& plot) {
  const MidpointLine line = setup_midpoint_line(x0, y0, x1, y1);
  int u = line.x_major ? x0 : y0;  // major coordinate
  int v = line.x_major ? y0 : x0;  // minor coordinate
  std::int64_t remainder = line.offset;  // (2 k a + c) mod 2 du; c < 2 du whenever du > 0
  for (std::int64_t k = 0;; ++k) {
    if (line.x_major)
      plot(u, v);
    else
      plot(v, u);
    if (k == line.steps) break;
    u += line.major_step;
    remainder += line.two_minor;
    if (remainder >= line.two_major) {  // the line passed the midpoint: take a minor step
      remainder -= line.two_major;
      v += line.minor_step;
    }
  }
}

// Draws the line into the canvas, clipped to it exactly: the pixels set are those of
// for_each_midpoint_line_pixel that lie on the canvas. Any int coordinates are allowed.
// Returns the number of pixels written. For speed the loop runs from both ends at once (and, on
// long lines, from the middle too): independent chains of the same exact steps.
std::size_t draw_line_midpoint(Canvas& canvas, int x0, int y0, int x1, int y1, Rgba8 color);

}  // namespace sightline::raster
