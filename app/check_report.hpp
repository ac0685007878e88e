// The check's report: JSON (per view and totals) and a readable summary table.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <sightline/checker.hpp>

namespace sightline::app {

nlohmann::json comparison_json(const ComparisonStats& s);

// The whole report: settings, views (with listed error pixels) and per-method totals.
nlohmann::json check_report_json(const std::string& scene, int subpixel_bits, double snap_tolerance_px,
                                 const std::vector<ViewCheck>& views);

// A table with one row per method: covered pixels, edge, depth_tie, error, (edge + tie) / covered,
// depth difference max and RMS; a colour table for methods with a colour comparison; then the
// first error pixels if any.
std::string check_summary(const std::vector<ViewCheck>& views);

}  // namespace sightline::app
