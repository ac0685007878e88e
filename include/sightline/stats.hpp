// Typed statistics: what each stage did and where its time went. Every renderer and builder
// returns one of these as a value; the command turns them into JSON (the library never does).
// Times are milliseconds of wall clock on the calling machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include <sightline/export.hpp>
#include <sightline/method.hpp>

namespace sightline {

// How many exact-predicate evaluations there were and how many of them the floating-point filter
// could not decide, so that they were evaluated exactly.
struct PredicateStats {
  std::uint64_t calls = 0;
  std::uint64_t exact = 0;           // the double filter could not decide
  std::uint64_t multiprecision = 0;  // ... nor the extended-precision intervals: Mpzf decided
  PredicateStats& operator+=(const PredicateStats& o) {
    calls += o.calls;
    exact += o.exact;
    multiprecision += o.multiprecision;
    return *this;
  }
};

// What happened to primitives on their way to the rasterizer.
struct SL_API PrimitiveStats {
  std::uint64_t triangles_in = 0;
  std::uint64_t culled_backface = 0;   // skipped by back-face culling (fast z-buffer: also whole clusters)
  std::uint64_t rejected_outcode = 0;  // wholly outside one clip plane
  std::uint64_t culled_frustum = 0;    // fast z-buffer: in a cluster wholly outside the view, skipped before set-up
  std::uint64_t clipped = 0;           // crossed the near/far plane or left the guard band
  std::uint64_t clipped_away = 0;      // clipping left nothing (outside the frustum)
  std::uint64_t degenerate = 0;        // no sample for sure: zero snapped area or off screen
  std::uint64_t rasterized = 0;        // reached the rasterizer with at least one triangle

