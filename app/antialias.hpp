// Anti-aliased rendering for the commands: one name per method (raster/sample_pattern.hpp names,
// plus "exact" for exact area sampling), one filter, and the engine renderer that resolves the
// samples' visibility: the z-buffer for patterns shared by all pixels, the Embree caster for
// patterns drawn per pixel, the BSP tree for exact coverage.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/render_methods.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "core/pixel_filter.hpp"
#include "core/sample_pattern.hpp"
#include "raster/supersample.hpp"

namespace sightline::app {

struct AaMethod {
  bool exact = false;             // exact area sampling (bsp/exact_coverage.hpp)
  SamplingSpec sampling;  // else supersampling with this pattern
};

// "exact" or a sampling name (throws Error("--aa", ...) otherwise).
AaMethod parse_aa_method(const std::string& text);
std::string aa_method_name(const AaMethod& method);

// What AA rendering keeps between frames of one scene: the ray caster and the BSP tree.
struct AaContext {
  const Scene* scene = nullptr;
  RenderSettings settings;  // cull, subpixel bits; settings.bsp supplies the tree for "exact"
  std::unique_ptr<raycast::RayCaster> caster;  // built on first use

  AaContext(const Scene& s, RenderSettings r) : scene(&s), settings(std::move(r)) {}
};

// Renders the linear anti-aliased image; stats receives the method's counters and timings.
LinearImage render_antialiased(AaContext& context, const Camera& camera, const AaMethod& method,
                                       const PixelFilter& filter, nlohmann::json* stats = nullptr);

}  // namespace sightline::app
