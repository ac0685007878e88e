#include "app/antialias.hpp"

#include "app/bsp_cache.hpp"
#include "bsp/exact_coverage.hpp"
#include <sightline/error.hpp>
#include "raycast/supersample_raycast.hpp"

namespace sightline::app {

AaMethod parse_aa_method(const std::string& text) {
  if (text == "exact") return {true, {}};
  return {false, parse_sampling(text, "--aa")};
}

std::string aa_method_name(const AaMethod& method) { return method.exact ? "exact" : sampling_name(method.sampling); }

LinearImage render_antialiased(AaContext& context, const Camera& camera, const AaMethod& method,
                                       const PixelFilter& filter, nlohmann::json* stats) {
  const Scene& scene = *context.scene;
  nlohmann::json local;
  nlohmann::json& out = stats ? *stats : local;
  out["aa"] = aa_method_name(method);
  out["filter"] = {{"kind", filter_name(filter.kind)}, {"radius", filter.radius}};
  if (method.exact) {
    if (!context.settings.bsp) context.settings.bsp = std::make_shared<BspCache>();
    const bsp::BspTree& tree = context.settings.bsp->tree_for(scene);
    bsp::ExactCoverageStats s;
    bsp::CoverageImage image = bsp::render_exact_coverage(scene, tree, camera, {filter, context.settings.cull}, &s);
    out["exact"] = {{"fragments", s.fragments},       {"fragments_culled", s.fragments_culled},
                    {"fragments_clipped", s.fragments_clipped}, {"pixel_visits", s.pixel_visits},
                    {"visible_parts", s.visible_parts}, {"max_pieces", s.max_pieces},
                    {"ms", s.ms}};
    return {image.width, image.height, std::move(image.color)};
  }
  SupersampleStats s;
  LinearImage image;
  if (pattern_is_shared(method.sampling.pattern)) {
    raster::ZBufferOptions options;
    options.subpixel_bits = context.settings.subpixel_bits;
    options.cull = context.settings.cull;
    image = raster::render_supersampled_zbuffer(scene, camera, method.sampling, filter, options, &s);
    out["visibility"] = "zbuffer";
  } else {
    if (!context.caster) context.caster = std::make_unique<raycast::RayCaster>(scene, context.settings.raycast);
    image = raycast::render_supersampled_raycast(scene, *context.caster, camera, method.sampling, filter, &s);
    out["visibility"] = "raycast";
  }
  out["supersample"] = {{"frames", s.frames}, {"samples", s.samples}, {"visibility_ms", s.visibility_ms}, {"filter_ms", s.filter_ms}};
  return image;
}

}  // namespace sightline::app
