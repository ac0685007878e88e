// The engine's typed statistics as the JSON the command writes (--stats, reports).
#pragma once

#include <nlohmann/json.hpp>

#include <sightline/options.hpp>
#include <sightline/stats.hpp>

namespace sightline::app {

// A frame's statistics: the method's counters and stage timings (ms). `options` are those the
// frame was rendered with.
nlohmann::json render_stats_json(const RenderStats& stats, const RenderOptions& options);

nlohmann::json primitive_stats_json(const PrimitiveStats& p);

// Anti-aliasing: the method, the filter and its counters.
nlohmann::json antialias_stats_json(const AntiAliasStats& stats, const AntiAliasing& aa);

}  // namespace sightline::app