  PrimitiveStats& operator+=(const PrimitiveStats& o);
};

// What the fast z-buffer skipped and where its time went (all zero for the reference path).
struct BinningStats {
  std::uint64_t tiles = 0;                  // screen tiles (64 x 64 pixels)
  std::uint64_t tiles_untouched = 0;        // tiles no triangle was binned to
  std::uint64_t bin_entries = 0;            // (triangle, tile) pairs
  std::uint64_t setup_triangles = 0;        // set-up triangles binned (after clipping and fanning)
  std::uint64_t kernel_tier[3] = {0, 0, 0};  // ... whose edge values fit int32, a double, only int64
  std::uint64_t point_triangles = 0;        // ... with at most 2 x 2 samples, rasterized during setup
  std::uint64_t point_samples = 0;          // their covered samples depth-tested in the tiles
  std::uint64_t no_sample_triangles = 0;    // snapped box holds no pixel centre: dropped before set-up (degenerate)
  std::uint64_t tile_edge_rejected = 0;     // tiles of a triangle's bounding box it misses, skipped in binning
  std::uint64_t tile_depth_rejected = 0;    // (triangle, tile) pairs skipped by the tile's coarse depth
  std::uint64_t blocks_visited = 0;         // 8x8 blocks of (triangle, tile) pairs
  std::uint64_t blocks_edge_rejected = 0;   // ... wholly outside one edge
  std::uint64_t blocks_depth_rejected = 0;  // ... behind everything drawn in the block (coarse depth)
  std::uint64_t blocks_rasterized = 0;
  std::uint64_t thin_rows = 0;              // tile rows of thin triangles (at most a pixel across) walked sample by sample, in place of blocks
  std::uint64_t triangles_depth_rejected = 0;  // set-up triangles whose every block failed the coarse depth test
  std::uint64_t binning_bytes = 0;          // set-up records, bins and per-tile counts in use this frame
  std::string isa;                          // kernels used: "scalar", "avx2", "avx512"
};

// The fast z-buffer's clusters: groups of nearby triangles of one mesh,
// skipped whole when they cannot write a pixel. Zero when the frame was drawn without them.
struct ClusterStats {
  std::uint64_t clusters = 0;
  std::uint64_t frustum_culled = 0;   // wholly outside the view
  std::uint64_t backface_culled = 0;  // every triangle turned away, where culling is allowed
  std::uint64_t facing = 0;           // drawn, every triangle turned towards the eye: no per-triangle facing test
  std::uint64_t occluders = 0;        // drawn first, alone, to find what is hidden (0: the test did not run)
  std::uint64_t occlusion_culled = 0; // behind what the occluders drew
  std::uint64_t occluded_triangles = 0;  // their triangles (counted in primitives.triangles_in)
  double occlusion_ms = 0.0;          // the occluders' pass and the test (counted in setup_ms)
  double hidden_estimate = 0.0;     // share of the drawn triangles the occluders might hide; the test runs from 1/8
  double test_ms = 0.0;               // the tests and the drawn triangles' bits (counted in transform_ms too)
};

struct ZBufferStats {
  PrimitiveStats primitives;
  std::uint64_t pixels_tested = 0;   // covered samples that reached the depth test
  std::uint64_t pixels_written = 0;  // samples that passed it
  std::uint64_t exact_depth_ties = 0;  // depth tests within float32's tie bound, decided exactly (docs/exactness.md)
  std::uint64_t exact_tie_multiprecision = 0;  // ... of them, ray tests that needed multiprecision (coplanar pairs never do)
  bool fast_path = false;            // the tiled path ran (else the reference)
  BinningStats binning;              // fast path only
  ClusterStats clusters;             // fast path with clusters only
  double transform_ms = 0.0;         // vertex transform, outcodes, culling decisions
  double setup_ms = 0.0;             // fast path: clip, setup and binning (the reference counts it in raster_ms)
  double raster_ms = 0.0;            // rasterize and depth test (reference: also clip and setup); fast: id and depth written
  double resolve_ms = 0.0;           // reference: 1/w -> linear depth and shading; fast: shading
};

struct RayCastStats {
  double build_ms = 0.0;  // BVH build (scene commit), paid once per scene
  double trace_ms = 0.0;  // primary rays of the last render
  double resolve_ms = 0.0;
  std::uint64_t rays = 0;
  std::uint64_t hits = 0;
};

// The check's certified reference (Checker::reference): Embree's float32 frame made exact at every
// pixel centre where float32 could be wrong.
struct ReferenceStats {
  double trace_ms = 0.0;       // Embree's frame
  double certify_ms = 0.0;     // finding the uncertain pixels and deciding them exactly
  std::uint64_t near_edge = 0;   // pixels whose centre is within float32 reach of some triangle's edge
  std::uint64_t near_tie = 0;    // hits with another surface (or a clip plane) within float32 reach in depth
  std::uint64_t decided = 0;     // uncertain pixels (either kind), each decided exactly
  std::uint64_t corrected = 0;   // ... where Embree alone was wrong (another triangle, or hit against miss)
  std::uint64_t candidates = 0;  // triangles examined over the decided pixels
};

struct SL_API TraversalStats {
  std::uint64_t nodes_visited = 0;
  std::uint64_t subtrees_culled = 0;   // skipped by the frustum test
  std::uint64_t fragments_visited = 0;
  std::uint64_t eye_on_plane = 0;      // nodes whose plane passes exactly through the eye
  PredicateStats predicates;           // eye-versus-plane tests
  TraversalStats& operator+=(const TraversalStats& o);
};

struct PainterStats {
  TraversalStats traversal;
  PrimitiveStats primitives;          // per triangle with a fragment to draw: its set-up, once a frame
  std::uint64_t pixels_tested = 0;    // covered by a fragment's triangle inside its bounds
  std::uint64_t pixels_written = 0;   // ... and on the fragment's side of every chord
  std::uint64_t pixels_blended = 0;   // written by a translucent fragment
  double transform_ms = 0.0, draw_ms = 0.0, resolve_ms = 0.0;
};

struct ViewPolygonStats {
  std::uint64_t triangles_in = 0;
  std::uint64_t culled_backface = 0;
  std::uint64_t rejected_outcode = 0;
  std::uint64_t edge_on = 0;       // the eye lies in the triangle's plane: it covers no area
  std::uint64_t clipped_near = 0;  // crossed the near plane
};

// Which test first proved that polygon P cannot hide Q, per pair of the depth sort examined
// (Newell's tests, in the order they are tried, and one beyond them).
struct DepthSortProofs {
  std::uint64_t depth = 0;                 // Q is wholly nearer than P
  std::uint64_t bounds = 0;                // their screen bounding boxes do not overlap
  std::uint64_t behind_plane = 0;          // P is wholly behind Q's plane
  std::uint64_t in_front_of_plane = 0;     // Q is wholly in front of P's plane
  std::uint64_t projections_disjoint = 0;  // an edge of one projection separates them
  std::uint64_t behind_over_overlap = 0;   // P is behind Q over the overlap of their projections
};

struct DepthSortStats {
  ViewPolygonStats polygons;
  PrimitiveStats paint;
  std::uint64_t pairs_examined = 0;
  DepthSortProofs proved_by;          // pairs found in order, by the test that proved it
  std::uint64_t reordered = 0;        // Q moved in front of P
  std::uint64_t splits = 0;           // polygons split to break a cycle
  std::uint64_t painted = 0;          // polygons painted (after splits)
  PredicateStats orient;              // orient3d calls of the plane-side and overlap tests
  double sort_ms = 0.0, paint_ms = 0.0, resolve_ms = 0.0;
};

struct ScanlineStats {
  PrimitiveStats primitives;
  std::uint64_t runs = 0;               // (triangle, row) pairs with covered pixels
  std::uint64_t segments = 0;           // spans between events with at least one triangle
  std::uint64_t overlap_segments = 0;   // ... with more than one
  std::uint64_t coherent_segments = 0;  // overlaps decided by their two ends
  std::uint64_t pixel_compares = 0;     // pixels resolved one by one
  double setup_ms = 0.0, scan_ms = 0.0, resolve_ms = 0.0;
};

struct WarnockStats {
  PrimitiveStats primitives;
  std::uint64_t areas = 0;            // areas examined
  std::uint64_t empty = 0;            // decided: nothing there
  std::uint64_t single = 0;           // decided: one triangle, rasterized in the area
  std::uint64_t surrounder = 0;       // decided: a surrounding triangle in front of all others
  std::uint64_t pixels = 0;           // subdivided down to one pixel
  std::uint64_t classified = 0;       // triangle-area classifications
  int max_level = 0;
  double setup_ms = 0.0, subdivide_ms = 0.0, resolve_ms = 0.0;
};

// One frame of any method: the method's own counters, and the time of the whole call.
struct RenderStats {
  Method method = Method::ZBuffer;
  double ms = 0.0;
  // The most the call counted against the memory budget (frame, working buffers, and the BVH or
  // BSP tree when this call built them): a budget of at least this much lets the same call run.
  std::uint64_t memory_bytes = 0;
  std::variant<ZBufferStats, RayCastStats, PainterStats, DepthSortStats, ScanlineStats, WarnockStats> detail;
};

struct BspBuildStats {
  std::uint64_t input_triangles = 0;       // triangles of the scene
  std::uint64_t degenerate_triangles = 0;  // exactly collinear: no plane, left out of the tree
  std::uint64_t nodes = 0;
  std::uint64_t fragments = 0;
  std::uint64_t splits = 0;                // fragments cut in two
  std::uint64_t max_depth = 0;             // nodes on the longest root-to-leaf path
  double mean_depth = 0.0;                 // depth of a fragment's node, averaged over fragments
  PredicateStats predicates;               // side-of-plane tests of the partition (calls, exact fallbacks)
  std::uint64_t score_estimates = 0;       // filter-only tests ranking candidate planes (never stored)
  PredicateStats constructions;            // split vertices enclosed (calls, exact fallbacks)
  double build_ms = 0.0;
  std::uint32_t threads = 1;

