// `sightline draw`: a JSON drawing of 2D raster shapes, drawn in order onto a background.
//
// Format (integer coordinates name pixels, x right, y down, row 0 at the top; polygon vertices
// are continuous, pixel (x, y) having its centre at (x + 0.5, y + 0.5); colours are [r, g, b] or
// [r, g, b, a] with integers 0..255):
//   {"width": W, "height": H, "background": [r, g, b],            (background optional, black)
//    "shapes": [
//     {"type": "line", "from": [x, y], "to": [x, y], "color": C, "algorithm": "midpoint" | "dda"},
//     {"type": "circle", "center": [x, y], "radius": r, "color": C, "filled": false},
//     {"type": "polygon", "points": [[x, y], ...], "color": C, "rule": "evenodd" | "nonzero"},
//     {"type": "flood_fill", "seed": [x, y], "color": C, "connectivity": 4 | 8},
//     {"type": "boundary_fill", "seed": [x, y], "color": C, "boundary": C, "connectivity": 4 | 8},
//     {"type": "clip_line", "from": [x, y], "to": [x, y], "window": [xmin, ymin, xmax, ymax],
//      "color": C, "algorithm": "cohen_sutherland" | "liang_barsky"},
//     {"type": "clip_polygon", "points": [[x, y], ...], "window": [xmin, ymin, xmax, ymax] or
//      "convex_window": [[x, y], ...], "color": C, "rule": "evenodd" | "nonzero"}]}
// Defaults: algorithm midpoint / liang_barsky, filled false, rule evenodd, connectivity 4.
// A clip_line window is inclusive pixels; the kept part's ends are rounded to the nearest pixel
// (ties to the smaller coordinate) and drawn with the midpoint line. A clip_polygon "window" is
// the same inclusive pixel rectangle, i.e. the continuous [xmin, xmax + 1] x [ymin, ymax + 1];
// "convex_window" is continuous. The polygon is clipped with Sutherland-Hodgman, then filled.
// Shapes may reach off the canvas; integer coordinates must lie within +-kMaxDrawCoordinate.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>

#include "raster/canvas.hpp"
#include "raster/clip_line.hpp"
#include "raster/polygon_fill.hpp"
#include "raster/span_fill.hpp"

namespace sightline::draw {

inline constexpr int kMaxDrawCoordinate = 1 << 20;

enum class LineAlgorithm { Midpoint, Dda };
enum class ClipAlgorithm { CohenSutherland, LiangBarsky };

struct LineShape {
  glm::ivec2 from{0}, to{0};
  Rgba8 color;
  LineAlgorithm algorithm = LineAlgorithm::Midpoint;
};
struct CircleShape {
  glm::ivec2 center{0};
  int radius = 0;
  Rgba8 color;
  bool filled = false;
};
struct PolygonShape {
  std::vector<glm::dvec2> points;
  Rgba8 color;
  raster::FillRule rule = raster::FillRule::EvenOdd;
};
struct FloodFillShape {
  glm::ivec2 seed{0};
  Rgba8 color;
  raster::Connectivity connectivity = raster::Connectivity::Four;
};
struct BoundaryFillShape {
  glm::ivec2 seed{0};
  Rgba8 color, boundary;
  raster::Connectivity connectivity = raster::Connectivity::Four;
};
struct ClipLineShape {
  glm::ivec2 from{0}, to{0};
  raster::PixelRect window;
  Rgba8 color;
  ClipAlgorithm algorithm = ClipAlgorithm::LiangBarsky;
};
struct ClipPolygonShape {
  std::vector<glm::dvec2> points;
  std::optional<raster::ClipRect> rect;   // "window", converted to continuous coordinates
  std::vector<glm::dvec2> convex_window;  // or "convex_window"
  Rgba8 color;
  raster::FillRule rule = raster::FillRule::EvenOdd;
};

using Shape = std::variant<LineShape, CircleShape, PolygonShape, FloodFillShape, BoundaryFillShape, ClipLineShape,
                           ClipPolygonShape>;

struct Drawing {
  int width = 0, height = 0;
  Rgba8 background{0, 0, 0, 255};
  std::vector<Shape> shapes;
};

// Parses drawing JSON; `subject` (the file name) starts every error:
// "<subject>: shapes[3].radius: expected a non-negative integer, got -2", or the line and column
// of a syntax error. Throws Error(FileFormat, subject, ...).
Drawing parse_drawing(const std::string& text, const std::string& subject);

// Reads and parses a drawing file. Throws FileIo / FileFormat errors naming the path.
Drawing load_drawing(const std::filesystem::path& path);

struct DrawStats {
  std::vector<std::uint64_t> pixels;  // per shape: pixels written (fills: recoloured)
};

// Draws the shapes in order onto the background.
raster::Canvas render_drawing(const Drawing& drawing, DrawStats* stats = nullptr);

}  // namespace sightline::draw
