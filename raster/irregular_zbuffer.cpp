#include "raster/irregular_zbuffer.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <optional>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <sightline/error.hpp>

#include "core/clock.hpp"
#include "core/large_buffer.hpp"
#include "core/memory_budget.hpp"
#include "core/pixel_ray_table.hpp"
#include "core/shading.hpp"
#include "core/view_transform.hpp"
#include "raster/depth_tie.hpp"
#include "raster/primitive_setup.hpp"

namespace sightline::raster {
namespace {

// Bins of about 16 samples (4x4 plane pixels where the plane is as dense as the image, larger
// where a wide lens spreads the samples over a larger plane): a small triangle's samples are found
// among few, and a large one's bins are not mostly empty.
int bin_shift_pixels(double plane_area, double samples) {
  const double side = std::sqrt(16.0 * plane_area / samples);
  return std::clamp(static_cast<int>(std::lround(std::log2(side))), 2, 6);
}

constexpr std::uint32_t kChunk = 4096;  // primitives set up together before they are drawn
constexpr int kBands = 32;              // horizontal bands of bins drawn in parallel

// Where each pixel's undistorted ray meets the pinhole image plane of the camera's own K, in that
// image's pixel units from its top-left corner (x right, y down), row by row: the lens's points
// (core/pixel_ray_table.hpp), which do not depend on the pose, through the pinhole projection.
std::vector<glm::dvec2> undistorted_positions(const Camera& camera) {
  const ViewTransform view = make_view_transform(camera);
  const LensPoints lens = make_lens_points(view);
  std::vector<glm::dvec2> positions(lens.points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const glm::dvec2 p = lens.points[i];  // (X / Z, Y / Z), y down
      const double ndc_x = p.x * view.scale_x + view.shift_x;
      const double ndc_y = -p.y * view.scale_y + view.shift_y;
      positions[i] = glm::dvec2((ndc_x + 1.0) * 0.5 * camera.width, (1.0 - ndc_y) * 0.5 * camera.height);
    }
  });
  return positions;
}

struct PlaneBox {
  glm::dvec2 min{INFINITY}, max{-INFINITY};
};

PlaneBox enclose(const std::vector<glm::dvec2>& positions) {
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, positions.size(), 1 << 14), PlaneBox{},
      [&](const tbb::blocked_range<std::size_t>& r, PlaneBox box) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          box.min = glm::min(box.min, positions[i]);
          box.max = glm::max(box.max, positions[i]);
        }
        return box;
      },
      [](PlaneBox a, const PlaneBox& b) {
        a.min = glm::min(a.min, b.min);
        a.max = glm::max(a.max, b.max);
        return a;
      });
}

// The residual of snapping, on a grid of 2^-20 fixed units: far below the undistortion's own
// error, and exactly 0 for a sample at a pixel centre (a lens with zero coefficients), so that such
// a frame equals the pinhole z-buffer's bit for bit.
float snap_residual(double exact, std::int64_t snapped) {
  return static_cast<float>(std::ldexp(std::nearbyint(std::ldexp(exact - static_cast<double>(snapped), 20)), -20));
}

// The gradient of a triangle's stored 1/w per fixed unit: 1/w is sum_i w_i E_i, so moving the
// sample by (dx, dy) adds sum_i w_i (a_i dx + b_i dy).
struct DepthGradient {
  float x = 0.0f, y = 0.0f;
};

DepthGradient depth_gradient(const TriangleSetup& t) {
  double gx = 0.0, gy = 0.0;
  for (int i = 0; i < 3; ++i) {
    gx += static_cast<double>(t.depth_weight[i]) * static_cast<double>(t.a[i]);
    gy += static_cast<double>(t.depth_weight[i]) * static_cast<double>(t.b[i]);
  }
  return {static_cast<float>(gx), static_cast<float>(gy)};
}

int clamp_index(std::int64_t offset, int shift, int count) {
  return static_cast<int>(std::clamp<std::int64_t>(offset >> shift, 0, count - 1));
}

struct FixedBounds {
  std::int64_t min_x, max_x, min_y, max_y;
};

FixedBounds fixed_bounds(const TriangleSetup& t) {
  const auto& v = t.vertex;
  return {std::min({v[0].x, v[1].x, v[2].x}), std::max({v[0].x, v[1].x, v[2].x}), std::min({v[0].y, v[1].y, v[2].y}),
          std::max({v[0].y, v[1].y, v[2].y})};
}

