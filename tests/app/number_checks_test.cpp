// The numeric flag checks against the values CLI11's own let through: NaN and infinities past a
// range, "-1" into an unsigned option, hex and empty text; and the values they must accept.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "app/number_checks.hpp"

namespace sightline::app {
namespace {

// The message of parsing `--x value` with `check`, or "" when it is accepted.
std::string parse_error(const CLI::Validator& check, const std::string& value, bool unsigned_target) {
  CLI::App app;
  double real = 0.0;
  std::uint64_t whole = 0;
  if (unsigned_target)
    app.add_option("--x", whole)->check(check);
  else
    app.add_option("--x", real)->check(check);
  std::vector<std::string> args{value, "--x"};  // CLI11 parses a reversed vector
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(NumberChecks, FiniteRangesRefuseNanInfinitiesAndTextNamingWhatToGive) {
  for (const char* bad : {"nan", "inf", "-inf", "abc", "", "1.5x", "0.5", "11"}) {
    const std::string e = parse_error(finite_in(1.0, 10.0), bad, false);
    EXPECT_NE(e.find("give a number from 1 to 10"), std::string::npos) << bad << ": " << e;
  }
  for (const char* good : {"1", "10", "2.5", "1e1"}) EXPECT_EQ(parse_error(finite_in(1.0, 10.0), good, false), "") << good;
  EXPECT_NE(parse_error(finite_above(0.0), "0", false), "");
  EXPECT_NE(parse_error(finite_above(0.0), "1e400", false), "");  // overflows to infinity
  EXPECT_EQ(parse_error(finite_above(0.0), "1e-300", false), "");
}

TEST(NumberChecks, WholeNumbersRefuseSignsHexAndOverflowInsteadOfWrapping) {
  for (const char* bad : {"-1", "-3", "+2", "0x2", "", "1.0", "18446744073709551616", "abc", "0"}) {
    const std::string e = parse_error(whole_number(1, UINT64_MAX), bad, true);
    EXPECT_NE(e.find("a whole number of at least 1"), std::string::npos) << bad << ": " << e;
  }
  EXPECT_EQ(parse_error(whole_number(0, UINT64_MAX), "18446744073709551615", true), "");
  EXPECT_EQ(parse_error(whole_number(1, 5), "5", true), "");
  EXPECT_NE(parse_error(whole_number(1, 5), "6", true).find("from 1 to 5"), std::string::npos);
}

}  // namespace
}  // namespace sightline::app
