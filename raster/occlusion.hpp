// Occlusion culling of clusters: the nearest clusters are drawn first, on their own, and what they
// cover bounds the finished frame's depth from behind; a cluster that lies wholly behind that
// bound over every pixel it could reach cannot write a pixel, nor tie one, and is skipped.
//
// Why the frame is unchanged: the depth test (raster/depth_tie.hpp) orders fragments exactly
// (float 1/w where it is decisive, exact planes within its tie bound, then the smaller id), so
// each pixel of the reference ends with the least fragment of all, whatever the drawing order.
// Drawing more triangles only brings a pixel nearer, so the occluders' farthest depth over a block
// bounds the finished block from behind; a fragment farther than that bound by more than the tie
// bound is never the least one, and dropping it changes nothing. The frame is then rendered
// once more, occluders and survivors together, in primitive-id order as always.
//
// Which clusters occlude: the drawn ones nearest to the eye (by the nearest corner of the box),
// front to back: at least 1/256 of the drawn triangles, then until their screen boxes touch 90% of
// what the drawn clusters' boxes touch, at most 1/8. The occluders' pass keeps no frame, only a
// lower bound of each 8x8 block's 1/w (binned_triangle_p.hpp: TileJob::block_bound). Under
// OcclusionMode::Auto the test runs only when the occluders might hide at least kAutoHiddenShare
// of the drawn triangles (occlusion.cpp: hidden_share), about what their own pass costs, and when
// at least kAutoTrianglesPerPixel triangles per pixel are drawn (the occluders' pass costs about
// 0.5 ms at 1920x1080 before its first triangle, a frame of 260k triangles ~5 ms): a lone convex
// object (one layer once its back faces are culled) or a small scene would pay and gain little.
#pragma once

#include <cstdint>
#include <vector>

#include <sightline/frame.hpp>
#include "core/view_transform.hpp"
#include "raster/clusters.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::raster {

inline constexpr double kAutoHiddenShare = 0.125;
inline constexpr double kAutoTrianglesPerPixel = 0.125;

// Where a cluster's triangles can reach on the screen, and how near.
struct ClusterReach {
  bool bounded = false;      // false: the box reaches the near plane; never occluded
  double nearest_w = 0.0;    // <= the linear depth of every point of the box (may be <= 0)
  double farthest_w = 0.0;   // >= the linear depth of every point of the box
  double nearest_inv_w = 0;  // bounded: >= every float 1/w the kernels compute for its fragments
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // pixel centres it may cover, clamped to the image (x0 > x1: none);
                                         // for a cluster reaching the near plane, its part beyond it

  bool empty() const { return x0 > x1 || y0 > y1; }
  std::uint64_t area() const { return empty() ? 0 : std::uint64_t(x1 - x0 + 1) * std::uint64_t(y1 - y0 + 1); }
};

ClusterReach cluster_reach(const Cluster& c, const ViewTransform& view);

// Per 8x8 block of a frame (and per 64x64 tile), a lower bound of the 1/w every drawn pixel of the
// block holds: 0 where some pixel is empty.
struct OccluderDepth {
  int width = 0, height = 0;
  int block_columns = 0, block_rows = 0, tile_columns = 0, tile_rows = 0;
  std::vector<double> block_inv_w, tile_inv_w;
};

// From per-block lower bounds of 1/w (row-major, ceil(width / 8) per row; 0: a pixel is empty), as
// the occluders' tile pass leaves them (binned_triangle_p.hpp: TileJob::block_bound).
void occluder_depth_from_blocks(int width, int height, const std::vector<float>& block_inv_w, OccluderDepth& out);

// From a frame of linear depths (+inf: nothing drawn), as the fast path writes them; threads.
void build_occluder_depth(const Frame& frame, OccluderDepth& out);

// True when every fragment of the cluster would lose the depth test, without a tie, to what any
// frame drawn over the occluders holds.
bool cluster_hidden(const ClusterReach& reach, const OccluderDepth& depth);

// What one frame's occlusion test chose and skipped.
struct OcclusionPlan {
  bool run = false;                         // Auto: the drawn clusters overlap enough
  double hidden_share = 0.0;                 // of the drawn triangles the occluders might hide (estimate)
  std::vector<std::uint32_t> occluders;      // cluster indices, nearest first
  std::vector<std::uint8_t> is_occluder;     // per cluster: 1 for those (when run)
  std::vector<ClusterReach> reach;           // per cluster (only the drawn ones' are this frame's)
};

// Reaches of the drawn clusters, and the occluders to draw first (none when the test should not
// run), into `plan` (its buffers reused from frame to frame).
void plan_occlusion(const ClusterSet& set, const std::vector<ClusterFate>& fates, const ViewTransform& view,
                    OcclusionMode mode, OcclusionPlan& plan);

// Marks Occluded the drawn clusters, other than the occluders, hidden behind `depth`; returns
// how many, and adds their triangles to *triangles.
std::uint64_t cull_occluded(const ClusterSet& set, const OcclusionPlan& plan, const OccluderDepth& depth,
                            std::vector<ClusterFate>& fates, std::uint64_t* triangles);

}  // namespace sightline::raster
