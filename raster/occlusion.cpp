#include "raster/occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "raster/binned_triangle_p.hpp"

namespace sightline::raster {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Relative margins on both sides of the comparison, 2^-15 together: far above the kernels'
// rounding of 1/w (2^-18, tile_loop_p.hpp classify_rect), float32 1/w -> depth -> 1/w (2^-23) and
// the depth test's tie bound (2^-20), so a culled fragment loses by a float comparison, not a tie.
constexpr double kDepthMargin = 0x1p-16;
// Pixels beyond the projected box: snapping moves a vertex by at most half a sub-pixel.
constexpr double kPixelMargin = 2.0;
constexpr int kBlock = binned::kBlockSize, kTile = binned::kTileSize;

int clamp_pixel(double v, int size) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size))); }

// 16-pixel cells of the image that screen boxes touch.
struct CellGrid {
  static constexpr int kCell = 16;
  int columns, rows;
  explicit CellGrid(const ViewTransform& view)
      : columns((view.width + kCell - 1) / kCell), rows((view.height + kCell - 1) / kCell) {}
  std::size_t size() const { return static_cast<std::size_t>(columns) * rows; }
  // Calls f(cell index) for the cells r touches while f returns true; returns false if it stopped.
  template <class F>
  bool each_cell(const ClusterReach& r, F f) const {
    if (r.empty()) return true;
    for (int cy = r.y0 / kCell; cy <= r.y1 / kCell; ++cy)
      for (int cx = r.x0 / kCell; cx <= r.x1 / kCell; ++cx)
        if (!f(static_cast<std::size_t>(cy) * columns + cx)) return false;
    return true;
  }
  // Marks the cells r touches in `cells`; returns how many were not marked before.
  std::size_t mark(const ClusterReach& r, std::vector<std::uint8_t>& cells) const {
    std::size_t fresh = 0;
    each_cell(r, [&](std::size_t c) {
      fresh += cells[c] == 0;
      cells[c] = 1;
      return true;
    });
    return fresh;
  }
};

// The share of the drawn triangles the occluders might hide: those of the other drawn clusters
// whose screen box lies wholly on 16-pixel cells where the screen box of some occluder lies wholly
// nearer than the cluster. An estimate (a box is not what it covers), near 0 for a lone convex
// object: its nearest clusters hide nothing once back faces are culled.
double hidden_share(const ClusterSet& set, const std::vector<std::uint32_t>& by_depth, std::size_t occluders,
                    const std::vector<ClusterReach>& reach, const CellGrid& grid, std::uint64_t drawn_triangles) {
  std::vector<double> behind(grid.size(), kInfinity);  // per cell: the nearest occluder's farthest depth
  for (std::size_t i = 0; i < occluders; ++i) {
    const ClusterReach& r = reach[by_depth[i]];
    grid.each_cell(r, [&](std::size_t c) {
      behind[c] = std::min(behind[c], r.farthest_w);
      return true;
    });
  }
  std::uint64_t hidden = 0;
  for (std::size_t i = occluders; i < by_depth.size(); ++i) {
    const ClusterReach& r = reach[by_depth[i]];
    if (r.bounded && !r.empty() && grid.each_cell(r, [&](std::size_t c) { return r.nearest_w > behind[c]; }))
      hidden += set.clusters[by_depth[i]].triangle_count;
  }
  return static_cast<double>(hidden) / static_cast<double>(std::max<std::uint64_t>(1, drawn_triangles));
}

}  // namespace

