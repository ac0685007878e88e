#include "check/plane_samples.hpp"

#include <algorithm>
#include <cmath>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::check {

PlaneSamples bin_plane_samples(const ViewTransform& view) {
  PlaneSamples s{LensKey::of(view)};
  const std::size_t width = static_cast<std::size_t>(view.width), count = width * static_cast<std::size_t>(view.height);
  s.position.resize(count);
  std::vector<glm::dvec4> row_bounds(static_cast<std::size_t>(view.height));  // lo_x, hi_x, lo_y, hi_y
  tbb::parallel_for(tbb::blocked_range<int>(0, view.height, 8), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y) {
      glm::dvec4 b(INFINITY, -INFINITY, INFINITY, -INFINITY);
      for (int x = 0; x < view.width; ++x) {
        const glm::dvec2 p = view.pixel_sample(x, y);
        s.position[static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x)] = p;
        b = {std::min(b[0], p.x), std::max(b[1], p.x), std::min(b[2], p.y), std::max(b[3], p.y)};
      }
      row_bounds[static_cast<std::size_t>(y)] = b;
    }
  });
  s.lo_x = s.lo_y = INFINITY, s.hi_x = s.hi_y = -INFINITY;
  for (const glm::dvec4& b : row_bounds)
    s.lo_x = std::min(s.lo_x, b[0]), s.hi_x = std::max(s.hi_x, b[1]), s.lo_y = std::min(s.lo_y, b[2]), s.hi_y = std::max(s.hi_y, b[3]);
  const auto cells = [&] { return (std::floor((s.hi_x - s.lo_x) / s.cell) + 1.0) * (std::floor((s.hi_y - s.lo_y) / s.cell) + 1.0); };
  while (cells() > 2.0 * static_cast<double>(count)) s.cell *= 2.0;
  s.columns = static_cast<int>(std::floor((s.hi_x - s.lo_x) / s.cell)) + 1;
  s.rows = static_cast<int>(std::floor((s.hi_y - s.lo_y) / s.cell)) + 1;
  const auto cell_of = [&](const glm::dvec2& p) {
    const int i = std::min(s.columns - 1, static_cast<int>((p.x - s.lo_x) / s.cell));
    const int j = std::min(s.rows - 1, static_cast<int>((p.y - s.lo_y) / s.cell));
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(s.columns) + static_cast<std::size_t>(i);
  };
  // A counting sort by cell, in pixel order within a cell.
  s.start.assign(static_cast<std::size_t>(s.columns) * static_cast<std::size_t>(s.rows) + 1, 0);
  for (const glm::dvec2& p : s.position) ++s.start[cell_of(p) + 1];
  for (std::size_t c = 1; c < s.start.size(); ++c) s.start[c] += s.start[c - 1];
  s.pixels.resize(count);
  std::vector<std::uint32_t> next(s.start.begin(), s.start.end() - 1);
  for (std::size_t i = 0; i < count; ++i) s.pixels[next[cell_of(s.position[i])]++] = static_cast<std::uint32_t>(i);
  return s;
}

}  // namespace sightline::check
