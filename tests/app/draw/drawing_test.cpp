// The drawing format and `sightline draw`: bad drawings fail naming the shape index and field,
// the shipped examples render, and shapes mean what the format says.
#include "app/draw/drawing.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

#include <sightline/error.hpp>
#include "raster/image_io.hpp"
#include "raster/line_midpoint.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline::draw {
namespace {

namespace fs = std::filesystem;

using sightline::testing::CliResult;

CliResult run(std::vector<std::string> args) { return sightline::testing::run_sightline(std::move(args)); }

class Draw : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / (std::string("sightline_draw_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// A drawing around one shape.
std::string with_shape(const std::string& shape) {
  return R"({"width": 32, "height": 24, "shapes": [)" + shape + "]}";
}

struct BadDrawing {
  std::string text, problem;
};

const std::vector<BadDrawing>& bad_drawings() {
  static const std::vector<BadDrawing> cases{
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5, 5], "color": [255, 0, 0]},
                     {"type": "circle", "center": [5, 5], "radius": -2, "color": [255, 0, 0]})"),
       "shapes[1].radius: expected a non-negative integer, got -2"},
      {"{\"width\": 32,\n \"height\": 24,\n \"shapes\": [}", "line 3, column 13: JSON syntax error"},
      {with_shape(R"({"type": "elipse", "color": [1, 2, 3]})"),
       "shapes[0].type: unknown shape type 'elipse' (expected line, circle, polygon, flood_fill, boundary_fill, "
       "clip_line or clip_polygon)"},
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5, 5]})"), "shapes[0]: missing required key 'color'"},
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5, 5], "color": [1, 300, 3]})"),
       "shapes[0].color[1]: expected an integer in [0, 255], got 300"},
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5, 5], "colour": [1, 2, 3]})"),
       "shapes[0]: unknown key 'colour'"},
      {with_shape(R"({"type": "clip_line", "from": [0, 0], "to": [5, 5], "window": [50, 5, 5, 40], "color": [1, 2, 3]})"),
       "shapes[0].window: xmin 50 is greater than xmax 5"},
      {with_shape(R"({"type": "flood_fill", "seed": [1, 1], "color": [1, 2, 3], "connectivity": 6})"),
       "shapes[0].connectivity: expected 4 or 8, got 6"},
      {with_shape(R"({"type": "polygon", "points": [[0, 0], [9, 0], [0, 9]], "color": [1, 2, 3], "rule": "winding"})"),
       "shapes[0].rule: unknown fill rule 'winding' (expected evenodd or nonzero)"},
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5, 5], "color": [1, 2, 3], "algorithm": "wu"})"),
       "shapes[0].algorithm: unknown line algorithm 'wu' (expected midpoint or dda)"},
      {with_shape(R"({"type": "clip_line", "from": [0, 0], "to": [5, 5], "window": [0, 0, 5, 5], "color": [1, 2, 3],
                      "algorithm": "sutherland"})"),
       "shapes[0].algorithm: unknown clipping algorithm 'sutherland' (expected cohen_sutherland or liang_barsky)"},
      {with_shape(R"({"type": "polygon", "points": [[0, 0], [9, 0]], "color": [1, 2, 3]})"),
       "shapes[0].points: a polygon needs at least 3 points, got 2"},
      {with_shape(R"({"type": "polygon", "points": [[0, 0], [1e10, 0], [0, 9]], "color": [1, 2, 3]})"),
       "shapes[0].points[1][0]: 10000000000 is outside [-2097152, 2097152]"},
      {with_shape(R"({"type": "polygon", "points": [[0, 0], [9, "a"], [0, 9]], "color": [1, 2, 3]})"),
       "shapes[0].points[1][1]: expected a number, got string"},
      {R"({"width": 0, "height": 24, "shapes": []})", "width: expected an integer in [1, 16384], got 0"},
      {R"({"width": 32, "height": 24.5, "shapes": []})", "height: expected an integer in [1, 16384], got 24.5"},
      {R"({"width": 32, "height": 24})", "missing required key 'shapes'"},
      {R"({"width": 32, "height": 24, "shapes": {}})", "shapes: expected an array, got object"},
      {R"([1, 2])", "expected a JSON object at the top level"},
      {with_shape("5"), "shapes[0]: expected a shape object, got 5"},
      {with_shape(R"({"type": "circle", "center": [5, 5], "radius": 3, "color": [1, 2, 3], "filled": "yes"})"),
       "shapes[0].filled: expected true or false, got \"yes\""},
      {with_shape(R"({"type": "line", "from": [0, 0, 0], "to": [5, 5], "color": [1, 2, 3]})"),
       "shapes[0].from: expected [x, y] (2 integers), got array"},
      {with_shape(R"({"type": "line", "from": [0, 0], "to": [5000000, 5], "color": [1, 2, 3]})"),
       "shapes[0].to[0]: expected an integer in [-1048576, 1048576], got 5000000"},
      {with_shape(R"({"type": "clip_polygon", "points": [[0, 0], [9, 0], [0, 9]], "color": [1, 2, 3],
                      "convex_window": [[0, 0], [8, 0], [1, 1], [0, 8]]})"),
       "shapes[0].convex_window: the window is not convex"},
      {with_shape(R"({"type": "clip_polygon", "points": [[0, 0], [9, 0], [0, 9]], "color": [1, 2, 3],
                      "window": [0, 0, 4, 4], "convex_window": [[0, 0], [8, 0], [0, 8]]})"),
       "shapes[0]: give exactly one of 'window' and 'convex_window'"},
      {with_shape(R"({"type": "boundary_fill", "seed": [1, 1], "color": [1, 2, 3]})"),
       "shapes[0]: missing required key 'boundary'"},
  };
  return cases;
}