  double fragment_ratio() const {
    const std::uint64_t used = input_triangles - degenerate_triangles;
    return used ? static_cast<double>(fragments) / static_cast<double>(used) : 0.0;
  }
};

// Exact area sampling (AntiAliasing::exact).
struct ExactCoverageStats {
  TraversalStats traversal;
  std::uint64_t fragments = 0;           // visited in order
  std::uint64_t fragments_culled = 0;    // back-face culled
  std::uint64_t fragments_clipped = 0;   // nothing left after near/far clipping, or zero area
  std::uint64_t pixel_visits = 0;        // (fragment, pixel) pairs tested against the pieces
  std::uint64_t visible_parts = 0;       // pieces found visible
  std::uint64_t max_pieces = 0;          // most uncovered pieces any pixel held
  double ms = 0.0;
};

// Supersampling (AntiAliasing::sampling).
struct SupersampleStats {
  int frames = 0;                 // z-buffer frames rendered (patterns shared by all pixels)
  std::uint64_t samples = 0;      // visibility samples taken
  double visibility_ms = 0.0;     // rendering / ray casting
  double filter_ms = 0.0;         // weighting and normalising
};

struct AntiAliasStats {
  double ms = 0.0;
  std::uint64_t memory_bytes = 0;  // as RenderStats::memory_bytes
  std::optional<ExactCoverageStats> exact;     // exact area sampling
  std::optional<SupersampleStats> supersample;  // supersampling
  std::optional<Method> visibility;            // what resolved the samples' visibility (ZBuffer or RayCast)
};

}  // namespace sightline