// A set-up triangle of the chunk and the bins its bounds cross.
struct Placed {
  const TriangleSetup* setup;
  std::uint32_t id;
  FixedBounds bounds;
  DepthGradient gradient;
  float depth_bound;  // >= every stored depth it computes for a covered sample
  int row0, row1, column0, column1;
};

// As the fast path's coarse bound (setup_lanes_impl_p.hpp): inv_w_at is at most max_i w_i times
// area2 inside the triangle, plus the residual's move of at most half a fixed unit on each axis
// (and its 2^-20 grid).
float depth_bound(const TriangleSetup& t, const DepthGradient& g) {
  const float weight = std::max({t.depth_weight[0], t.depth_weight[1], t.depth_weight[2]});
  const double bound = static_cast<double>(weight) * static_cast<double>(t.area2) * (1.0 + 0x1p-18) +
                       (0.5 + 0x1p-20) * (std::abs(static_cast<double>(g.x)) + std::abs(static_cast<double>(g.y))) * (1.0 + 0x1p-18) +
                       0x1p-125;
  return std::nextafter(static_cast<float>(bound), INFINITY);
}

// depth_test_wins with the pixel's coordinates, which only an exact tie needs, found only then.
inline bool depth_test_wins_at(float z, float z_stored, std::uint32_t candidate, std::uint32_t stored, std::uint32_t pixel,
                               std::uint32_t width, const DepthTieResolver& resolver, std::uint64_t* exact_ties) {
  if (stored == kNoHit || !within_depth_tie(z, z_stored)) return z > z_stored;
  return depth_test_wins(z, z_stored, candidate, stored, static_cast<int>(pixel % width), static_cast<int>(pixel / width), resolver,
                         exact_ties);
}

struct DrawCounts {
  std::uint64_t tested = 0, written = 0, ties = 0;
};

}  // namespace

void validate_irregular_options(const ZBufferOptions& options) {
  validate_subpixel_bits(options.subpixel_bits);
  if (options.depth_format != DepthFormat::InverseW)
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::depth_format",
                fmt::format("a distorted camera's z-buffer stores the engine's own depth (inverse-w) only, got {}",
                            depth_format_name(options.depth_format)));
}

bool DistortedSamples::fit(const Camera& camera, int bits) const {
  return camera.pinhole && camera.distortion && *camera.pinhole == pinhole && *camera.distortion == distortion &&
         camera.width == width && camera.height == height && bits == subpixel_bits;
}

