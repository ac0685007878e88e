#include "app/stress/stress_runner.hpp"

#include <algorithm>
#include <fmt/format.h>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "bsp/build_tree.hpp"
#include "mesh/scene_limits.hpp"

namespace sightline::stress {
namespace {

CaseOutcome run_case(const StressCase& c, const std::vector<Method>& methods) {
  CaseOutcome out{c.family, c.severity, c.expectation, c.expect_refusal, {}, {}, false, {}, 0, 0, false};
  // Refusal cases pass exactly when the engine refuses them up front.
  try {
    check_scene_precision(c.scene, c.scene.source.string());
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;  // a bug is not a refusal
    out.refusal = e.what();
    out.passed = c.expect_refusal;
    return out;
  }
  if (c.expect_refusal) return out;

  const Renderer renderer(c.scene);
  const Checker checker(renderer);
  for (const Method method : methods) out.methods.push_back({std::string(method_name(method)), {}, {}, {}});
  for (const Camera& camera : c.cameras) {
    ReferenceStats reference_stats;
    const Frame reference = checker.reference(camera, 0, &reference_stats, false);
    out.reference_decided += reference_stats.decided;
    out.reference_corrected += reference_stats.corrected;
    for (std::size_t k = 0; k < methods.size(); ++k) {
      MethodOutcome& m = out.methods[k];
      try {
        const MethodCheck check = checker.check(camera, methods[k], {}, &reference);
        m.stats += check.comparison.stats;
        if (m.first_error.empty() && !check.comparison.errors.empty()) m.first_error = check.comparison.errors.front().reason;
      } catch (const std::exception& e) {
        m.failure = e.what();
      }
    }
  }
  // The painter's tree (built the same way, deterministic) rebuilt and checked exactly: every
  // side it claims for every fragment.
  if (std::find(methods.begin(), methods.end(), Method::Bsp) != methods.end()) {
    out.audited_bsp = true;
    try {
      out.bsp_audit = bsp::audit_tree(c.scene, bsp::build_tree(c.scene, {}));
    } catch (const std::exception& e) {
      out.bsp_audit.first_violation = e.what();
      ++out.bsp_audit.unplaced;
    }
  }
  out.passed = !out.audited_bsp || out.bsp_audit.exact();
  for (const MethodOutcome& m : out.methods) out.passed = out.passed && m.failure.empty() && m.stats.all().error == 0;
  return out;
}

}  // namespace

std::vector<CaseOutcome> run_stress(const std::vector<StressCase>& cases, const std::vector<Method>& methods) {
  std::vector<CaseOutcome> outcomes;
  for (const StressCase& c : cases) outcomes.push_back(run_case(c, methods));
  return outcomes;
}

nlohmann::json stress_report_json(const std::vector<CaseOutcome>& outcomes, unsigned seed) {
  nlohmann::json cases = nlohmann::json::array();
  std::size_t passed = 0;
  for (const CaseOutcome& o : outcomes) {
    nlohmann::json jc{{"family", o.family},   {"severity", o.severity}, {"expectation", o.expectation},
                      {"passed", o.passed},   {"expect_refusal", o.expect_refusal}};
    if (!o.refusal.empty()) jc["refusal"] = o.refusal;
    if (!o.expect_refusal) jc["reference"] = {{"decided", o.reference_decided}, {"corrected", o.reference_corrected}};
    for (const MethodOutcome& m : o.methods) {
      const ClassCounts all = m.stats.all();
      nlohmann::json jm{{"covered_reference", m.stats.covered_reference},
                        {"edge", all.edge},
                        {"depth_tie", all.depth_tie},
                        {"error", all.error},
                        {"depth_rel_max", m.stats.depth_rel_max}};
      if (!m.first_error.empty()) jm["first_error"] = m.first_error;
      if (!m.failure.empty()) jm["failure"] = m.failure;
      jc["methods"][m.method] = jm;
    }
    if (o.audited_bsp) {
      const bsp::TreeAudit& a = o.bsp_audit;
      jc["bsp_sides"] = {{"fragments", a.fragments}, {"exact_side_tests", a.side_tests}, {"wrong_side", a.wrong_side},
                         {"off_plane", a.off_plane},  {"unconstructible", a.unconstructible}, {"unplaced", a.unplaced},
                         {"exact", a.exact()}};
      if (!a.first_violation.empty()) jc["bsp_sides"]["first_violation"] = a.first_violation;
    }
    passed += o.passed ? 1 : 0;
    cases.push_back(jc);
  }
  return {{"seed", seed}, {"reference", "raycast"}, {"cases", cases}, {"passed", passed}, {"total", outcomes.size()}};
}

std::string stress_report_table(const std::vector<CaseOutcome>& outcomes) {
  std::string out =
      "| family | severity | method | covered px | edge | depth_tie | error | result |\n|---|---|---|---:|---:|---:|---:|---|\n";
  for (const CaseOutcome& o : outcomes) {
    if (o.methods.empty()) {
      out += fmt::format("| {} | {} | (all) | | | | | {}: {} |\n", o.family, o.severity, o.passed ? "pass, refused" : "FAIL",
                         o.refusal.empty() ? "not refused" : o.refusal);
      continue;
    }
    out += fmt::format("| {} | {} | reference | | | | | {} pixels decided exactly, {} corrected from Embree's |\n", o.family,
                       o.severity, o.reference_decided, o.reference_corrected);
    if (o.audited_bsp) {
      const bsp::TreeAudit& a = o.bsp_audit;
      out += fmt::format("| {} | {} | bsp sides | {} fragments | | | {} wrong | {} |\n", o.family, o.severity, a.fragments,
                         a.wrong_side + a.off_plane + a.unconstructible + a.unplaced,
                         a.exact() ? fmt::format("pass: {} exact tests", a.side_tests) : "FAIL: " + a.first_violation);
    }
    for (const MethodOutcome& m : o.methods) {
      const ClassCounts all = m.stats.all();
      const std::string result = !m.failure.empty() ? "FAIL: " + m.failure : (all.error ? "FAIL: " + m.first_error : "pass");
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", o.family, o.severity, m.method, m.stats.covered_reference,
                         all.edge, all.depth_tie, all.error, result);
    }
  }
  return out;
}

}  // namespace sightline::stress
