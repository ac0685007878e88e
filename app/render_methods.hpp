// The renderers the commands can choose by name, behind one call that also reports statistics.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/backface.hpp"
#include "raster/fixed_point.hpp"
#include <sightline/frame.hpp>
#include "raster/render_zbuffer.hpp"
#include "raycast/ray_caster.hpp"

namespace CLI {
class App;
}

namespace sightline::app {

class BspCache;

struct RenderSettings {
  int subpixel_bits = raster::kDefaultSubpixelBits;
  raster::CullMode cull = raster::CullMode::Auto;
  raster::RasterPath raster = raster::RasterPath::Fast;  // z-buffer: fast (tiled, SIMD) or the scalar reference
  raster::DepthFormat depth_format = raster::DepthFormat::InverseW;  // z-buffer depth storage
  raycast::RayCasterOptions raycast;
  std::shared_ptr<BspCache> bsp;  // where "bsp" gets its tree (null: the default cache, per call)
  bool record_layers = false;     // compositing methods also return what they drew at each pixel
};

struct RenderOutcome {
  Frame frame;
  nlohmann::json stats;     // per-method counters and stage timings (ms)
  bool composited = false;  // colour blends translucent meshes (else they are drawn opaque)
  std::vector<std::vector<std::uint32_t>> layers{};  // per pixel, drawing order (record_layers)
};

// Adds --raster reference|fast (the z-buffer path) and --depth-format to a command, bound to
// settings.raster and settings.depth_format.
void add_raster_option(CLI::App& command, RenderSettings& settings);

// Names accepted by render_with, in a stable order.
const std::vector<std::string>& method_names();

// Renders one frame. Throws UsageError for an unknown method.
RenderOutcome render_with(const std::string& method, const Scene& scene, const Camera& camera,
                          const RenderSettings& settings);

}  // namespace sightline::app