DistortedSamples make_distorted_samples(const Camera& camera, int subpixel_bits) {
  if (!camera.distortion || !camera.pinhole) throw InternalError("make_distorted_samples: a camera without lens distortion");
  DistortedSamples d;
  d.pinhole = *camera.pinhole;
  d.distortion = *camera.distortion;
  d.width = camera.width;
  d.height = camera.height;
  d.subpixel_bits = subpixel_bits;

  const std::vector<glm::dvec2> positions = undistorted_positions(camera);
  const PlaneBox box = enclose(positions);
  const double plane_width = std::ceil(box.max.x) - std::floor(box.min.x) + 2.0;
  const double plane_height = std::ceil(box.max.y) - std::floor(box.min.y) + 2.0;
  if (!(plane_width <= kMaxImageSide && plane_height <= kMaxImageSide))
    throw Error(ErrorKind::InvalidArgument, "camera",
                fmt::format("the z-buffer samples a distorted camera on its undistorted image plane, which spans "
                            "{:.0f}x{:.0f} pixels for this {}x{} lens, more than {} on a side: render it with method "
                            "raycast",
                            plane_width, plane_height, camera.width, camera.height, kMaxImageSide));
  validate_fixed_point_range(static_cast<int>(plane_width), static_cast<int>(plane_height), subpixel_bits);
  d.offset_x = static_cast<int>(std::floor(box.min.x)) - 1;
  d.offset_y = static_cast<int>(std::floor(box.min.y)) - 1;
  d.plane_width = static_cast<int>(plane_width);
  d.plane_height = static_cast<int>(plane_height);

  d.origin_x = -(static_cast<std::int64_t>(d.plane_width) << (subpixel_bits - 1));
  d.origin_y = -(static_cast<std::int64_t>(d.plane_height) << (subpixel_bits - 1));
  const int bin_shift = bin_shift_pixels(plane_width * plane_height, static_cast<double>(positions.size()));
  d.shift = subpixel_bits + bin_shift;
  d.columns = (d.plane_width + (1 << bin_shift) - 1) >> bin_shift;
  d.rows = (d.plane_height + (1 << bin_shift) - 1) >> bin_shift;
  const double unit = std::ldexp(1.0, subpixel_bits);
  std::vector<DistortedSample> unsorted(positions.size());
  std::vector<std::uint32_t> bin_of(positions.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, positions.size(), 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      // As snap_to_fixed places a vertex: the nearest fixed position, measured from the image centre.
      const double x = (positions[i].x - d.offset_x - 0.5 * d.plane_width) * unit;
      const double y = (positions[i].y - d.offset_y - 0.5 * d.plane_height) * unit;
      const std::int64_t sx = std::llrint(x), sy = std::llrint(y);
      DistortedSample& s = unsorted[i];
      s.x = static_cast<std::int32_t>(sx);
      s.y = static_cast<std::int32_t>(sy);
      s.dx = snap_residual(x, sx);
      s.dy = snap_residual(y, sy);
      s.pixel = static_cast<std::uint32_t>(i);
      bin_of[i] = static_cast<std::uint32_t>(clamp_index(sy - d.origin_y, d.shift, d.rows)) * static_cast<std::uint32_t>(d.columns) +
                  static_cast<std::uint32_t>(clamp_index(sx - d.origin_x, d.shift, d.columns));
    }
  });
  const std::size_t bin_count = static_cast<std::size_t>(d.columns) * static_cast<std::size_t>(d.rows);
  d.start.assign(bin_count + 1, 0);
  for (const std::uint32_t b : bin_of) ++d.start[b + 1];
  for (std::size_t b = 0; b < bin_count; ++b) d.start[b + 1] += d.start[b];
  std::vector<std::uint32_t> fill(d.start.begin(), d.start.end() - 1);
  d.samples.resize(unsorted.size());
  for (std::size_t i = 0; i < unsorted.size(); ++i) d.samples[fill[bin_of[i]]++] = unsorted[i];
  d.boxes.resize(bin_count);
  for (std::size_t b = 0; b < bin_count; ++b) {
    SampleBox bounds{INT32_MAX, INT32_MIN, INT32_MAX, INT32_MIN};
    for (std::uint32_t i = d.start[b]; i < d.start[b + 1]; ++i) {
      bounds.min_x = std::min(bounds.min_x, d.samples[i].x);
      bounds.max_x = std::max(bounds.max_x, d.samples[i].x);
      bounds.min_y = std::min(bounds.min_y, d.samples[i].y);
      bounds.max_y = std::max(bounds.max_y, d.samples[i].y);
    }
    d.boxes[b] = bounds;
  }
  return d;
}

Camera undistorted_plane_camera(const Camera& camera, const DistortedSamples& samples) {
  Camera plane = camera;
  plane.distortion.reset();
  plane.pinhole->cx -= samples.offset_x;
  plane.pinhole->cy -= samples.offset_y;
  plane.width = samples.plane_width;
  plane.height = samples.plane_height;
  return plane;
}

