#include "core/sample_pattern.hpp"

#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline {
namespace {

// SplitMix64's finaliser: a bijective mix, good enough to turn counters into uniform bits.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double to_unit(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }  // [0, 1)

glm::dvec2 hashed_pair(std::uint64_t seed, int x, int y, int k) {
  const std::uint64_t key = mix(mix(mix(seed) ^ static_cast<std::uint32_t>(x)) ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32)) ^
                            static_cast<std::uint32_t>(k);
  const std::uint64_t a = mix(key), b = mix(a);
  return {to_unit(a), to_unit(b)};
}

double radical_inverse(std::uint32_t i, std::uint32_t base) {
  double inverse = 0.0, scale = 1.0 / base;
  for (; i > 0; i /= base, scale /= base) inverse += (i % base) * scale;
  return inverse;
}

int square_side(int samples) { return static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples)))); }

}  // namespace

void validate_sampling(const SamplingSpec& spec, const std::string& subject) {
  const int n = spec.samples;
  if (n < 1 || n > kMaxSamplesPerPixel)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("samples must be in 1..{}, got {}", kMaxSamplesPerPixel, n));
  if (spec.pattern == SamplePattern::Center && n != 1)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("the centre pattern takes 1 sample, got {}", n));
  if ((spec.pattern == SamplePattern::Grid || spec.pattern == SamplePattern::Jitter) && square_side(n) * square_side(n) != n)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{} needs a square sample count (1, 4, 9, 16, ...), got {}", sampling_name(spec), n));
}

SamplingSpec parse_sampling(const std::string& text, const std::string& subject) {
  if (text == "none" || text == "center") return {};
  const std::size_t colon = text.find(':');
  const std::string name = text.substr(0, colon);
  SamplingSpec spec;
  if (name == "grid") spec.pattern = SamplePattern::Grid;
  else if (name == "jitter") spec.pattern = SamplePattern::Jitter;
  else if (name == "random") spec.pattern = SamplePattern::Random;
  else if (name == "halton") spec.pattern = SamplePattern::Halton;
  else
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("unknown sampling '{}' (none, grid:N, jitter:N, random:N, halton:N, exact)", text));
  if (colon == std::string::npos)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("'{}' needs a sample count, as in {}:16", text, name));
  const std::string count = text.substr(colon + 1);
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(count, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != count.size() || count.empty() || n < 1 || n > kMaxSamplesPerPixel)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("sample count '{}' must be an integer in 1..{}", count, kMaxSamplesPerPixel));
  if ((spec.pattern == SamplePattern::Grid || spec.pattern == SamplePattern::Jitter) && square_side(n) * square_side(n) != n)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{} needs a square sample count (1, 4, 9, 16, ...), got {}", name, n));
  spec.samples = n;
  return spec;
}

std::string sampling_name(const SamplingSpec& spec) {
  switch (spec.pattern) {
    case SamplePattern::Center: return "none";
    case SamplePattern::Grid: return fmt::format("grid:{}", spec.samples);
    case SamplePattern::Jitter: return fmt::format("jitter:{}", spec.samples);
    case SamplePattern::Random: return fmt::format("random:{}", spec.samples);
    case SamplePattern::Halton: return fmt::format("halton:{}", spec.samples);
  }
  return "?";
}

bool pattern_is_shared(SamplePattern pattern) {
  return pattern == SamplePattern::Center || pattern == SamplePattern::Grid || pattern == SamplePattern::Halton;
}

glm::dvec2 sample_offset(const SamplingSpec& spec, int x, int y, int k) {
  switch (spec.pattern) {
    case SamplePattern::Center: return {0.5, 0.5};
    case SamplePattern::Grid: {
      const int n = square_side(spec.samples);
      return {((k % n) + 0.5) / n, ((k / n) + 0.5) / n};
    }
    case SamplePattern::Jitter: {
      const int n = square_side(spec.samples);
      const glm::dvec2 u = hashed_pair(spec.seed, x, y, k);
      return {std::min(((k % n) + u.x) / n, 0x1.fffffffffffffp-1), std::min(((k / n) + u.y) / n, 0x1.fffffffffffffp-1)};
    }
    case SamplePattern::Random: return hashed_pair(spec.seed, x, y, k);
    case SamplePattern::Halton: {
      // One rotation for the whole image: the pattern stays shared by all pixels.
      const glm::dvec2 shift = hashed_pair(spec.seed, -1, -1, -1);
      const double hx = radical_inverse(static_cast<std::uint32_t>(k), 2) + shift.x;
      const double hy = radical_inverse(static_cast<std::uint32_t>(k), 3) + shift.y;
      return {hx - std::floor(hx), hy - std::floor(hy)};
    }
  }
  return {0.5, 0.5};
}

}  // namespace sightline
