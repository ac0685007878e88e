// Instruction sets of the fast z-buffer's kernels, and which of them this CPU runs.
//
// Each kernel set lives in its own translation unit compiled with its own flags
// (tile_kernels_avx2.cpp: -mavx2; tile_kernels_avx512.cpp: -mavx512f/dq/vl/bw); the choice is
// made here at run time with __builtin_cpu_supports, never with -march=native.
#pragma once

#include <optional>
#include <string_view>
#include <sightline/options.hpp>

namespace sightline::raster {

// "auto", "scalar", "avx2", "avx512".
const char* isa_name(RasterIsa isa);
std::optional<RasterIsa> parse_isa(std::string_view name);

// True when this CPU can run the kernels of `isa` (Auto and Scalar: always).
bool isa_supported(RasterIsa isa);

// The concrete instruction set to use for `requested` (Auto: the best this CPU runs). Throws
// Error(InvalidArgument, "RenderOptions::isa", ...) when it names one this CPU lacks.
RasterIsa resolve_isa(RasterIsa requested);

}  // namespace sightline::raster
