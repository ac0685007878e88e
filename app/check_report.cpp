#include "app/check_report.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/camera_json.hpp"

namespace sightline::app {
namespace {

nlohmann::json counts_json(const ClassCounts& c) {
  return {{"edge", c.edge}, {"depth_tie", c.depth_tie}, {"error", c.error}};
}

// Totals per method across views, in first-seen order.
std::vector<std::pair<std::string, ComparisonStats>> totals(const std::vector<ViewCheck>& views) {
  std::vector<std::pair<std::string, ComparisonStats>> out;
  for (const ViewCheck& v : views)
    for (const MethodCheck& m : v.methods) {
      auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == method_name(m.method); });
      if (it == out.end()) {
        out.emplace_back(std::string(method_name(m.method)), ComparisonStats{});
        it = out.end() - 1;
      }
      it->second += m.comparison.stats;
    }
  return out;
}

double percent(std::uint64_t part, std::uint64_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; }

// Colour totals per method, for the methods that have them.
std::vector<std::pair<std::string, ColorStats>> color_totals(const std::vector<ViewCheck>& views) {
  std::vector<std::pair<std::string, ColorStats>> out;
  for (const ViewCheck& v : views)
    for (const MethodCheck& m : v.methods) {
      if (!m.color) continue;
      auto it = std::find_if(out.begin(), out.end(), [&](const auto& p) { return p.first == method_name(m.method); });
      if (it == out.end()) {
        out.emplace_back(std::string(method_name(m.method)), ColorStats{});
        it = out.end() - 1;
      }
      it->second += *m.color;
    }
  return out;
}

nlohmann::json color_json(const ColorStats& c) {
  nlohmann::json j = {{"reference", "raycast all hits, composited"},
                      {"unit", "8-bit sRGB levels (1/255)"},
                      {"pixels", c.pixels},
                      {"above_one_level", c.above_one_level},
                      {"explained_by_edges", c.explained},
                      {"unexplained", c.unexplained()}};
  for (int ch = 0; ch < 3; ++ch) {
    const char* name = ch == 0 ? "r" : ch == 1 ? "g" : "b";
    j["max"][name] = c.max_levels[static_cast<std::size_t>(ch)];
    j["rms"][name] = c.rms_levels(ch);
  }
  return j;
}

}  // namespace

nlohmann::json comparison_json(const ComparisonStats& s) {
  const ClassCounts all = s.all();
  return {{"pixels", s.pixels},
          {"covered_reference", s.covered_reference},
          {"agree", s.agree},
          {"edge", all.edge},
          {"depth_tie", all.depth_tie},
          {"error", all.error},
          {"edge_plus_tie_percent_of_covered", percent(all.edge + all.depth_tie, s.covered_reference)},
          {"id_mismatch", counts_json(s.id_mismatch)},
          {"hit_miss", counts_json(s.hit_miss)},
          {"depth_rel_max", s.depth_rel_max},
          {"depth_rel_rms", s.depth_rel_rms()}};
}

