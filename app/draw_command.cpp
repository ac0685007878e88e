// sightline draw DRAWING.json -o out.png: the 2D raster shapes of a drawing (app/draw/drawing.hpp),
// drawn in order onto its background.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>
#include <numeric>

#include "app/commands.hpp"
#include "app/draw/drawing.hpp"
#include "raster/image_io.hpp"

namespace sightline::app {
namespace {

struct DrawArgs {
  std::string drawing, out;
};

void run_draw(const DrawArgs& args) {
  const draw::Drawing drawing = draw::load_drawing(args.drawing);
  draw::DrawStats stats;
  const raster::Canvas canvas = draw::render_drawing(drawing, &stats);
  raster::write_rgba8_image(canvas.width, canvas.height, canvas.pixels, args.out);
  const std::uint64_t pixels = std::accumulate(stats.pixels.begin(), stats.pixels.end(), std::uint64_t{0});
  fmt::print("{}: {}x{}, {} shapes, {} pixels written -> {}\n", args.drawing, canvas.width, canvas.height,
             drawing.shapes.size(), pixels, args.out);
}

}  // namespace

void add_draw_command(CLI::App& root, CommandContext& /*context*/) {
  auto args = std::make_shared<DrawArgs>();
  CLI::App* cmd = root.add_subcommand("draw", "Draw a JSON drawing of lines, circles, fills and clipped shapes");
  cmd->add_option("drawing", args->drawing, "Drawing JSON (format: app/draw/drawing.hpp)")->required();
  cmd->add_option("-o,--out", args->out, "Output image (PNG, or any extension OpenImageIO writes)")->required();
  cmd->callback([args] { run_draw(*args); });
}

}  // namespace sightline::app
