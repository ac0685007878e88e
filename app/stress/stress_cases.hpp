// Adversarial scenes for `sightline stress`: each family has a severity knob and states what a
// correct engine must do on it. Deterministic for a seed.
#pragma once

#include <string>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>

namespace sightline::stress {

struct StressCase {
  std::string family;       // e.g. "near_coplanar"
  std::string severity;     // the knob's value, e.g. "1e-9"
  std::string expectation;  // what a correct engine must do
  Scene scene;
  std::vector<Camera> cameras;
  // Beyond what the engine claims to support: it must refuse with a clear Error instead.
  bool expect_refusal = false;
};

// Every family at every severity (small images, so the whole set runs in about a minute).
std::vector<StressCase> make_stress_cases(unsigned seed, int image_size = 192);

}  // namespace sightline::stress
