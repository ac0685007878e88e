// Depth sort: Newell, Newell and Sancha, "A solution to the hidden surface problem" (1972).
//
// Polygons are sorted by their farthest depth; the farthest, P, is painted first unless it may
// hide a polygon Q whose depth range overlaps its own. The five tests, in order, each prove P
// cannot hide Q: (1) the depth ranges do not overlap, (2) the screen bounding boxes do not
// overlap, (3) P is wholly on the far side of Q's plane, (4) Q is wholly on the near side of P's
// plane, (5) the projections do not overlap. If all fail and Q may go first ((3) and (4) with the
// roles swapped), Q moves to the front; a polygon that must move twice reveals a cycle (cyclic
// overlap or interpenetration), and P or Q is split by the other's plane. Plane sides and the
// projection test (a separating plane through the eye and an edge) use exact orient3d.
// A sixth test follows the five: over the overlap of the two projections (Sutherland-Hodgman,
// core/clip_half_space.hpp) each plane's 1/w is affine in screen position, so comparing them at the
// overlap's vertices decides whether P is behind Q wherever both are seen. It settles pairs the
// infinite-plane tests cannot (a floor triangle behind a wall straddles the wall's plane), so
// only true interpenetration and true cycles are split. Painting uses the z-buffer's rasterizer
// without a depth test.
#pragma once

#include <cstdint>

#include <sightline/camera.hpp>
#include <sightline/scene.hpp>
#include "core/exact_predicates.hpp"
#include <sightline/frame.hpp>
#include "raster/surface_options.hpp"
#include "raster/view_polygons.hpp"
#include <sightline/stats.hpp>

namespace sightline::raster {

// The overlap tests depth sort may make before it gives up: 9 s of them on this machine (a fan of
// 200,000 needles around one vertex, slightly wavy, stops there), where a frame of a scene of
// 20,000 triangles makes a few million.
inline constexpr std::uint64_t kDepthSortMaxPairTests = std::uint64_t{1} << 28;

// Renders by depth sort. Throws Error(BudgetExceeded, "depth sort", ...) when splitting runs away
// (more than 16x the input polygons plus 4096), which only a pathological scene can cause, and
// when it would make more than kDepthSortMaxPairTests overlap tests (a fan of 200,000 needles
// around one vertex: every pair overlaps in depth), naming the bound, instead of running for minutes.
Frame render_depth_sort(const Scene& scene, const Camera& camera, const SurfaceOptions& options,
                        DepthSortStats* stats = nullptr);

// The painting order alone (indices into polygons, which may grow by splitting), for tests.
std::vector<std::size_t> depth_sort_order(std::vector<ViewPolygon>& polygons, const ViewTransform& view,
                                          DepthSortStats& stats, std::uint64_t max_pair_tests = kDepthSortMaxPairTests);

}  // namespace sightline::raster
