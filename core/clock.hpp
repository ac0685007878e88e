// Stage timings for the *Stats structs: milliseconds on the steady clock since a start point.
#pragma once

#include <chrono>

namespace sightline {

using StageClock = std::chrono::steady_clock;

inline double elapsed_ms(StageClock::time_point since) {
  return std::chrono::duration<double, std::milli>(StageClock::now() - since).count();
}

}  // namespace sightline
