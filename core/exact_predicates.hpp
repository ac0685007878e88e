// Exact geometric decisions on double-precision input: the one set of exact predicates of the
// engine, used by the BSP build and traversal, depth sort and the visibility check. CGAL's number
// types (interval arithmetic, Mpzf, exact rationals) stay behind this interface, in one .cpp, so
// only core/exact_predicates.cpp pays CGAL's compile time.
//
// Every input double is taken as the exact rational it represents: vertices, and the camera's
// eye, basis vectors and projection scales as ViewTransform holds them. The ray through pixel
// (x, y) is eye + t * d with d = forward + right * (ndc_x - shift_x) / scale_x +
// up * (ndc_y - shift_y) / scale_y, exactly.
//
// Side-of-plane tests are filtered: a floating-point evaluation with a proven error bound decides
// almost every case (in the style of Shewchuk's orient3d "A" bound, 1997); what it cannot separate
// from zero goes to interval arithmetic in extended precision (x87 long double, 11 more bits),
// and only what that cannot decide either is evaluated exactly (CGAL::Mpzf: every predicate here
// is a polynomial in the input doubles, so no division is needed).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "core/view_transform.hpp"
#include <sightline/stats.hpp>

namespace sightline {

struct PredicateStats;

// Sign (-1, 0, +1) of det[b - a, c - a, d - a]: > 0 when d lies on the side of plane (a, b, c)
// that its normal (b - a) x (c - a) points to. Exact for all finite inputs (a non-finite input is
// an InternalError): a double filter with Shewchuk's bound, then the stages of orient3d_exact.
// Counts into stats when given (calls; exact: the double filter could not decide).
int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
             PredicateStats* stats = nullptr);

// orient3d's double filter alone: its sign, or kUndecided (also for NaN input).
int orient3d_filtered(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// orient3d without the double filter, for callers that ran it themselves: the extended-precision
// stage, then Mpzf (counted in stats->multiprecision when stats is given).
int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                   PredicateStats* stats = nullptr);

// Sign of ((b - a) x (c - a)) . v, exactly: which side of plane (a, b, c) the point at infinity in
// direction v lies on (an orthographic view's viewer, v = -forward). Extended-precision
// intervals, then Mpzf (counted in stats->multiprecision when given); callers filter first.
int orient3d_direction_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& v,
                             PredicateStats* stats = nullptr);

// The same with a double filter first (the bound of filtered_side with the point at infinity:
// 12 eps * sum(permanent_i |v_i|)), counted in stats (calls; exact: the filter could not decide).
int orient3d_direction(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& v,
                       PredicateStats* stats = nullptr);

// The extended-precision stage alone: the exact sign, or kUndecided (for ranking heuristics).
int orient3d_estimate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d);

// Sign of det[b - a, c - a] in 2D, exactly (a double filter, then Mpzf).
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);

// True when a, b and c lie on one line (or coincide), decided exactly.
bool collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// A plane through three double points, exactly, with what the filter needs precomputed.
using PlanePoints = std::array<glm::dvec3, 3>;

struct FilteredPlane {
  PlanePoints points{};           // the exact plane: (b - a) x (c - a) is its normal
  glm::dvec3 normal{0.0};         // fl((b - a) x (c - a)), componentwise as u_y v_z - u_z v_y, ...
  glm::dvec3 permanent{0.0};      // |u_y v_z| + |u_z v_y|, ...: the scale of each normal component
  double abs_normal_sum = 0.0;    // |normal.x| + |normal.y| + |normal.z|
  double permanent_sum = 0.0;
  bool filter_usable = false;     // false: differences out of the filter's safe range; always exact
};

FilteredPlane make_filtered_plane(const PlanePoints& points);

// The exact normal (b - a) x (c - a) of a plane, each component enclosed in [lo, hi] (Mpzf, then
// rounded outward to doubles): for planes whose double normal (FilteredPlane::normal) is mostly
// rounding error, as a near-collinear sliver's is. Multiprecision: callers cache it.
struct NormalBounds {
  glm::dvec3 lo{0.0}, hi{0.0};
};
NormalBounds exact_normal_bounds(const PlanePoints& points);

// The filter's verdict when it cannot decide.
inline constexpr int kUndecided = 2;

