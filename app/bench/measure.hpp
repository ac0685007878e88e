// Measuring for the bench reports: the median of repeated runs, and one timed call.
#pragma once

#include <algorithm>
#include <vector>

#include "core/clock.hpp"

namespace sightline::bench {

// Median of the values (the mean of the middle two for an even count). Precondition: not empty.
inline double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Milliseconds f() took on the steady clock.
template <class F>
double time_ms(F&& f) {
  const auto start = StageClock::now();
  f();
  return elapsed_ms(start);
}

}  // namespace sightline::bench
