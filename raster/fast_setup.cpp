#include "raster/fast_setup_p.hpp"
#include "raster/clusters.hpp"

#include <algorithm>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace sightline::raster {
namespace {

lanes::ViewConstants view_constants(const PreparedView& p) {
  lanes::ViewConstants k;
  for (int i = 0; i < 3; ++i) {
    k.eye[i] = p.view.eye[i];
    k.right[i] = p.view.right[i];
    k.up[i] = p.view.up[i];
    k.forward[i] = p.view.forward[i];
  }
  k.scale_x = p.view.scale_x;
  k.scale_y = p.view.scale_y;
  k.shift_x = p.view.shift_x;
  k.shift_y = p.view.shift_y;
  k.near = p.volume.near;
  k.far = p.volume.far;
  k.guard_x = p.volume.guard_x;
  k.guard_y = p.volume.guard_y;
  k.fixed_per_ndc_x = p.mapping.fixed_per_ndc_x;
  k.fixed_per_ndc_y = p.mapping.fixed_per_ndc_y;
  k.orthographic = p.mapping.orthographic;
  k.inverse_depth_range = p.mapping.inverse_depth_range;
  return k;
}

lanes::Constants lane_constants(const PreparedView& p) {
  lanes::Constants k;
  const int s = p.mapping.subpixel_bits;
  k.subpixel_bits = s;
  k.offset_x = (p.mapping.width - 1) * (1 << (s - 1));
  k.offset_y = (p.mapping.height - 1) * (1 << (s - 1));
  k.width_px = p.mapping.width;
  k.height_px = p.mapping.height;
  k.max_x = p.mapping.width - 1;
  k.max_y = p.mapping.height - 1;
  for (int i = 0; i < 3; ++i) k.eye[i] = p.view.eye[i];
  k.orthographic = p.view.orthographic;
  for (int i = 0; i < 3; ++i) k.toward_viewer[i] = -p.view.forward[i];
  return k;
}

void store_lane(const lanes::SetupLanes& l, int j, std::uint32_t id, binned::Triangle& r) {
  for (int h = 0; h < 9; ++h) r.head[h] = l.head[h][j];
  for (int v = 0; v < 3; ++v) r.dw[v] = l.dw[v][j];
  r.z_bound = l.z_bound[j];
  r.id = id;
  r.min_x_tier = static_cast<std::uint16_t>(l.min_x[j] | l.tier[j] << binned::kTierShift);
  r.max_x = static_cast<std::uint16_t>(l.max_x[j]);
  r.min_y = static_cast<std::uint16_t>(l.min_y[j]);
  r.max_y = static_cast<std::uint16_t>(l.max_y[j]);
}

// True when the box of the snapped vertices holds no pixel centre: the lanes would find empty
// pixel bounds (setup_lanes_impl_p.hpp, edge_lanes: the same integer operations before clamping,
// and clamping keeps empty bounds empty), so the triangle is degenerate without its set-up.
// Most triangles of a dense mesh seen from afar are such slivers between sample centres.
bool misses_every_sample(const lanes::ScreenVertex& a, const lanes::ScreenVertex& b, const lanes::ScreenVertex& c,
                         const lanes::Constants& k) {
  const int s = k.subpixel_bits;
  const std::int32_t lo_x = std::min({a.fx, b.fx, c.fx}), hi_x = std::max({a.fx, b.fx, c.fx});
  const std::int32_t lo_y = std::min({a.fy, b.fy, c.fy}), hi_y = std::max({a.fy, b.fy, c.fy});
  const std::int32_t first_x = -((-(lo_x + k.offset_x)) >> s), last_x = (hi_x + k.offset_x) >> s;
  const std::int32_t first_y = -((-(lo_y + k.offset_y)) >> s), last_y = (hi_y + k.offset_y) >> s;
  return first_x > last_x || first_y > last_y;
}

}  // namespace

void prepare_front_end_view(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                            const lanes::Functions& kernels, FrontEnd& front) {
  PreparedView& p = front.prepared;
  p.view = make_view_transform(camera);
  p.mapping = make_screen_mapping(camera.width, camera.height, subpixel_bits);
  set_depth_mapping(p.view, p.mapping);
  p.volume = make_clip_volume(p.view, p.mapping);
  front.kernels = kernels;
  front.screen.resize(scene.vertices.size());
  front.outcode.resize(scene.vertices.size());
  p.culling = decide_culling(scene, camera, cull);
}

