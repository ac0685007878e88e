// Shared by the libFuzzer targets: an input either parses or throws sightline::Error; anything
// else (a crash, a sanitizer report, an Internal-kind Error, another exception, a hang, unbounded
// memory) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <sightline/error.hpp>

namespace sightline::fuzz {

template <class Parse>
int expect_result_or_error(Parse&& parse) {
  try {
    parse();
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;  // a broken invariant: a finding, not a refusal
    // A clear, expected refusal of bad input.
  }
  return 0;
}

inline std::string as_string(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace sightline::fuzz
