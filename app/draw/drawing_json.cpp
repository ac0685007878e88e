// Reading drawing JSON (app/draw/drawing.hpp): every field checked, every error naming the shape
// index and the field. Uses mesh's JSON reader for syntax positions and field paths.
#include <cmath>
#include <fmt/format.h>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "app/draw/drawing.hpp"
#include <sightline/camera.hpp>
#include <sightline/error.hpp>
#include "mesh/json_read_p.hpp"
#include "mesh/read_file_p.hpp"
#include "raster/clip_polygon_2d.hpp"

namespace sightline::draw {
namespace {

std::string describe(const Json& value) {
  if (value.is_number() || value.is_boolean() || value.is_null()) return value.dump();
  if (value.is_string()) return fmt::format("\"{}\"", value.get<std::string>());
  return value.type_name();
}

int read_integer(const JsonField& f, int low, int high) {
  const Json& v = f.json();
  const double d = v.is_number() ? v.get<double>() : NAN;
  const bool integral = std::isfinite(d) && d == std::floor(d);
  if (integral && d >= low && d <= high) return static_cast<int>(d);
  const std::string expected =
      low == 0 && (!integral || d < 0) ? "a non-negative integer" : fmt::format("an integer in [{}, {}]", low, high);
  f.fail(fmt::format("expected {}, got {}", expected, describe(v)));
}

glm::ivec2 read_pixel(const JsonField& f) {
  if (!f.json().is_array() || f.size() != 2) f.fail(fmt::format("expected [x, y] (2 integers), got {}", describe(f.json())));
  return {read_integer(f.at(0), -kMaxDrawCoordinate, kMaxDrawCoordinate),
          read_integer(f.at(1), -kMaxDrawCoordinate, kMaxDrawCoordinate)};
}

Rgba8 read_color(const JsonField& f) {
  if (!f.json().is_array() || (f.size() != 3 && f.size() != 4))
    f.fail(fmt::format("expected a colour [r, g, b] or [r, g, b, a], got {}", describe(f.json())));
  const auto channel = [&](std::size_t i) { return static_cast<std::uint8_t>(read_integer(f.at(i), 0, 255)); };
  return {channel(0), channel(1), channel(2), f.size() == 4 ? channel(3) : std::uint8_t{255}};
}

std::vector<glm::dvec2> read_points(const JsonField& f, std::size_t minimum, const char* what) {
  f.expect_array();
  if (f.size() < minimum) f.fail(fmt::format("{} needs at least {} points, got {}", what, minimum, f.size()));
  std::vector<glm::dvec2> points;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const JsonField p = f.at(i);
    if (!p.json().is_array() || p.size() != 2) p.fail(fmt::format("expected [x, y] (2 numbers), got {}", describe(p.json())));
    const double limit = raster::kMaxPolygonCoordinate;
    points.push_back({p.at(0).number_in(-limit, limit), p.at(1).number_in(-limit, limit)});
  }
  return points;
}

raster::PixelRect read_window(const JsonField& f) {
  if (!f.json().is_array() || f.size() != 4)
    f.fail(fmt::format("expected [xmin, ymin, xmax, ymax] (4 integers), got {}", describe(f.json())));
  int v[4];
  for (std::size_t i = 0; i < 4; ++i) v[i] = read_integer(f.at(i), -kMaxDrawCoordinate, kMaxDrawCoordinate);
  if (v[0] > v[2]) f.fail(fmt::format("xmin {} is greater than xmax {}", v[0], v[2]));
  if (v[1] > v[3]) f.fail(fmt::format("ymin {} is greater than ymax {}", v[1], v[3]));
  return {v[0], v[1], v[2], v[3]};
}

// One of the named string values.
template <class T>
T read_choice(const JsonField& f, std::initializer_list<std::pair<std::string_view, T>> choices, const char* what) {
  const std::string s = f.string();
  std::string names;
  std::size_t i = 0;
  for (const auto& [name, value] : choices) {
    if (s == name) return value;
    names += fmt::format("{}{}", i == 0 ? "" : (i + 1 == choices.size() ? " or " : ", "), name);
    ++i;
  }
  f.fail(fmt::format("unknown {} '{}' (expected {})", what, s, names));
}

raster::Connectivity read_connectivity(const JsonField& shape) {
  if (!shape.has("connectivity")) return raster::Connectivity::Four;
  const JsonField f = shape["connectivity"];
  const Json& v = f.json();
  if (v.is_number() && (v.get<double>() == 4 || v.get<double>() == 8))
    return v.get<double>() == 4 ? raster::Connectivity::Four : raster::Connectivity::Eight;
  f.fail(fmt::format("expected 4 or 8, got {}", describe(v)));
}

raster::FillRule read_rule(const JsonField& shape) {
  if (!shape.has("rule")) return raster::FillRule::EvenOdd;
  return read_choice<raster::FillRule>(shape["rule"], {{"evenodd", raster::FillRule::EvenOdd},
                                                       {"nonzero", raster::FillRule::NonZero}}, "fill rule");
}

Shape read_clip_polygon(const JsonField& shape) {
  shape.expect_object({"type", "points", "window", "convex_window", "color", "rule"});
  ClipPolygonShape s{read_points(shape.required("points"), 3, "a polygon"), std::nullopt, {},
                     read_color(shape.required("color")), read_rule(shape)};
  if (shape.has("window") == shape.has("convex_window")) shape.fail("give exactly one of 'window' and 'convex_window'");
  if (shape.has("window")) {
    const raster::PixelRect w = read_window(shape["window"]);  // inclusive pixels: continuous up to max + 1
    s.rect = raster::ClipRect{double(w.xmin), double(w.ymin), w.xmax + 1.0, w.ymax + 1.0};
    return s;
  }
  const JsonField window = shape["convex_window"];
  s.convex_window = read_points(window, 3, "a convex window");
  try {
    raster::clip_polygon_to_convex({}, s.convex_window);  // validates the window
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    window.fail(e.detail());
  }
  return s;
}

Shape read_shape(const JsonField& shape) {
  if (!shape.json().is_object()) shape.fail(fmt::format("expected a shape object, got {}", describe(shape.json())));
  const std::string type = shape.required("type").string();
  if (type == "line") {
    shape.expect_object({"type", "from", "to", "color", "algorithm"});
    LineShape s{read_pixel(shape.required("from")), read_pixel(shape.required("to")), read_color(shape.required("color"))};
    if (shape.has("algorithm"))
      s.algorithm = read_choice<LineAlgorithm>(shape["algorithm"], {{"midpoint", LineAlgorithm::Midpoint},
                                                                     {"dda", LineAlgorithm::Dda}}, "line algorithm");
    return s;
  }
  if (type == "circle") {
    shape.expect_object({"type", "center", "radius", "color", "filled"});
    CircleShape s{read_pixel(shape.required("center")), read_integer(shape.required("radius"), 0, kMaxDrawCoordinate),
                  read_color(shape.required("color"))};
    if (shape.has("filled")) {
      if (!shape["filled"].json().is_boolean())
        shape["filled"].fail(fmt::format("expected true or false, got {}", describe(shape["filled"].json())));
      s.filled = shape["filled"].json().get<bool>();
    }
    return s;
  }
  if (type == "polygon") {
    shape.expect_object({"type", "points", "color", "rule"});
    return PolygonShape{read_points(shape.required("points"), 3, "a polygon"), read_color(shape.required("color")),
                        read_rule(shape)};
  }
  if (type == "flood_fill") {
    shape.expect_object({"type", "seed", "color", "connectivity"});
    return FloodFillShape{read_pixel(shape.required("seed")), read_color(shape.required("color")),
                          read_connectivity(shape)};
  }
  if (type == "boundary_fill") {
    shape.expect_object({"type", "seed", "color", "boundary", "connectivity"});
    return BoundaryFillShape{read_pixel(shape.required("seed")), read_color(shape.required("color")),
                             read_color(shape.required("boundary")), read_connectivity(shape)};
  }
  if (type == "clip_line") {
    shape.expect_object({"type", "from", "to", "window", "color", "algorithm"});
    ClipLineShape s{read_pixel(shape.required("from")), read_pixel(shape.required("to")),
                    read_window(shape.required("window")), read_color(shape.required("color"))};
    if (shape.has("algorithm"))
      s.algorithm = read_choice<ClipAlgorithm>(shape["algorithm"], {{"cohen_sutherland", ClipAlgorithm::CohenSutherland},
                                                                     {"liang_barsky", ClipAlgorithm::LiangBarsky}},
                                               "clipping algorithm");
    return s;
  }
  if (type == "clip_polygon") return read_clip_polygon(shape);
  shape["type"].fail(fmt::format(
      "unknown shape type '{}' (expected line, circle, polygon, flood_fill, boundary_fill, clip_line or clip_polygon)",
      type));
}

}  // namespace

Drawing parse_drawing(const std::string& text, const std::string& subject) {
  const Json json = parse_json_text(text, subject);
  const JsonField root(json, "", subject);
  root.expect_object({"width", "height", "background", "shapes"});
  Drawing drawing;
  drawing.width = read_integer(root.required("width"), 1, kMaxImageSide);
  drawing.height = read_integer(root.required("height"), 1, kMaxImageSide);
  if (root.has("background")) drawing.background = read_color(root["background"]);
  const JsonField shapes = root.required("shapes");
  shapes.expect_array();
  for (std::size_t i = 0; i < shapes.size(); ++i) drawing.shapes.push_back(read_shape(shapes.at(i)));
  return drawing;
}

Drawing load_drawing(const std::filesystem::path& path) { return parse_drawing(read_file_bytes(path), path.string()); }

}  // namespace sightline::draw