void prepare_front_end(const Scene& scene, const Camera& camera, int subpixel_bits, CullMode cull,
                       const lanes::Functions& kernels, FrontEnd& front) {
  prepare_front_end_view(scene, camera, subpixel_bits, cull, kernels, front);
  const std::size_t n = scene.vertices.size();
  const lanes::ViewConstants k = view_constants(front.prepared);
  const auto* xyz = reinterpret_cast<const double*>(scene.vertices.data());
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double));
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192), [&](const tbb::blocked_range<std::size_t>& r) {
    kernels.transform(xyz, r.begin(), r.end(), k, front.screen.data(), front.outcode.data());
  });
  front.prepared.culling = decide_culling(scene, camera, cull, front.outcode);
}

void transform_vertex_blocks(const Scene& scene, FrontEnd& front, const std::vector<std::uint64_t>& blocks,
                             std::vector<std::uint64_t>& done) {
  done.resize(blocks.size(), 0);
  std::vector<std::uint32_t> todo;  // block indices, ascending
  for (std::size_t w = 0; w < blocks.size(); ++w) {
    std::uint64_t bits = blocks[w] & ~done[w];
    done[w] |= bits;
    for (; bits != 0; bits &= bits - 1)
      todo.push_back(static_cast<std::uint32_t>(64 * w + static_cast<std::size_t>(__builtin_ctzll(bits))));
  }
  const std::size_t n = scene.vertices.size();
  const lanes::ViewConstants k = view_constants(front.prepared);
  const auto* xyz = reinterpret_cast<const double*>(scene.vertices.data());
  // Runs of blocks start at multiples of kVertexBlock (of the lane width) and end there or at the
  // last vertex, as the whole pass's ranges do, so every vertex gets the same bits.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, todo.size(), 128), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end();) {
      std::size_t j = i + 1;
      while (j < r.end() && todo[j] == todo[j - 1] + 1) ++j;  // a run of consecutive blocks
      const std::size_t begin = std::size_t{todo[i]} * kVertexBlock, end = std::min(n, std::size_t{todo[j - 1] + 1} * kVertexBlock);
      if (begin < end) front.kernels.transform(xyz, begin, end, k, front.screen.data(), front.outcode.data());
      i = j;
    }
  });
}

