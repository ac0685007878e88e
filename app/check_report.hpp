// The check's report: JSON (per view and totals) and a readable summary table.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "check/color_comparison.hpp"
#include "check/frame_comparison.hpp"
#include <sightline/camera.hpp>

namespace sightline::check {

struct MethodResult {
  std::string method;
  FrameComparison comparison;
  double frame_ms = 0.0;
  std::optional<ColorStats> color;  // for compositing methods on scenes with translucent meshes
};

struct ViewResult {
  std::string name;
  Camera camera;
  double reference_ms = 0.0;
  std::vector<MethodResult> methods;
};

nlohmann::json comparison_json(const ComparisonStats& s);

// The whole report: settings, views (with listed error pixels) and per-method totals.
nlohmann::json check_report_json(const std::string& scene, int subpixel_bits, double snap_tolerance_px,
                                 const std::vector<ViewResult>& views);

// A table with one row per method: covered pixels, edge, depth_tie, error, (edge + tie) / covered,
// depth difference max and RMS; a colour table for methods with a colour comparison; then the
// first error pixels if any.
std::string check_summary(const std::vector<ViewResult>& views);

}  // namespace sightline::check