void render_zbuffer_irregular(const Scene& scene, const Camera& camera, const ZBufferOptions& options, Frame& frame,
                              ZBufferStats* stats, const DistortedSamples* given) {
  validate_irregular_options(options);
  ZBufferStats local;
  ZBufferStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  // The frame's buffers are reused when they have the room.
  const std::uint64_t pixels = static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
  ledger.reserve(frame_bytes(camera.width, camera.height, options.resolve_colors),
                 fmt::format("the {}x{} frame", camera.width, camera.height));
  frame.width = camera.width;
  frame.height = camera.height;

  // The samples (given, or computed for this frame), and the plane's view of the scene.
  auto start = StageClock::now();
  std::optional<DistortedSamples> own_samples;
  if (!given || !given->fit(camera, options.subpixel_bits)) {
    ledger.reserve(pixels * (sizeof(glm::dvec2) + 2 * sizeof(DistortedSample) + sizeof(std::uint32_t)),
                   fmt::format("the distorted z-buffer's {} samples", pixels));
    own_samples = make_distorted_samples(camera, options.subpixel_bits);
  }
  const DistortedSamples& bins = own_samples ? *own_samples : *given;
  PreparedView prepared = prepare_view(scene, undistorted_plane_camera(camera, bins), options.subpixel_bits, options.cull, &ledger);
  prepared.mapping.samples_anywhere = true;
  s.transform_ms = elapsed_ms(start);

  // Triangles in id order, a chunk at a time: set up in parallel, then drawn by bands of bin rows
  // in parallel. Each sample sees the triangles in id order whatever the threads, so the frame is
  // the same at any thread count.
  start = StageClock::now();
  // frame.depth holds 1/w (0: nothing drawn) until the end.
  resize_large(frame.depth, pixels);
  resize_large(frame.id, pixels);
  std::fill(frame.depth.begin(), frame.depth.end(), 0.0f);
  std::fill(frame.id.begin(), frame.id.end(), kNoHit);
  float* const inv_w = frame.depth.data();
  // Per bin, the farthest depth stored at its samples (0 while one has nothing): the coarse test.
  std::vector<float> bin_farthest(bins.boxes.size(), 0.0f);
  std::uint32_t* const ids = frame.id.data();
  const DepthTieResolver resolver(scene, make_view_transform(camera), options.exact_depth_ties, options.planes);
  const auto primitive_count = static_cast<std::uint32_t>(scene.triangles.size());
  std::vector<SetupBatch> batches(std::min(kChunk, primitive_count));
  std::vector<std::uint8_t> batch_size(batches.size());
  constexpr std::uint32_t kBatch = std::tuple_size_v<SetupBatch>;
  std::vector<Placed> placed(batches.size() * kBatch);
  std::array<std::vector<std::uint32_t>, kBands> band_lists;
  std::vector<int> band_of_row(static_cast<std::size_t>(bins.rows));
  for (int band = 0; band < kBands; ++band)
    for (int row = bins.rows * band / kBands; row < bins.rows * (band + 1) / kBands; ++row)
      band_of_row[static_cast<std::size_t>(row)] = band;
  tbb::enumerable_thread_specific<PrimitiveStats> primitive_stats;
  tbb::enumerable_thread_specific<DrawCounts> draw_counts;
  const auto width = static_cast<std::uint32_t>(camera.width);
  for (std::uint32_t first = 0; first < primitive_count; first += kChunk) {
    const std::uint32_t count = std::min(kChunk, primitive_count - first);
    // Set up and placed among the bins in parallel; then listed, in id order, in each band they cross.
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count, 64), [&](const tbb::blocked_range<std::uint32_t>& r) {
      PrimitiveStats& ps = primitive_stats.local();
      for (std::uint32_t k = r.begin(); k < r.end(); ++k) {
        batch_size[k] = static_cast<std::uint8_t>(setup_primitive(scene, prepared, first + k, batches[k], ps));
        for (std::uint8_t j = 0; j < batch_size[k]; ++j) {
          const TriangleSetup& t = batches[k][j];
          const FixedBounds b = fixed_bounds(t);
          const DepthGradient g = depth_gradient(t);
          placed[k * kBatch + j] = {&t,
                                    first + k,
                                    b,
                                    g,
                                    depth_bound(t, g),
                                    clamp_index(b.min_y - bins.origin_y, bins.shift, bins.rows),
                                    clamp_index(b.max_y - bins.origin_y, bins.shift, bins.rows),
                                    clamp_index(b.min_x - bins.origin_x, bins.shift, bins.columns),
                                    clamp_index(b.max_x - bins.origin_x, bins.shift, bins.columns)};
        }
      }
    });
    for (std::vector<std::uint32_t>& list : band_lists) list.clear();
    for (std::uint32_t k = 0; k < count; ++k)
      for (std::uint8_t j = 0; j < batch_size[k]; ++j) {
        const std::uint32_t i = k * kBatch + j;
        for (int band = band_of_row[static_cast<std::size_t>(placed[i].row0)]; band <= band_of_row[static_cast<std::size_t>(placed[i].row1)];
             ++band)
          band_lists[static_cast<std::size_t>(band)].push_back(i);
      }
    tbb::parallel_for(0, kBands, [&](int band) {
      const int band_begin = bins.rows * band / kBands, band_end = bins.rows * (band + 1) / kBands;
      DrawCounts& dc = draw_counts.local();
      for (const std::uint32_t index : band_lists[static_cast<std::size_t>(band)]) {
        const Placed& placement = placed[index];
        const int row0 = std::max(placement.row0, band_begin), row1 = std::min(placement.row1, band_end - 1);
        const TriangleSetup& t = *placement.setup;
        const FixedBounds& b = placement.bounds;
        for (int row = row0; row <= row1; ++row)
          for (int column = placement.column0; column <= placement.column1; ++column) {
            const std::size_t bin =
                static_cast<std::size_t>(row) * static_cast<std::size_t>(bins.columns) + static_cast<std::size_t>(column);
            const SampleBox& near = bins.boxes[bin];
            if (near.max_x < b.min_x || near.min_x > b.max_x || near.max_y < b.min_y || near.min_y > b.max_y) continue;
            // Hidden in the whole bin: nearer than nothing stored there (the margin leaves ties to the test).
            if (placement.depth_bound * kCoarseTieMargin <= bin_farthest[bin]) continue;
            // Each edge function over the bin's box: affine, so its extremes are at corners.
            bool inside = true;
            bool outside = false;
            for (int e = 0; e < 3 && !outside; ++e) {
              const std::int64_t largest = t.edge(e, t.a[e] > 0 ? near.max_x : near.min_x, t.b[e] > 0 ? near.max_y : near.min_y);
              const std::int64_t smallest = t.edge(e, t.a[e] > 0 ? near.min_x : near.max_x, t.b[e] > 0 ? near.min_y : near.max_y);
              outside = largest < t.bias[e];
              inside = inside && smallest >= t.bias[e];
            }
            if (outside) continue;
            float farthest = INFINITY;  // the bin's farthest stored depth after this triangle
            for (std::uint32_t i = bins.start[bin]; i < bins.start[bin + 1]; ++i) {
              const DistortedSample& sample = bins.samples[i];
              const std::int64_t e0 = t.edge(0, sample.x, sample.y), e1 = t.edge(1, sample.x, sample.y),
                                 e2 = t.edge(2, sample.x, sample.y);
              if (!inside && !t.covers(e0, e1, e2)) {
                farthest = std::min(farthest, inv_w[sample.pixel]);
                continue;
              }
              ++dc.tested;
              // The depth at the snapped sample, moved to the unsnapped one (exactly the pinhole's
              // value when the sample is a pixel centre: the residual is then 0).
              const float z = t.inv_w_at(e0, e1, e2) + (placement.gradient.x * sample.dx + placement.gradient.y * sample.dy);
              const std::uint32_t p = sample.pixel;
              if (depth_test_wins_at(z, inv_w[p], placement.id, ids[p], p, width, resolver, &dc.ties)) {
                inv_w[p] = z;
                ids[p] = placement.id;
                ++dc.written;
              }
              farthest = std::min(farthest, inv_w[p]);
            }
            bin_farthest[bin] = farthest;
          }
      }
    });
  }
  for (const PrimitiveStats& ps : primitive_stats) s.primitives += ps;
  for (const DrawCounts& dc : draw_counts) {
    s.pixels_tested += dc.tested;
    s.pixels_written += dc.written;
    s.exact_depth_ties += dc.ties;
  }
  s.exact_tie_multiprecision = resolver.multiprecision_evaluations();
  s.raster_ms = elapsed_ms(start);

  start = StageClock::now();
  const DepthReadout readout = depth_readout(prepared.mapping);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pixels, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) inv_w[i] = inv_w[i] > 0.0f ? linear_depth(inv_w[i], readout) : kNoDepth;
  });
  if (options.resolve_colors) {
    resize_large(frame.color, pixels);
    resolve_colors_parallel(scene, camera, frame);
  } else {
    frame.color.clear();
  }
  s.resolve_ms = elapsed_ms(start);
}

Frame render_zbuffer_irregular(const Scene& scene, const Camera& camera, const ZBufferOptions& options, ZBufferStats* stats,
                               const DistortedSamples* samples) {
  Frame frame;
  render_zbuffer_irregular(scene, camera, options, frame, stats, samples);
  return frame;
}

}  // namespace sightline::raster
