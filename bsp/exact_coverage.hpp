// Exact area sampling: the ground truth every anti-aliasing method is measured against.
//
// Visibility is resolved before coverage (Catmull's "hidden surface algorithm with anti-aliasing",
// 1978, done with a BSP tree instead of a scanline sort): the tree's fragments are visited front to
// back (bsp/traversal.hpp), each clipped to the near and far planes in homogeneous space and
// projected to the screen, where it is a convex polygon. Every pixel keeps what is still uncovered
// of its square as convex pieces (raster/convex_pieces.hpp); a fragment takes from each piece its
// intersection (that part of the fragment is visible) and leaves the difference, split into convex
// parts. So overlapping surfaces never add up, and what remains at the end shows the background.
//
// Each visible part is integrated against the pixel filter (raster/pixel_filter.hpp) of every
// pixel whose support it reaches: exact for the box (the area), closed form for the tent and
// adaptive quadrature for the Gaussian. A pixel's colour is the sum of filter integral x shade
// over the visible parts, plus the background's share, divided by the filter's integral over the
// image (1 except near the border). Colours are linear RGB in double.
//
// Conventions are the z-buffer's: the same back-face culling decisions (raster/backface.hpp),
// the same near and far planes and the same flat shading. Translucency is ignored (every surface
// is opaque). Rows are split into bands processed on all threads (TBB); each band replays the
// whole fragment order, and bands are merged in order, so the result does not depend on threads.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "bsp/traversal.hpp"
#include "core/memory_budget.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/backface.hpp"
#include "core/pixel_filter.hpp"
#include <sightline/stats.hpp>

namespace sightline::bsp {

struct ExactCoverageOptions {
  PixelFilter filter;  // box by default
  CullMode cull = CullMode::Auto;
  MemoryLedger* ledger = nullptr;  // counts the image and the bands' working state (null: its own)
};

// A linear-colour image with the unweighted coverage of each pixel.
struct CoverageImage {
  int width = 0, height = 0;
  std::vector<glm::dvec3> color;   // linear RGB, filtered
  std::vector<double> coverage;    // area of the pixel square covered by any surface, in [0, 1]
  std::vector<std::uint8_t> edge;  // 1 where no single fragment covers the whole pixel square
};

// Renders the exact filtered image. Throws an InvalidArgument Error for an invalid filter.
// Preconditions: validate_camera(camera) passed; the tree was built from this scene and
// attach_scene_planes was called.
CoverageImage render_exact_coverage(const Scene& scene, const Tree& tree, const Camera& camera,
                                    const ExactCoverageOptions& options = {}, ExactCoverageStats* stats = nullptr);

}  // namespace sightline::bsp
