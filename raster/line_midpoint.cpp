#include "raster/line_midpoint.hpp"

#include <algorithm>
#include <cstdlib>

#include "raster/exact_int_p.hpp"

namespace sightline::raster {
namespace {

using detail::ceil_div;
using detail::floor_div;
using detail::Int128;

// The range [first, last] of steps k whose pixel lies on a canvas of `major_size` by
// `minor_size` (along the line's axes); first > last when none does.
struct StepRange {
  std::int64_t first = 0, last = -1;
};

StepRange steps_on_canvas(const MidpointLine& line, int major_size, int minor_size) {
  const Int128 u0 = line.x_major ? line.x0 : line.y0, v0 = line.x_major ? line.y0 : line.x0;
  Int128 first = 0, last = line.steps;
  // Major axis: u0 + major_step * k in [0, major_size - 1].
  if (line.major_step > 0) {
    first = std::max(first, -u0);
    last = std::min(last, major_size - 1 - u0);
  } else {
    first = std::max(first, u0 - (major_size - 1));
    last = std::min(last, u0);
  }
  // Minor axis: the offset m(k) (non-decreasing in k) must stay in [low, high].
  const Int128 low = line.minor_step > 0 ? -v0 : v0 - (minor_size - 1);
  const Int128 high = line.minor_step > 0 ? minor_size - 1 - v0 : v0;
  if (line.two_minor == 0) {
    if (low > 0 || high < 0) return {};  // m(k) == 0 for every k
  } else {
    const Int128 two_du = line.two_major, two_a = line.two_minor, c = line.offset;
    // m(k) >= low  <=>  2ka + c >= 2du low;  m(k) <= high  <=>  2ka + c < 2du (high + 1).
    first = std::max(first, ceil_div(two_du * low - c, two_a));
    last = std::min(last, floor_div(two_du * (high + 1) - c - 1, two_a));
  }
  if (first > last) return {};
  return {static_cast<std::int64_t>(first), static_cast<std::int64_t>(last)};
}

// The loop's state at one step: the pixel's index and the remainder (2 k a + c) mod 2 du.
struct Walker {
  std::ptrdiff_t index = 0;
  std::int64_t remainder = 0;
};

// The walker at step k, from the closed form (see the header). Precondition: du > 0 and step k's
// pixel is on the canvas.
Walker walker_at(const MidpointLine& line, std::int64_t k, int width) {
  const Int128 n = Int128{k} * line.two_minor + line.offset;  // >= 0
  const auto minor_offset = static_cast<std::int64_t>(n / line.two_major);
  const std::int64_t u = (line.x_major ? line.x0 : line.y0) + line.major_step * k;
  const std::int64_t v = (line.x_major ? line.y0 : line.x0) + line.minor_step * minor_offset;
  const std::int64_t x = line.x_major ? u : v, y = line.x_major ? v : u;
  return {static_cast<std::ptrdiff_t>(y * width + x), static_cast<std::int64_t>(n % line.two_major)};
}

struct Strides {
  std::ptrdiff_t major = 0, minor = 0;  // index steps
  std::int64_t two_minor = 0, two_major = 0;
};

// One major step, and a minor step once the remainder reaches 2 du; backwards, the same step
// undone. Branch-free: the minor steps of a random slope follow no pattern a predictor could learn.
inline void step_forward(Walker& w, const Strides& s) {
  w.remainder += s.two_minor;
  const bool minor = w.remainder >= s.two_major;
  w.remainder -= minor ? s.two_major : 0;
  w.index += s.major + (minor ? s.minor : 0);
}
inline void step_backward(Walker& w, const Strides& s) {
  w.remainder -= s.two_minor;
  const bool minor = w.remainder < 0;
  w.remainder += minor ? s.two_major : 0;
  w.index -= s.major + (minor ? s.minor : 0);
}

// The count pixels from `first` to `last`, walked from both ends at once: two independent
// dependency chains (a line's pixels do not depend on its direction).
void walk_between(Rgba8* pixels, Walker first, Walker last, const Strides& s, std::int64_t count, Rgba8 color) {
  for (std::int64_t k = 0; k < count / 2; ++k) {
    pixels[first.index] = color;
    pixels[last.index] = color;
    step_forward(first, s);
    step_backward(last, s);
  }
  if (count % 2) pixels[first.index] = color;  // the middle pixel, where the two walks meet
}

// Four chains: the halves [a0, a1] (count_a pixels) and [b0, b1] walked from both ends together;
// what is left of each is finished by walk_between.
void walk_halves(Rgba8* pixels, Walker a0, Walker a1, Walker b0, Walker b1, const Strides& s, std::int64_t count_a,
                 std::int64_t count_b, Rgba8 color) {
  const std::int64_t together = std::min(count_a, count_b) / 2;
  for (std::int64_t k = 0; k < together; ++k) {
    pixels[a0.index] = color;
    pixels[a1.index] = color;
    pixels[b0.index] = color;
    pixels[b1.index] = color;
    step_forward(a0, s);
    step_backward(a1, s);
    step_forward(b0, s);
    step_backward(b1, s);
  }
  walk_between(pixels, a0, a1, s, count_a - 2 * together, color);
  walk_between(pixels, b0, b1, s, count_b - 2 * together, color);
}

}  // namespace

MidpointLine setup_midpoint_line(int x0, int y0, int x1, int y1) {
  const std::int64_t dx = std::int64_t{x1} - x0, dy = std::int64_t{y1} - y0;
  MidpointLine line;
  line.x0 = x0;
  line.y0 = y0;
  line.x_major = std::llabs(dx) >= std::llabs(dy);
  const std::int64_t du = line.x_major ? dx : dy, dv = line.x_major ? dy : dx;
  line.major_step = du < 0 ? -1 : 1;
  line.minor_step = dv < 0 ? -1 : 1;
  line.steps = std::llabs(du);
  line.two_major = 2 * line.steps;
  line.two_minor = 2 * std::llabs(dv);
  line.offset = dv >= 0 ? line.steps - 1 : line.steps;  // ties go to the smaller minor coordinate
  return line;
}

std::size_t draw_line_midpoint(Canvas& canvas, int x0, int y0, int x1, int y1, Rgba8 color) {
  if (canvas.width <= 0 || canvas.height <= 0) return 0;
  const MidpointLine line = setup_midpoint_line(x0, y0, x1, y1);
  if (line.steps == 0) {
    if (!canvas.contains(x0, y0)) return 0;
    canvas.at(x0, y0) = color;
    return 1;
  }

  // Clip: the steps on the canvas and the loop's exact state at both ends of them. A line with
  // both ends on the canvas needs no arithmetic: at step du the remainder is back to c.
  StepRange range{0, line.steps};
  Walker first{static_cast<std::ptrdiff_t>(canvas.index(x0, y0)), line.offset};
  Walker last{static_cast<std::ptrdiff_t>(canvas.index(x1, y1)), line.offset};
  if (!canvas.contains(x0, y0) || !canvas.contains(x1, y1)) {
    const int major_size = line.x_major ? canvas.width : canvas.height;
    const int minor_size = line.x_major ? canvas.height : canvas.width;
    range = steps_on_canvas(line, major_size, minor_size);
    if (range.first > range.last) return 0;
    first = walker_at(line, range.first, canvas.width);
    last = walker_at(line, range.last, canvas.width);
  }

  // Walk: long lines in four chains (two more closed-form starts pay for themselves), short
  // ones in two.
  const std::ptrdiff_t row = canvas.width;
  const Strides strides{line.x_major ? line.major_step : line.major_step * row,
                        line.x_major ? line.minor_step * row : line.minor_step, line.two_minor, line.two_major};
  const std::int64_t count = range.last - range.first + 1;
  if (count >= 128) {
    const std::int64_t mid = range.first + count / 2;
    walk_halves(canvas.pixels.data(), first, walker_at(line, mid - 1, canvas.width), walker_at(line, mid, canvas.width),
                last, strides, count / 2, count - count / 2, color);
  } else {
    walk_between(canvas.pixels.data(), first, last, strides, count, color);
  }
  return static_cast<std::size_t>(count);
}

}  // namespace sightline::raster