ClusterReach cluster_reach(const Cluster& c, const ViewTransform& v) {
  ClusterReach r;
  const glm::dvec3 lo(c.box_min[0], c.box_min[1], c.box_min[2]), hi(c.box_max[0], c.box_max[1], c.box_max[2]);
  double w[8], x[8], y[8];
  double nearest = kInfinity, farthest = -kInfinity;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 corner(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
    const glm::dvec3 d = corner - v.eye;
    w[i] = glm::dot(d, v.forward);
    x[i] = glm::dot(d, v.right) * v.scale_x + v.shift_x * w[i];
    y[i] = glm::dot(d, v.up) * v.scale_y + v.shift_y * w[i];
    nearest = std::min(nearest, w[i]);
    farthest = std::max(farthest, w[i]);
  }
  // The vertex pass computes a vertex's w in double from the same eye and axes: its error is a
  // few ulps of the distance, far below this slack.
  const double slack = 1e-9 * (glm::length(0.5 * (lo + hi) - v.eye) + glm::length(hi - lo));
  r.nearest_w = nearest - slack;
  r.farthest_w = farthest + slack;
  r.bounded = r.nearest_w > v.near && std::isfinite(r.nearest_w);  // else it may be clipped at the near plane
  // A fragment's 1/w interpolates its triangle's vertices' 1/w (each <= 1 / nearest_w), clipped
  // vertices included (they lie on the triangle), with the kernels' rounding.
  if (r.bounded) r.nearest_inv_w = (1.0 / r.nearest_w) * (1.0 + kDepthMargin) + 0x1p-120;
  // Fragments lie beyond the near plane: the box's part there projects into the hull of its
  // corners beyond it and of its edges' crossings of it (taken a hair nearer, for rounding).
  const double plane = v.near * (1.0 - 1e-6);
  double px_lo = kInfinity, px_hi = -kInfinity, py_lo = kInfinity, py_hi = -kInfinity;
  const auto add = [&](double x_clip, double y_clip, double w_clip) {
    const double px = (x_clip / w_clip + 1.0) * 0.5 * v.width - 0.5, py = (1.0 - y_clip / w_clip) * 0.5 * v.height - 0.5;
    px_lo = std::min(px_lo, px);
    px_hi = std::max(px_hi, px);
    py_lo = std::min(py_lo, py);
    py_hi = std::max(py_hi, py);
  };
  for (int i = 0; i < 8; ++i) {
    if (w[i] >= plane) add(x[i], y[i], w[i]);
    for (const int bit : {1, 2, 4}) {
      const int j = i | bit;
      if (j == i || (w[i] >= plane) == (w[j] >= plane)) continue;
      const double t = (plane - w[i]) / (w[j] - w[i]);
      add(x[i] + t * (x[j] - x[i]), y[i] + t * (y[j] - y[i]), plane);
    }
  }
  if (!(px_lo <= px_hi) || !(py_lo <= py_hi)) return r;  // nothing beyond the near plane (or NaN): empty
  r.x0 = std::max(0, clamp_pixel(std::floor(px_lo - kPixelMargin), v.width));
  r.x1 = std::min(v.width - 1, clamp_pixel(std::ceil(px_hi + kPixelMargin), v.width));
  r.y0 = std::max(0, clamp_pixel(std::floor(py_lo - kPixelMargin), v.height));
  r.y1 = std::min(v.height - 1, clamp_pixel(std::ceil(py_hi + kPixelMargin), v.height));
  return r;
}

void occluder_depth_from_blocks(int width, int height, const std::vector<float>& block_inv_w, OccluderDepth& out) {
  out.width = width;
  out.height = height;
  out.block_columns = (width + kBlock - 1) / kBlock;
  out.block_rows = (height + kBlock - 1) / kBlock;
  out.tile_columns = (width + kTile - 1) / kTile;
  out.tile_rows = (height + kTile - 1) / kTile;
  out.block_inv_w.resize(block_inv_w.size());
  // The finished frame's depth at a pixel is the occluders' or nearer, but a nearer surface
  // within the tie bound may hold a float 1/w up to 2^-20 smaller: the margin covers it.
  for (std::size_t i = 0; i < block_inv_w.size(); ++i)
    out.block_inv_w[i] = static_cast<double>(block_inv_w[i]) * (1.0 - kDepthMargin);
  out.tile_inv_w.assign(static_cast<std::size_t>(out.tile_columns) * out.tile_rows, 0.0);
  constexpr int kBlocksPerTile = kTile / kBlock;
  for (int ty = 0; ty < out.tile_rows; ++ty)
    for (int tx = 0; tx < out.tile_columns; ++tx) {
      double least = kInfinity;
      for (int by = ty * kBlocksPerTile; by < std::min(out.block_rows, (ty + 1) * kBlocksPerTile); ++by)
        for (int bx = tx * kBlocksPerTile; bx < std::min(out.block_columns, (tx + 1) * kBlocksPerTile); ++bx)
          least = std::min(least, out.block_inv_w[static_cast<std::size_t>(by) * out.block_columns + bx]);
      out.tile_inv_w[static_cast<std::size_t>(ty) * out.tile_columns + tx] = least;
    }
}

void build_occluder_depth(const Frame& frame, OccluderDepth& out) {
  const int columns = (frame.width + kBlock - 1) / kBlock, rows = (frame.height + kBlock - 1) / kBlock;
  std::vector<float> blocks(static_cast<std::size_t>(columns) * rows, 0.0f);
  tbb::parallel_for(0, rows, [&](int by) {
    for (int bx = 0; bx < columns; ++bx) {
      float farthest = 0.0f;  // +inf when a pixel is empty
      for (int y = by * kBlock; y < std::min(frame.height, (by + 1) * kBlock); ++y) {
        const float* row = frame.depth.data() + frame.index(0, y);
        for (int x = bx * kBlock; x < std::min(frame.width, (bx + 1) * kBlock); ++x) farthest = std::max(farthest, row[x]);
      }
      // A stored depth is float(1 / z) of the pixel's float 1/w z: z is within 2^-23 of 1 / depth.
      blocks[static_cast<std::size_t>(by) * columns + bx] =
          std::isfinite(farthest) ? static_cast<float>((1.0 / farthest) * (1.0 - 0x1p-22)) : 0.0f;
    }
  });
  occluder_depth_from_blocks(frame.width, frame.height, blocks, out);
}

