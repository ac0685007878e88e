#include "app/number_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <functional>
#include <string>

namespace sightline::app {
namespace {

// The flag's text as a finite double, or the reason it is not one.
std::string read_finite(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return fmt::format("'{}' is not a number", text);
  if (!std::isfinite(value)) return fmt::format("'{}' is not a finite number", text);
  return "";
}

CLI::Validator finite_check(std::function<bool(double)> accept, std::string what) {
  return CLI::Validator(
      [accept = std::move(accept), what](std::string& text) -> std::string {
        double value = 0.0;
        if (std::string problem = read_finite(text, value); !problem.empty()) return problem + ": give " + what;
        return accept(value) ? std::string() : fmt::format("{} is outside the range: give {}", text, what);
      },
      what);
}

}  // namespace

CLI::Validator finite_in(double lo, double hi) {
  return finite_check([lo, hi](double v) { return v >= lo && v <= hi; }, fmt::format("a number from {} to {}", lo, hi));
}

CLI::Validator finite_above(double lo) {
  return finite_check([lo](double v) { return v > lo; }, fmt::format("a finite number above {}", lo));
}

CLI::Validator whole_number(std::uint64_t lo, std::uint64_t hi) {
  const std::string what = hi == UINT64_MAX ? (lo == 0 ? std::string("a whole number") : fmt::format("a whole number of at least {}", lo))
                                             : fmt::format("a whole number from {} to {}", lo, hi);
  return CLI::Validator(
      [lo, hi, what](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || stop != end || text.front() == '+' || text.front() == '-')
          return fmt::format("'{}' is not {}", text, what);
        return value >= lo && value <= hi ? std::string() : fmt::format("{} is not {}", text, what);
      },
      what);
}

}  // namespace sightline::app
