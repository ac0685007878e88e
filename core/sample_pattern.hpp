// Sample positions inside a pixel for supersampling, deterministic per seed (counter-based
// hashing, so a sample's position depends on (seed, pixel, index) only, never on threads):
// - center: the pixel centre (one sample: the aliased image);
// - grid:N: the regular n x n grid of cell centres, N = n^2 (the same in every pixel);
// - jitter:N: one uniform sample in each cell of the n x n grid (stratified), drawn per pixel;
// - random:N: N independent uniform samples, drawn per pixel;
// - halton:N: the first N points of the 2D Halton sequence (bases 2 and 3), shifted by a per-seed
//   Cranley-Patterson rotation, the same in every pixel (low discrepancy, any N).
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <string>
#include <sightline/options.hpp>

namespace sightline {

// "none" (= center) | "center" | "grid:N" | "jitter:N" | "random:N" | "halton:N". Throws
// Error(InvalidArgument, subject, ...) for another name, N outside [1, kMaxSamplesPerPixel], or a
// grid/jitter N that is not a perfect square.
SamplingSpec parse_sampling(const std::string& text, const std::string& subject = "SamplingSpec");
std::string sampling_name(const SamplingSpec& spec);

// Throws Error(InvalidArgument, subject, ...) for a sample count out of range, or not a square for
// grid and jitter.
void validate_sampling(const SamplingSpec& spec, const std::string& subject = "SamplingSpec");

// True when every pixel uses the same offsets (center, grid, halton).
bool pattern_is_shared(SamplePattern pattern);

// Offset of sample k (0 <= k < spec.samples) of pixel (x, y) from the pixel's top-left corner,
// in [0, 1)^2.
glm::dvec2 sample_offset(const SamplingSpec& spec, int x, int y, int k);

}  // namespace sightline
