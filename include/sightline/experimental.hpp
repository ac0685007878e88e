// Knobs for benchmarks and tests, outside the stable API: they may change or go in any release.
// None of them changes a frame (every choice gives the same ids and depths, bit for bit) but
// exact_depth_ties = false, which exists to measure what the exact ties cost.
#pragma once

namespace sightline {

// The z-buffer's path: the tiled SIMD renderer, or the scalar reference loop.
enum class RasterPath { Fast, Reference };

// Instruction set of the fast z-buffer's kernels. Auto: the best this CPU runs.
enum class RasterIsa { Auto, Scalar, Avx2, Avx512 };

struct ExperimentalRenderOptions {
  RasterPath raster = RasterPath::Fast;  // z-buffer (other depth formats always run the reference path)
  RasterIsa isa = RasterIsa::Auto;       // fast z-buffer kernels; a set this CPU lacks is an error
  // false: the z-buffer's depth ties go to float32's > alone, not to the exact decision
  // (benchmarks only: frames may differ from the reference where two surfaces are that close).
  bool exact_depth_ties = true;
};

}  // namespace sightline