bool cluster_hidden(const ClusterReach& reach, const OccluderDepth& depth) {
  if (!reach.bounded) return false;
  if (reach.empty()) return true;  // no pixel centre to reach
  // Coarse tiles for large boxes (a tile's bound is the least of its blocks': still a bound).
  const bool coarse = (reach.x1 / kBlock - reach.x0 / kBlock + 1) * (reach.y1 / kBlock - reach.y0 / kBlock + 1) > 64;
  const int cell = coarse ? kTile : kBlock, columns = coarse ? depth.tile_columns : depth.block_columns;
  const std::vector<double>& bound = coarse ? depth.tile_inv_w : depth.block_inv_w;
  for (int cy = reach.y0 / cell; cy <= reach.y1 / cell; ++cy)
    for (int cx = reach.x0 / cell; cx <= reach.x1 / cell; ++cx)
      if (!(reach.nearest_inv_w < bound[static_cast<std::size_t>(cy) * columns + cx])) return false;
  return true;
}

void plan_occlusion(const ClusterSet& set, const std::vector<ClusterFate>& fates, const ViewTransform& view,
                    OcclusionMode mode, OcclusionPlan& plan) {
  plan.run = false;
  plan.hidden_share = 0.0;
  plan.occluders.clear();
  if (mode == OcclusionMode::Off) return;
  const std::size_t count = set.clusters.size();
  std::vector<std::uint32_t> drawn;
  std::uint64_t drawn_triangles = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (!is_drawn(fates[k])) continue;
    drawn.push_back(static_cast<std::uint32_t>(k));
    drawn_triangles += set.clusters[k].triangle_count;
  }
  const bool enough_triangles =
      static_cast<double>(drawn_triangles) >= kAutoTrianglesPerPixel * view.width * view.height;
  if (mode == OcclusionMode::Auto && !enough_triangles) return;
  plan.reach.resize(count);  // entries are overwritten for the drawn clusters only
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, drawn.size(), 256), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i < range.end(); ++i) plan.reach[drawn[i]] = cluster_reach(set.clusters[drawn[i]], view);
  });
  if (drawn.size() < 2) return;
  // Nearest first (ties by index), as (depth, index) pairs: only the nearest eighth of the
  // clusters can be occluders, so only they are sorted.
  std::vector<std::pair<double, std::uint32_t>> keyed(drawn.size());
  for (std::size_t i = 0; i < drawn.size(); ++i) keyed[i] = {plan.reach[drawn[i]].nearest_w, drawn[i]};
  const std::size_t candidates = std::min(drawn.size(), drawn.size() / 8 + 1);
  std::nth_element(keyed.begin(), keyed.begin() + static_cast<std::ptrdiff_t>(candidates - 1), keyed.end());
  std::sort(keyed.begin(), keyed.begin() + static_cast<std::ptrdiff_t>(candidates));
  for (std::size_t i = 0; i < drawn.size(); ++i) drawn[i] = keyed[i].second;
  // Occluders nearest first: at least 1/256 of the drawn triangles, then until their screen boxes
  // touch 90% of the cells the drawn clusters' boxes touch, at most 1/8.
  const CellGrid grid(view);
  std::vector<std::uint8_t> drawn_cells(grid.size(), 0), occluder_cells(grid.size(), 0);
  std::size_t union_cells = 0;
  for (const std::uint32_t k : drawn) union_cells += grid.mark(plan.reach[k], drawn_cells);
  std::size_t covered = 0;
  std::uint64_t triangles = 0;
  for (std::size_t i = 0; i < candidates; ++i) {
    const std::uint32_t k = drawn[i];
    if (!plan.occluders.empty() &&
        (triangles >= drawn_triangles / 8 || (triangles >= drawn_triangles / 256 && covered * 10 >= union_cells * 9)))
      break;
    plan.occluders.push_back(k);
    triangles += set.clusters[k].triangle_count;
    covered += grid.mark(plan.reach[k], occluder_cells);
  }
  plan.hidden_share = hidden_share(set, drawn, plan.occluders.size(), plan.reach, grid, drawn_triangles);
  plan.run = plan.occluders.size() < drawn.size() &&
             (mode == OcclusionMode::Always || (enough_triangles && plan.hidden_share >= kAutoHiddenShare));
  if (!plan.run) {
    plan.occluders.clear();
    return;
  }
  plan.is_occluder.assign(count, 0);
  for (const std::uint32_t k : plan.occluders) plan.is_occluder[k] = 1;
}

std::uint64_t cull_occluded(const ClusterSet& set, const OcclusionPlan& plan, const OccluderDepth& depth,
                            std::vector<ClusterFate>& fates, std::uint64_t* triangles) {
  const std::vector<std::uint8_t>& occluder = plan.is_occluder;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, set.clusters.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t k = range.begin(); k < range.end(); ++k)
                        if (is_drawn(fates[k]) && !occluder[k] && cluster_hidden(plan.reach[k], depth))
                          fates[k] = ClusterFate::Occluded;
                    });
  std::uint64_t culled = 0;
  for (std::size_t k = 0; k < set.clusters.size(); ++k)
    if (fates[k] == ClusterFate::Occluded) {
      ++culled;
      *triangles += set.clusters[k].triangle_count;
    }
  return culled;
}

}  // namespace sightline::raster