// Sign of the plane's equation at every point within `radius` (max norm) of `p`, or kUndecided.
// With radius 0 and an exact p this is orient3d(a, b, c, p) whenever it is decided.
//
// Error bound (u = fl(b - a), v = fl(c - a), w = fl(p - a), eps = 2^-53): the computed
// n = fl(u x v) is within 5 eps * permanent of the exact normal per component, and the computed
// value n . w is then within 9 eps * sum(permanent_i |w_i|) of the exact one (to first order);
// 12 eps leaves room for the second-order terms and the rounding of the bound itself. A box of
// radius r adds r * sum(|n_i| + 10 eps * permanent_i). Valid while no product under- or
// overflows: every nonzero |difference| within [2^-300, 2^300] (else kUndecided).
inline int filtered_side(const FilteredPlane& s, const glm::dvec3& p, double radius) {
  constexpr double kRelative = 12.0 * 0x1p-53;
  constexpr double kLow = 0x1p-300, kHigh = 0x1p300;
  if (!s.filter_usable) return kUndecided;
  const glm::dvec3 w = p - s.points[0];
  const glm::dvec3 aw = glm::abs(w);
  const auto in_range = [](double x) { return x == 0.0 || (x >= kLow && x <= kHigh); };
  if (!(in_range(aw.x) && in_range(aw.y) && in_range(aw.z))) return kUndecided;
  const double value = (s.normal.x * w.x + s.normal.y * w.y) + s.normal.z * w.z;
  const double magnitude = (s.permanent.x * aw.x + s.permanent.y * aw.y) + s.permanent.z * aw.z;
  double bound = kRelative * magnitude;
  if (radius != 0.0) bound += radius * (s.abs_normal_sum * (1.0 + 0x1p-48) + 0x1p-49 * s.permanent_sum);
  if (value > bound) return 1;
  if (-value > bound) return -1;
  return kUndecided;  // also for NaN (an infinite radius)
}

// orient3d(plane, p), counted: the filter first, then the exact evaluation.
int side_of_point(const FilteredPlane& plane, const glm::dvec3& p, PredicateStats& stats);

// Sign of `query`'s plane equation at the common point of the three planes p0, p1, p2, decided
// exactly (extended-precision intervals, then Mpzf, counted in stats->multiprecision). Throws
// InternalError when the three planes do not meet in exactly one point.
int side_of_plane_intersection(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2,
                               const PlanePoints& query, PredicateStats* stats = nullptr);

// The extended-precision stage alone: the exact sign, or kUndecided (for ranking heuristics).
int side_of_plane_intersection_estimate(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2,
                                        const PlanePoints& query);

// A box around the common point of three planes: the true point is within `radius` (max norm) of
// `center`. Interval arithmetic first; when that box is wider than about 2^-40 of the coordinates
// (nearly parallel planes) the point is computed with exact rationals and rounded to a box of a few
// ulps (exact_fallback = true). Throws InternalError when the planes do not meet in one point.
struct VertexBox {
  glm::dvec3 center{0.0};
  double radius = 0.0;
  bool exact_fallback = false;
};
VertexBox enclose_plane_intersection(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2);

// True when the centre of pixel (x, y) lies within `tolerance_px` (screen pixels, Euclidean) of
// the projection of the part of segment ab with near <= depth <= far. Decided exactly against
// tolerance_px^2 (which must be a double; its square is taken exactly). For a distorted view the
// centre is its sample on the pinhole plane (ViewTransform::pixel_sample, taken as exact) and the
// distance is in that plane's pixels.
bool pixel_centre_near_segment(const ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, double tolerance_px);

// Which of two planes the ray through the centre of pixel (x, y) meets nearer the eye, exactly:
// +1 when it meets plane a first (smaller ray parameter), -1 when plane b, 0 when both at the same
// point (the planes coincide there) or when the ray is parallel to either plane. The ray
// direction is scaled by the positive W * H * scale_x * scale_y so that it is a polynomial in the
// inputs; the comparison is then sign((N_b Dn_a - N_a Dn_b) Dn_a Dn_b) with N = n . (p - eye),
// Dn = n . dir: a double filter first, then extended-precision intervals, then Mpzf (counted in
// stats->multiprecision). A distorted camera's ray is its double undistorted ray
// (ViewTransform::pixel_ray_direction), taken as exact.
int nearer_plane_along_pixel_ray(const ViewTransform& view, int x, int y, const PlanePoints& a, const PlanePoints& b,
                                 PredicateStats* stats = nullptr);

enum class RayCoverage { Inside, OnBoundary, Outside };

// How the ray through the centre of pixel (x, y) meets triangle abc, exactly: Inside when it
// crosses the interior at a depth within [near, far], OnBoundary when it touches an edge or a
// vertex there (or the hit is exactly at near or far), Outside otherwise (including degenerate
// triangles and rays in the triangle's plane). A distorted view's ray is its double undistorted
// one, taken as exact.
RayCoverage pixel_ray_coverage(const ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c);

}  // namespace sightline