void setup_chunk(const Scene& scene, const FrontEnd& front, const TileGrid& grid, const std::uint64_t* drawn_bits,
                 const std::uint64_t* facing_bits, SetupChunk& chunk) {
  const PreparedView& p = front.prepared;
  chunk.record_count = 0;
  // Room for one record per primitive; clipped primitives (up to 7 each) grow it.
  if (chunk.records.size() < chunk.end - chunk.begin) chunk.records.resize(chunk.end - chunk.begin);
  chunk.primitives = {};
  chunk.tile_edge_rejected = 0;
  chunk.tier_count[0] = chunk.tier_count[1] = chunk.tier_count[2] = 0;
  chunk.point_count = 0;
  chunk.no_sample_count = 0;
  chunk.tile_count.assign(static_cast<std::size_t>(grid.count()), 0);
  if (!chunk.lanes) chunk.lanes = std::make_unique<lanes::SetupLanes>();
  lanes::SetupLanes& l = *chunk.lanes;
  const lanes::Constants k = lane_constants(p);
  // The next record slot; counts its tiles once filled.
  const auto next_record = [&]() -> binned::Triangle& {
    if (chunk.record_count == chunk.records.size()) chunk.records.resize(chunk.records.size() + 64);
    return chunk.records[chunk.record_count++];
  };
  const auto count_tiles = [&](const binned::Triangle& r) {
    chunk.tile_edge_rejected += for_each_binned_tile(r, grid, [&](int tile) { ++chunk.tile_count[tile]; });
    ++chunk.tier_count[r.min_x_tier >> binned::kTierShift];
    chunk.point_count += r.z_bound < 0.0f;
  };
  std::uint8_t code_or[lanes::kLanes], code_and[lanes::kLanes];
  int lane_of[lanes::kLanes];  // lane of the setup for triangles that need one
  constexpr int kNoSample = -2;
  SetupBatch clipped;
  for (std::uint32_t base = chunk.begin; base < chunk.end; base += lanes::kLanes) {
    const int n = static_cast<int>(std::min<std::uint32_t>(lanes::kLanes, chunk.end - base));
    // Triangles of culled clusters are skipped here, uncounted (the cluster test counts them).
    const std::uint64_t drawn = drawn_bits ? drawn_bits[base / 64] : ~std::uint64_t{0};
    if (drawn == 0) continue;
    const std::uint64_t facing = facing_bits ? facing_bits[base / 64] : 0;
    // Outcodes; back-face culling (world positions only where a mesh culls).
    bool any_culling = false;
    for (int j = 0; j < n; ++j) {
      const Triangle& t = scene.triangles[base + j];
      if (!(drawn >> j & 1)) {
        code_or[j] = code_and[j] = 1;  // not gathered into the lanes
        l.cull[j] = l.culled[j] = 0;
        continue;
      }
      code_or[j] = static_cast<std::uint8_t>(front.outcode[t[0]] | front.outcode[t[1]] | front.outcode[t[2]]);
      code_and[j] = static_cast<std::uint8_t>(front.outcode[t[0]] & front.outcode[t[1]] & front.outcode[t[2]]);
      // Triangles of a cluster facing the eye are not culled: no facing test needed.
      const CulledFaces culling = (facing >> j & 1) ? CulledFaces::None : p.culling[scene.triangle_mesh[base + j]];
      l.cull[j] = static_cast<std::int32_t>(culling);
      l.culled[j] = 0;
      if (culling == CulledFaces::None) continue;
      any_culling = true;
      for (int v = 0; v < 3; ++v) {
        const glm::dvec3& world = scene.vertices[t[v]];
        l.px[v][j] = world.x;
        l.py[v][j] = world.y;
        l.pz[v][j] = world.z;
      }
    }
    if (any_culling) {
      for (int j = 0; j < n; ++j)
        if (l.cull[j] == 0)
          for (int v = 0; v < 3; ++v) l.px[v][j] = l.py[v][j] = l.pz[v][j] = 0.0;  // not culled: f = 0
      front.kernels.cull(l, n, k);
    }
    // Gather the triangles that need the lane setup (not culled, inside every plane) into lanes.
    int m = 0;
    for (int j = 0; j < n; ++j) {
      lane_of[j] = -1;
      if (l.culled[j] || code_or[j] != 0) continue;
      const Triangle& t = scene.triangles[base + j];
      if (misses_every_sample(front.screen[t[0]], front.screen[t[1]], front.screen[t[2]], k)) {
        lane_of[j] = kNoSample;
        continue;
      }
      for (int v = 0; v < 3; ++v) {
        const lanes::ScreenVertex& sv = front.screen[t[v]];
        l.fx[v][m] = sv.fx;
        l.fy[v][m] = sv.fy;
        l.ux[v][m] = sv.ux;
        l.uy[v][m] = sv.uy;
        l.iw[v][m] = sv.iw;
      }
      lane_of[j] = m++;
    }
    front.kernels.setup(l, m, k);
    // In id order, as setup_primitive: cull, reject, clip if needed, else the lane's setup.
    for (int j = 0; j < n; ++j) {
      if (!(drawn >> j & 1)) continue;
      const std::uint32_t id = base + static_cast<std::uint32_t>(j);
      PrimitiveStats& s = chunk.primitives;
      ++s.triangles_in;
      if (l.culled[j]) {
        ++s.culled_backface;
      } else if (code_and[j] != 0) {
        ++s.rejected_outcode;
      } else if (code_or[j] != 0) {
        const Triangle& t = scene.triangles[id];
        const std::array<ClipPoint, 3> clip{p.view.to_clip(scene.vertices[t[0]]), p.view.to_clip(scene.vertices[t[1]]),
                                            p.view.to_clip(scene.vertices[t[2]])};
        const std::size_t count = setup_clip_triangle(clip, code_or[j], 0, p, clipped, s);
        for (std::size_t c = 0; c < count; ++c) {
          binned::Triangle& r = next_record();
          r = make_record(clipped[c], id, grid);
          count_tiles(r);
        }
      } else if (lane_of[j] == kNoSample) {
        ++s.degenerate;
        ++chunk.no_sample_count;
      } else if (!l.valid[lane_of[j]]) {
        ++s.degenerate;
      } else {
        ++s.rasterized;
        binned::Triangle& r = next_record();
        store_lane(l, lane_of[j], id, r);
        count_tiles(r);
      }
    }
  }
}

}  // namespace sightline::raster
