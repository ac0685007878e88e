// Drawing the shapes of a drawing in order with the raster/ kernels.
#include <type_traits>

#include "app/draw/drawing.hpp"
#include "raster/circle_midpoint.hpp"
#include "raster/clip_line.hpp"
#include "raster/clip_polygon_2d.hpp"
#include "raster/line_dda.hpp"
#include "raster/line_midpoint.hpp"

namespace sightline::draw {
namespace {

std::uint64_t draw_shape(raster::Canvas& canvas, const Shape& shape) {
  return std::visit(
      [&](const auto& s) -> std::uint64_t {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, LineShape>) {
          return s.algorithm == LineAlgorithm::Midpoint
                     ? raster::draw_line_midpoint(canvas, s.from.x, s.from.y, s.to.x, s.to.y, s.color)
                     : raster::draw_line_dda(canvas, s.from.x, s.from.y, s.to.x, s.to.y, s.color);
        } else if constexpr (std::is_same_v<S, CircleShape>) {
          return s.filled ? raster::fill_circle(canvas, s.center.x, s.center.y, s.radius, s.color)
                          : raster::draw_circle(canvas, s.center.x, s.center.y, s.radius, s.color);
        } else if constexpr (std::is_same_v<S, PolygonShape>) {
          return raster::fill_polygon(canvas, s.points, s.rule, s.color).pixels;
        } else if constexpr (std::is_same_v<S, FloodFillShape>) {
          return raster::flood_fill(canvas, s.seed.x, s.seed.y, s.color, s.connectivity).pixels;
        } else if constexpr (std::is_same_v<S, BoundaryFillShape>) {
          return raster::boundary_fill(canvas, s.seed.x, s.seed.y, s.color, s.boundary, s.connectivity).pixels;
        } else if constexpr (std::is_same_v<S, ClipLineShape>) {
          const glm::dvec2 a(s.from), b(s.to);
          const raster::ClipRect window = raster::to_clip_rect(s.window);
          const auto kept = s.algorithm == ClipAlgorithm::CohenSutherland
                                ? raster::clip_line_cohen_sutherland(a, b, window)
                                : raster::clip_line_liang_barsky(a, b, window);
          if (!kept) return 0;
          const glm::ivec2 from = raster::nearest_pixel(kept->from), to = raster::nearest_pixel(kept->to);
          return raster::draw_line_midpoint(canvas, from.x, from.y, to.x, to.y, s.color);
        } else {
          static_assert(std::is_same_v<S, ClipPolygonShape>);
          const std::vector<glm::dvec2> clipped = s.rect ? raster::clip_polygon_to_rect(s.points, *s.rect)
                                                         : raster::clip_polygon_to_convex(s.points, s.convex_window);
          return raster::fill_polygon(canvas, clipped, s.rule, s.color).pixels;
        }
      },
      shape);
}

}  // namespace

raster::Canvas render_drawing(const Drawing& drawing, DrawStats* stats) {
  raster::Canvas canvas = raster::make_canvas(drawing.width, drawing.height, drawing.background);
  if (stats) stats->pixels.clear();
  for (const Shape& shape : drawing.shapes) {
    const std::uint64_t pixels = draw_shape(canvas, shape);
    if (stats) stats->pixels.push_back(pixels);
  }
  return canvas;
}

}  // namespace sightline::draw
