#include "app/stress/stress_runner.hpp"

#include <gtest/gtest.h>
#include <set>

#include <sightline/error.hpp>
#include "mesh/scene_limits.hpp"
#include "tests/support/calibrated_camera.hpp"

namespace sightline::stress {
namespace {

TEST(StressCases, EveryFamilyIsPresentWithItsSeverities) {
  const auto cases = make_stress_cases(1, 64);
  std::set<std::string> families;
  for (const StressCase& c : cases) {
    families.insert(c.family);
    EXPECT_FALSE(c.expectation.empty()) << c.family;
    EXPECT_FALSE(c.cameras.empty()) << c.family;
    if (!c.expect_refusal) {
      EXPECT_NO_THROW(check_scene_precision(c.scene, c.family));
    }
  }
  EXPECT_EQ(families.size(), 11u);
}

TEST(StressCases, BeyondTheSupportedOffsetTheSceneIsRefused) {
  bool found = false;
  for (const StressCase& c : make_stress_cases(1, 64))
    if (c.expect_refusal) {
      found = true;
      EXPECT_THROW(check_scene_precision(c.scene, c.family), Error);
    }
  EXPECT_TRUE(found);
}

TEST(StressSuite, EveryFamilyPassesAtEverySeverityForEveryMethod) {
  const auto outcomes = run_stress(make_stress_cases(7, 128), {Method::ZBuffer, Method::Bsp, Method::DepthSort, Method::Scanline, Method::Warnock});
  for (const CaseOutcome& o : outcomes) {
    EXPECT_TRUE(o.passed) << o.family << " " << o.severity << (o.refusal.empty() ? "" : ": " + o.refusal);
    if (o.refusal.empty()) {
      EXPECT_TRUE(o.audited_bsp) << o.family << " " << o.severity;
      EXPECT_TRUE(o.bsp_audit.exact()) << o.family << " " << o.severity << ": " << o.bsp_audit.first_violation;
      EXPECT_GT(o.bsp_audit.fragments, 0u) << o.family << " " << o.severity;
    }
    for (const MethodOutcome& m : o.methods)
      EXPECT_EQ(m.stats.all().error, 0u) << o.family << " " << o.severity << " " << m.method << ": " << m.first_error << m.failure;
  }
}

TEST(StressSuite, EveryFamilyPassesThroughCalibratedCameras) {
  // The same families seen through cameras with fx != fy and an off-centre principal point.
  auto cases = make_stress_cases(11, 96);
  int variant = 0;
  for (StressCase& c : cases)
    for (Camera& camera : c.cameras) camera = testing::calibrated_variant(camera, variant++);
  const auto outcomes = run_stress(std::move(cases), {Method::ZBuffer, Method::Bsp, Method::DepthSort, Method::Scanline, Method::Warnock});
  for (const CaseOutcome& o : outcomes) {
    EXPECT_TRUE(o.passed) << o.family << " " << o.severity << (o.refusal.empty() ? "" : ": " + o.refusal);
    for (const MethodOutcome& m : o.methods)
      EXPECT_EQ(m.stats.all().error, 0u) << o.family << " " << o.severity << " " << m.method << ": " << m.first_error << m.failure;
  }
}

TEST(StressSuite, EveryFamilyPassesThroughALensInTheZBuffer) {
  // The same families through three lenses: the irregular-sample z-buffer against the certified
  // reference through the lens (the other methods refuse distorted cameras).
  auto cases = make_stress_cases(17, 96);
  int variant = 0;
  for (StressCase& c : cases)
    for (Camera& camera : c.cameras) camera = testing::lens_variant(camera, variant++);
  const auto outcomes = run_stress(std::move(cases), {Method::ZBuffer});
  EXPECT_GT(outcomes.size(), 10u);
  for (const CaseOutcome& o : outcomes) {
    EXPECT_TRUE(o.passed) << o.family << " " << o.severity << (o.refusal.empty() ? "" : ": " + o.refusal);
    for (const MethodOutcome& m : o.methods) {
      EXPECT_GT(m.stats.covered_reference, 0u) << o.family << " " << o.severity;
      EXPECT_EQ(m.stats.all().error, 0u) << o.family << " " << o.severity << " " << m.method << ": " << m.first_error << m.failure;
      EXPECT_TRUE(m.failure.empty()) << o.family << " " << o.severity << ": " << m.failure;
    }
  }
}

TEST(StressSuite, EveryFamilyPassesThroughOrthographicCamerasInEveryMethod) {
  // The same families along the same lines of sight with parallel rays, every method against the
  // reference per pixel (the run also audits each family's BSP tree).
  auto cases = make_stress_cases(13, 96);
  for (StressCase& c : cases)
    for (Camera& camera : c.cameras) camera = testing::orthographic_variant(camera);
  const auto outcomes = run_stress(std::move(cases), {Method::ZBuffer, Method::Bsp, Method::DepthSort, Method::Scanline, Method::Warnock});
  for (const CaseOutcome& o : outcomes) {
    EXPECT_TRUE(o.passed) << o.family << " " << o.severity << (o.refusal.empty() ? "" : ": " + o.refusal);
    if (o.refusal.empty()) {
      EXPECT_EQ(o.methods.size(), 5u) << o.family << " " << o.severity;
    }
    for (const MethodOutcome& m : o.methods) {
      EXPECT_GT(m.stats.covered_reference, 0u) << o.family << " " << o.severity;
      EXPECT_EQ(m.stats.all().error, 0u) << o.family << " " << o.severity << " " << m.method << ": " << m.first_error << m.failure;
      EXPECT_TRUE(m.failure.empty()) << o.family << " " << o.severity << ": " << m.failure;
    }
  }
}

}  // namespace
}  // namespace sightline::stress