nlohmann::json check_report_json(const std::string& scene, int subpixel_bits, double snap_tolerance_px,
                                 const std::vector<ViewCheck>& views) {
  nlohmann::json report;
  report["scene"] = scene;
  report["reference"] = "raycast";
  report["subpixel_bits"] = subpixel_bits;
  report["tolerances"] = {{"edge_snap_px", snap_tolerance_px},
                          {"edge_ray_px", "f * 2^-22 * (1 + max |v - o| / depth_v + |eye - o| / depth_min) per triangle"},
                          {"depth_tie", "2^-20 * depth + (|grad d_a| + |grad d_b|) * edge_snap_px + 2^-22 * max |v - o|"}};
  nlohmann::json view_list = nlohmann::json::array();
  for (const ViewCheck& v : views) {
    nlohmann::json jv;
    jv["name"] = v.name;
    jv["camera"] = nlohmann::json::parse(camera_to_json(v.camera));
    jv["reference_ms"] = v.reference_ms;
    const ReferenceStats& r = v.reference_stats;
    jv["reference"] = {{"near_edge", r.near_edge}, {"near_tie", r.near_tie}, {"decided", r.decided},
                       {"corrected", r.corrected}, {"candidates", r.candidates}, {"trace_ms", r.trace_ms},
                       {"certify_ms", r.certify_ms}};
    for (const MethodCheck& m : v.methods) {
      nlohmann::json jm = comparison_json(m.comparison.stats);
      jm["frame_ms"] = m.frame_ms;
      nlohmann::json errors = nlohmann::json::array();
      for (const ErrorPixel& e : m.comparison.errors)
        errors.push_back({{"x", e.x},
                          {"y", e.y},
                          {"method_id", e.method_id == kNoHit ? nlohmann::json(nullptr) : nlohmann::json(e.method_id)},
                          {"method_depth", std::isfinite(e.method_depth) ? nlohmann::json(e.method_depth) : nlohmann::json(nullptr)},
                          {"reference_id", e.reference_id == kNoHit ? nlohmann::json(nullptr) : nlohmann::json(e.reference_id)},
                          {"reference_depth", std::isfinite(e.reference_depth) ? nlohmann::json(e.reference_depth) : nlohmann::json(nullptr)},
                          {"reason", e.reason}});
      jm["errors"] = errors;
      if (m.color) jm["color"] = color_json(*m.color);
      jv["methods"][std::string(method_name(m.method))] = jm;
    }
    view_list.push_back(jv);
  }
  report["views"] = view_list;
  for (const auto& [method, stats] : totals(views)) report["totals"][method] = comparison_json(stats);
  for (const auto& [method, color] : color_totals(views)) report["totals"][method]["color"] = color_json(color);
  return report;
}

std::string check_summary(const std::vector<ViewCheck>& views) {
  std::string out = fmt::format("{:<12} {:>6} {:>12} {:>9} {:>9} {:>7} {:>10} {:>11} {:>11}\n", "method", "views",
                                "covered px", "edge", "depth_tie", "error", "edge+tie %", "depth max", "depth rms");
  for (const auto& [method, s] : totals(views)) {
    const ClassCounts all = s.all();
    out += fmt::format("{:<12} {:>6} {:>12} {:>9} {:>9} {:>7} {:>9.4f}% {:>11.3g} {:>11.3g}\n", method, views.size(),
                       s.covered_reference, all.edge, all.depth_tie, all.error,
                       percent(all.edge + all.depth_tie, s.covered_reference), s.depth_rel_max, s.depth_rel_rms());
  }
  const auto colors = color_totals(views);
  if (!colors.empty())
    out += fmt::format("{:<12} {:>22} {:>22} {:>12} {:>9} {:>12}\n", "colour", "max R/G/B (levels)", "rms R/G/B (levels)",
                       "px > 1 level", "explained", "unexplained");
  for (const auto& [method, c] : colors)
    out += fmt::format("{:<12} {:>22} {:>22} {:>12} {:>9} {:>12}\n", method,
                       fmt::format("{:.0f}/{:.0f}/{:.0f}", c.max_levels[0], c.max_levels[1], c.max_levels[2]),
                       fmt::format("{:.3f}/{:.3f}/{:.3f}", c.rms_levels(0), c.rms_levels(1), c.rms_levels(2)),
                       c.above_one_level, c.explained, c.unexplained());
  std::uint64_t decided = 0, corrected = 0;
  for (const ViewCheck& v : views) {
    decided += v.reference_stats.decided;
    corrected += v.reference_stats.corrected;
  }
  out += fmt::format("reference: {} pixels decided exactly, {} of them corrected from Embree's float32 answer\n", decided,
                     corrected);
  for (const ViewCheck& v : views)
    for (const MethodCheck& m : v.methods)
      for (std::size_t k = 0; k < std::min<std::size_t>(m.comparison.errors.size(), 5); ++k) {
        const ErrorPixel& e = m.comparison.errors[k];
        out += fmt::format("error: view '{}', {}, pixel ({}, {}): {}\n", v.name, method_name(m.method), e.x, e.y, e.reason);
      }
  return out;
}

}  // namespace sightline::app
