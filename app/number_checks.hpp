// Checks of numeric flags that CLI11's own do not make: CLI::Range lets NaN through (every
// comparison with it is false) and prints DBL_MAX in full as a bound, and an unsigned option takes
// "-1" as 2^64 - 1. Each check reads the flag's text and says what it must be.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

namespace sightline::app {

// A finite number from `lo` to `hi`.
CLI::Validator finite_in(double lo, double hi);
// A finite number above `lo` (strictly).
CLI::Validator finite_above(double lo);
// Decimal digits only, a value from `lo` to `hi` (no sign, no hex, not empty).
CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi);

}  // namespace sightline::app
