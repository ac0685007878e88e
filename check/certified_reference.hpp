// The certified reference: Embree's float32 answer made exact at every pixel centre.
//
// Embree sees float32 vertices and rays, so its answer can differ from the exact one only where the
// pixel-centre ray passes within float32 reach of an edge of some triangle (coverage), or meets two
// surfaces within float32 reach of each other in depth (order). Both sets are found conservatively:
// - edges: every edge of every triangle, clipped to [near, far], is swept across the image; a centre
//   within the float32 bound of it is uncertain, with that triangle as a candidate. The bound at a
//   point of the edge at depth w is the check's (check/pixel_classifier.hpp's ray term) doubled:
//   f 2^-21 (1 + (max_v |v - o| + |eye - o|) / w), f the focal length in pixels, o the caster's
//   local origin;
// - ties: at every hit, the ray segment within 2^-19 t + 2^-21 (R + |eye - o|) of the hit depth t
//   (R the scene's radius) is searched for other triangles; any found makes the pixel uncertain,
//   as does a hit that close to the near or far plane.
// A distorted camera's centres are its samples on the pinhole plane (ViewTransform::pixel_sample),
// binned into cells for the edge sweep, and the bound grows with the widest ray
// (float_reach_spread in check/pixel_classifier.hpp).
// At an uncertain pixel the candidates (those triangles, every hit on the centre ray, Embree's own)
// are decided with the core's exact predicates on the input doubles: the covering candidate
// (pixel_ray_coverage not Outside) met first along the pixel-centre ray (nearer_plane_along_pixel_ray)
// wins; where planes coincide at the centre, the smaller id. Depth is then the winner's plane depth
// in double and colour is shaded again. With the scene's plane groups (raster/plane_groups.hpp), a
// tie among members of one group (duplicated faces, coplanar quads split two ways) is the id rule
// at once: an integer compare instead of a coplanarity test per candidate.
#pragma once

#include <cstdint>
#include <memory>

#include <sightline/frame.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

#include "check/plane_samples.hpp"
#include "core/pixel_ray_table.hpp"
#include "core/view_transform.hpp"
#include "raster/plane_groups.hpp"
#include "raycast/all_hits.hpp"

namespace sightline::check {

// Corrects `frame` (the ray caster's, of `camera`) in place; `local_origin` is the ray caster's,
// `lens` its points for a distorted camera and `samples` their places on the plane (each computed
// here when it does not fit); `planes` the scene's plane groups when built (null: every tie is
// tested). Returns what was done (sightline/stats.hpp ReferenceStats).
ReferenceStats certify_reference(const Scene& scene, const Camera& camera, const raycast::AllHitsCaster& all_hits,
                                 const glm::dvec3& local_origin, Frame& frame, std::shared_ptr<const LensPoints> lens = nullptr,
                                 std::shared_ptr<const PlaneSamples> samples = nullptr,
                                 const raster::PlaneGroups* planes = nullptr);

}  // namespace sightline::check
