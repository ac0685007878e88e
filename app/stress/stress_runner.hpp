// Running the stress cases: every method against the ray caster on every case and camera, each
// case judged against its stated expectation.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <sightline/checker.hpp>
#include <sightline/method.hpp>

#include "app/stress/stress_cases.hpp"
#include "bsp/audit_tree.hpp"

namespace sightline::stress {

struct MethodOutcome {
  std::string method;
  ComparisonStats stats;  // summed over the case's cameras
  std::string first_error;       // reason of the first error pixel, if any
  std::string failure;           // an exception the method threw, if any
};

struct CaseOutcome {
  std::string family, severity, expectation;
  bool expect_refusal = false;
  std::string refusal;  // the error the engine gave (refusal cases)
  std::vector<MethodOutcome> methods;
  bool audited_bsp = false;  // the bsp method ran: its tree was audited with exact constructions
  bsp::TreeAudit bsp_audit;
  std::uint64_t reference_decided = 0;    // reference pixels decided exactly, over the case's cameras
  std::uint64_t reference_corrected = 0;  // ... where Embree's float32 answer alone was wrong
  bool passed = false;
};

std::vector<CaseOutcome> run_stress(const std::vector<StressCase>& cases, const std::vector<Method>& methods);

nlohmann::json stress_report_json(const std::vector<CaseOutcome>& outcomes, unsigned seed);
std::string stress_report_table(const std::vector<CaseOutcome>& outcomes);

}  // namespace sightline::stress