TEST_F(Draw, EveryBadDrawingFailsNamingTheFileShapeAndField) {
  for (const BadDrawing& bad : bad_drawings()) {
    const std::string file = write("bad_drawing.json", bad.text);
    const CliResult r = run({"draw", file, "-o", path("out.png")});
    EXPECT_EQ(r.status, 1) << bad.problem;
    EXPECT_NE(r.err.find("sightline: error: " + file + ": " + bad.problem), std::string::npos)
        << "expected: " << bad.problem << "\ngot: " << r.err;
    EXPECT_FALSE(fs::exists(path("out.png"))) << bad.problem;
  }
}

TEST_F(Draw, MissingFileAndMissingOutputAreReported) {
  CliResult r = run({"draw", path("nope.json"), "-o", path("out.png")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nope.json"), std::string::npos);
  r = run({"draw", (sightline::testing::data_dir() / "drawing.json").string()});
  EXPECT_EQ(r.status, 2);  // -o is required
}

TEST_F(Draw, TheIssueExampleRendersAsItsShapesSay) {
  const std::string example = (sightline::testing::data_dir() / "drawing.json").string();
  const CliResult r = run({"draw", example, "-o", path("drawing.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  int width = 0, height = 0;
  const std::vector<Rgba8> png = raster::read_rgba8_image(path("drawing.png"), width, height);
  EXPECT_EQ(width, 64);
  EXPECT_EQ(height, 48);
  const raster::Canvas canvas = render_drawing(load_drawing(example));
  EXPECT_EQ(png, canvas.pixels);
  // The 4-connected flood from the black seed leaks through the diagonal steps of the 8-connected
  // circle and line, and the 8-connected boundary fill then takes everything that is not white:
  // only the white line and the clipped yellow line are left on blue.
  const Rgba8 white{255, 255, 255, 255}, blue{0, 0, 255, 255}, yellow{255, 255, 0, 255};
  EXPECT_EQ(canvas.at(60, 20), white);  // the white line's end, right of the clip window's exit
  EXPECT_EQ(canvas.at(5, 9), yellow);   // the clipped line enters the window at (5, 9.17)
  EXPECT_EQ(canvas.at(50, 22), yellow); // and leaves it at (50, 21.67)
  EXPECT_EQ(canvas.at(32, 24), blue);   // the circle's centre
  EXPECT_EQ(canvas.at(32, 14), blue);   // the red circle itself, recoloured by the boundary fill
  for (const Rgba8& p : canvas.pixels) EXPECT_TRUE(p == white || p == blue || p == yellow);
}

TEST_F(Draw, TheShowcaseRenders) {
  const CliResult r = run({"draw", (sightline::testing::data_dir() / "drawing_showcase.json").string(), "--out",
                           path("showcase.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("showcase.png")));
}

TEST(Drawing, ClipPolygonPixelWindowIsInclusive) {
  // A big square clipped to pixels 2..5 in x and 3..4 in y fills exactly those pixels.
  const Drawing d = parse_drawing(with_shape(R"({"type": "clip_polygon", "points": [[-5, -5], [40, -5], [40, 40], [-5, 40]],
                                                 "window": [2, 3, 5, 4], "color": [9, 9, 9]})"),
                                  "test");
  const raster::Canvas canvas = render_drawing(d);
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x)
      EXPECT_EQ(canvas.at(x, y) == Rgba8(9, 9, 9, 255), x >= 2 && x <= 5 && y >= 3 && y <= 4) << x << ", " << y;
}

TEST(Drawing, ClipLineDrawsTheMidpointLineBetweenTheRoundedEndsInsideTheWindow) {
  for (const char* algorithm : {"cohen_sutherland", "liang_barsky"}) {
    const Drawing d = parse_drawing(with_shape(std::string(R"({"type": "clip_line", "from": [-10, 2], "to": [40, 21],
        "window": [3, 4, 25, 18], "color": [7, 7, 7], "algorithm": ")") + algorithm + "\"}"),
                                    "test");
    const raster::Canvas canvas = render_drawing(d);
    // Enters at x = 3: y = 2 + 13 * 19 / 50 = 6.94 -> 7; leaves at y = 18: x = -10 + 16 * 50 / 19 = 32.1 > 25, so at
    // x = 25: y = 2 + 35 * 19 / 50 = 15.3 -> 15.
    raster::Canvas expected = raster::make_canvas(32, 24, {0, 0, 0, 255});
    raster::draw_line_midpoint(expected, 3, 7, 25, 15, {7, 7, 7, 255});
    EXPECT_EQ(canvas.pixels, expected.pixels) << algorithm;
  }
}

TEST(Drawing, DefaultsAndAlphaAreRead) {
  const Drawing d = parse_drawing(R"({"width": 4, "height": 3, "background": [1, 2, 3, 4], "shapes": [
      {"type": "line", "from": [0, 0], "to": [3, 2], "color": [5, 6, 7]},
      {"type": "circle", "center": [1, 1], "radius": 0, "color": [5, 6, 7]},
      {"type": "polygon", "points": [[0, 0], [4, 0], [0, 3]], "color": [5, 6, 7]},
      {"type": "flood_fill", "seed": [3, 2], "color": [5, 6, 7]}]})",
                                  "test");
  EXPECT_EQ(d.background, Rgba8(1, 2, 3, 4));
  ASSERT_EQ(d.shapes.size(), 4u);
  EXPECT_EQ(std::get<LineShape>(d.shapes[0]).algorithm, LineAlgorithm::Midpoint);
  EXPECT_EQ(std::get<LineShape>(d.shapes[0]).color, Rgba8(5, 6, 7, 255));
  EXPECT_FALSE(std::get<CircleShape>(d.shapes[1]).filled);
  EXPECT_EQ(std::get<PolygonShape>(d.shapes[2]).rule, raster::FillRule::EvenOdd);
  EXPECT_EQ(std::get<FloodFillShape>(d.shapes[3]).connectivity, raster::Connectivity::Four);
}

}  // namespace
}  // namespace sightline::draw
