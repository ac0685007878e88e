// The painter's algorithm on a BSP tree: fragments drawn back to front from the eye with no depth
// test, into the same Frame as every renderer (id = original primitive id, linear depth, colour).
//
// Rasterization is the z-buffer's: each fragment is drawn through its own triangle's set-up
// (raster/primitive_setup.hpp: same culling, clipping, snapping, top-left fill rule and depth), and
// a covered pixel belongs to the fragment when it lies on the fragment's side of every chord of
// the fragment's lineage (bsp_tree.hpp: the cuts its triangle went through). Both sides of a cut
// evaluate the same chord with the same expression and take complementary sides, so the pixels of
// a triangle are shared out among its fragments exactly: no crack opens along a cut and no pixel
// is drawn twice by one triangle (which matters for blending), T-junctions included.
//
// Transparency: fragments of meshes with opacity < 1 are composited over what is drawn behind
// them (straight alpha, linear RGB, raster/composite.hpp); id and depth always take the last
// fragment drawn, i.e. the nearest surface, translucent or not. Back-face culling never applies to
// translucent meshes (their back faces show through).
#pragma once

#include <cstdint>
#include <vector>

#include "bsp/bsp_tree.hpp"
#include "bsp/traversal.hpp"
#include "core/memory_budget.hpp"
#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "raster/backface.hpp"
#include "raster/fixed_point.hpp"
#include <sightline/frame.hpp>
#include "raster/primitive_setup.hpp"
#include <sightline/stats.hpp>

namespace sightline::bsp {

struct PainterOptions {
  int subpixel_bits = kDefaultSubpixelBits;
  CullMode cull = CullMode::Auto;
  bool frustum_culling = true;
  bool color = true;               // false: ids and depth only (Frame::color left empty, no shading)
  MemoryLedger* ledger = nullptr;  // counts what the frame allocates (null: its own, default budget)
};

// Every primitive drawn at each pixel, in drawing order (for checks: what lies under the top).
using PixelLayers = std::vector<std::vector<std::uint32_t>>;

// Renders the scene from the camera with the tree. Throws an InvalidArgument Error for options
// out of range.
// `layers` (optional) receives what was drawn at each pixel. Preconditions:
// validate_camera(camera) passed; the tree was built from this scene and attach_scene_planes was
// called.
Frame render_painter(const Scene& scene, const Tree& tree, const Camera& camera, const PainterOptions& options,
                     PainterStats* stats = nullptr, PixelLayers* layers = nullptr);
// The same into `frame`, whose buffers are kept when large enough (a caller drawing many frames
// pays for the memory once).
void render_painter(const Scene& scene, const Tree& tree, const Camera& camera, const PainterOptions& options, Frame& frame,
                    PainterStats* stats = nullptr, PixelLayers* layers = nullptr);

// True when some mesh of the scene has opacity < 1.
bool has_translucency(const Scene& scene);

}  // namespace sightline::bsp
