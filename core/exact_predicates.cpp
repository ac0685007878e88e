// Exact and filtered predicates over doubles. Three CGAL number types serve three purposes:
// Interval_nt encloses constructed points, Mpzf evaluates sign predicates exactly (ring
// operations only), and Exact_rational (Gmpq) handles the few computations that divide.
#include "core/exact_predicates.hpp"

#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>

#include <algorithm>
#include <array>
#include <glm/geometric.hpp>
#include <utility>
#include <cfenv>

#include "core/invariant.hpp"

namespace sightline {
namespace {

using Q = CGAL::Exact_rational;
using Interval = CGAL::Interval_nt<false>;  // requires a Protect_FPU_rounding<true> scope

// A 3-vector over any of the number types; the predicates below are written once for all of them.
template <class NT>
struct Vec {
  NT x, y, z;
};

template <class NT>
Vec<NT> vec(const glm::dvec3& v) {
  return {NT(v.x), NT(v.y), NT(v.z)};
}
template <class NT>
Vec<NT> sub(const Vec<NT>& a, const Vec<NT>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class NT>
Vec<NT> add(const Vec<NT>& a, const Vec<NT>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class NT>
Vec<NT> scale(const Vec<NT>& a, const NT& s) {
  return {a.x * s, a.y * s, a.z * s};
}
template <class NT>
NT dot(const Vec<NT>& a, const Vec<NT>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class NT>
Vec<NT> cross(const Vec<NT>& a, const Vec<NT>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// A plane as a point on it and its (unnormalised) normal, both in NT.
template <class NT>
struct PlaneNT {
  Vec<NT> point, normal;
};

template <class NT>
PlaneNT<NT> plane_nt(const PlanePoints& p) {
  const Vec<NT> a = vec<NT>(p[0]);
  return {a, cross(sub(vec<NT>(p[1]), a), sub(vec<NT>(p[2]), a))};
}

// The common point x of three planes, as x = o + X / W with o = p0's point (Cramer's rule on
// n_i . (x - o) = n_i . (a_i - o); the first right-hand side is zero by the choice of o).
template <class NT>
struct Meet {
  Vec<NT> origin, numerator;
  NT denominator;
};

template <class NT>
Meet<NT> meet(const PlaneNT<NT>& p0, const PlaneNT<NT>& p1, const PlaneNT<NT>& p2) {
  const NT h1 = dot(p1.normal, sub(p1.point, p0.point));
  const NT h2 = dot(p2.normal, sub(p2.point, p0.point));
  const Vec<NT> numerator = add(scale(cross(p2.normal, p0.normal), h1), scale(cross(p0.normal, p1.normal), h2));
  return {p0.point, numerator, dot(p0.normal, cross(p1.normal, p2.normal))};
}

int sign_of(const CGAL::Mpzf& v) { return static_cast<int>(CGAL::sign(v)); }
int sign_of(const Q& v) { return static_cast<int>(CGAL::sign(v)); }

// Interval arithmetic in x87 extended precision (64-bit significand): the stage between the
// double filter and Mpzf. Every operation rounds upward (the caller holds an UpwardRounding);
// lower bounds are computed as negated upper bounds of the negated operands. This file is built
// with -frounding-math so the compiler keeps these operations where the rounding mode is set.
struct Extended {
  long double lo, hi;
  Extended() : lo(0), hi(0) {}
  Extended(double v) : lo(v), hi(v) {}  // NOLINT: exact, as every double is a long double
  Extended(long double l, long double h) : lo(l), hi(h) {}
  friend Extended operator+(const Extended& a, const Extended& b) { return {-((-a.lo) + (-b.lo)), a.hi + b.hi}; }
  friend Extended operator-(const Extended& a, const Extended& b) { return {-((-a.lo) + b.hi), a.hi + (-b.lo)}; }
  // By the signs of the bounds: two products unless both straddle zero. down(x y) = -up(-x y).
  friend Extended operator*(const Extended& a, const Extended& b) {
    const auto product = [](long double x_lo, long double y_lo, long double x_hi, long double y_hi) {
      return Extended(-((-x_lo) * y_lo), x_hi * y_hi);
    };
    if (a.lo >= 0) {
      if (b.lo >= 0) return product(a.lo, b.lo, a.hi, b.hi);
      if (b.hi <= 0) return product(a.hi, b.lo, a.lo, b.hi);
      return product(a.hi, b.lo, a.hi, b.hi);
    }
    if (a.hi <= 0) {
      if (b.lo >= 0) return product(a.lo, b.hi, a.hi, b.lo);
      if (b.hi <= 0) return product(a.hi, b.hi, a.lo, b.lo);
      return product(a.lo, b.hi, a.lo, b.lo);
    }
    if (b.lo >= 0) return product(a.lo, b.hi, a.hi, b.hi);
    if (b.hi <= 0) return product(a.hi, b.lo, a.lo, b.lo);
    return {std::min(-((-a.lo) * b.hi), -((-a.hi) * b.lo)), std::max(a.lo * b.lo, a.hi * b.hi)};
  }
};

int sign_of(const Extended& v) {
  if (v.lo > 0) return 1;
  if (v.hi < 0) return -1;
  return kUndecided;  // also for NaN (overflow)
}

class UpwardRounding {
 public:
  UpwardRounding() : saved_(std::fegetround()) { std::fesetround(FE_UPWARD); }
  ~UpwardRounding() { std::fesetround(saved_); }
  UpwardRounding(const UpwardRounding&) = delete;
  UpwardRounding& operator=(const UpwardRounding&) = delete;

 private:
  int saved_;
};

template <class NT>
int orient3d_in(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const PlaneNT<NT> plane = plane_nt<NT>({a, b, c});
  return sign_of(dot(plane.normal, sub(vec<NT>(d), plane.point)));
}

// Sign of query at the meeting point of p0, p1, p2 (see side_of_plane_intersection); 0 from the
// determinant means the planes do not meet in one point.
template <class NT>
int plane_intersection_side_in(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2,
                               const PlanePoints& query) {
  const Meet<NT> m = meet(plane_nt<NT>(p0), plane_nt<NT>(p1), plane_nt<NT>(p2));
  const int w = sign_of(m.denominator);
  if (w == kUndecided) return kUndecided;
  SL_CHECK(w != 0);
  // query(x) * W = n_q . X + W * n_q . (o - a_q), and sign(query(x)) = sign of that * sign(W).
  const PlaneNT<NT> q = plane_nt<NT>(query);
  const int value = sign_of(NT(dot(q.normal, m.numerator) + m.denominator * dot(q.normal, sub(m.origin, q.point))));
  return value == kUndecided ? kUndecided : value * w;
}

}  // namespace

int orient3d_estimate(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const UpwardRounding rounding;
  return orient3d_in<Extended>(a, b, c, d);
}

int orient3d_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
                   PredicateStats* stats) {
  if (const int extended = orient3d_estimate(a, b, c, d); extended != kUndecided) return extended;
  if (stats) ++stats->multiprecision;
  return orient3d_in<CGAL::Mpzf>(a, b, c, d);
}

FilteredPlane make_filtered_plane(const PlanePoints& points) {
  FilteredPlane s;
  s.points = points;
  const glm::dvec3 u = points[1] - points[0], v = points[2] - points[0];
  const double px0 = u.y * v.z, px1 = u.z * v.y;
  const double py0 = u.z * v.x, py1 = u.x * v.z;
  const double pz0 = u.x * v.y, pz1 = u.y * v.x;
  s.normal = {px0 - px1, py0 - py1, pz0 - pz1};
  s.permanent = {std::abs(px0) + std::abs(px1), std::abs(py0) + std::abs(py1), std::abs(pz0) + std::abs(pz1)};
  s.abs_normal_sum = std::abs(s.normal.x) + std::abs(s.normal.y) + std::abs(s.normal.z);
  s.permanent_sum = s.permanent.x + s.permanent.y + s.permanent.z;
  // The bound in filtered_side assumes no product of three differences under- or overflows.
  const auto in_range = [](double x) { return x == 0.0 || (std::abs(x) >= 0x1p-300 && std::abs(x) <= 0x1p300); };
  s.filter_usable = in_range(u.x) && in_range(u.y) && in_range(u.z) && in_range(v.x) && in_range(v.y) && in_range(v.z);
  return s;
}

NormalBounds exact_normal_bounds(const PlanePoints& points) {
  using CGAL::Mpzf;
  const Vec<Mpzf> a = vec<Mpzf>(points[0]);
  const Vec<Mpzf> n = cross(sub(vec<Mpzf>(points[1]), a), sub(vec<Mpzf>(points[2]), a));
  NormalBounds bounds;
  const auto enclose = [&](const Mpzf& value, int i) {
    const std::pair<double, double> range = CGAL::to_interval(value);
    bounds.lo[i] = range.first;
    bounds.hi[i] = range.second;
  };
  enclose(n.x, 0);
  enclose(n.y, 1);
  enclose(n.z, 2);
  return bounds;
}

int side_of_point(const FilteredPlane& plane, const glm::dvec3& p, PredicateStats& stats) {
  ++stats.calls;
  const int filtered = filtered_side(plane, p, 0.0);
  if (filtered != kUndecided) return filtered;
  ++stats.exact;
  return orient3d_exact(plane.points[0], plane.points[1], plane.points[2], p, &stats);
}

int orient3d_filtered(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  // A repeated point makes the determinant exactly zero: common (shared vertices), and no filter
  // could decide it.
  if (d == a || d == b || d == c || a == b || a == c || b == c) return 0;
  // Shewchuk's a-priori bound for a 3x3 determinant of differences (Robust Adaptive
  // Floating-Point Geometric Predicates, 1997: o3derrboundA = (7 + 56 eps) eps), rounded up to 8 eps.
  constexpr double kErrorBound = 8.0 * 0x1p-53;
  const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
  const double vx = c.x - a.x, vy = c.y - a.y, vz = c.z - a.z;
  const double wx = d.x - a.x, wy = d.y - a.y, wz = d.z - a.z;
  const double m0 = vy * wz, m1 = vz * wy, m2 = vz * wx, m3 = vx * wz, m4 = vx * wy, m5 = vy * wx;
  const double det = ux * (m0 - m1) + uy * (m2 - m3) + uz * (m4 - m5);
  const double permanent = std::abs(ux) * (std::abs(m0) + std::abs(m1)) + std::abs(uy) * (std::abs(m2) + std::abs(m3)) +
                           std::abs(uz) * (std::abs(m4) + std::abs(m5));
  const double bound = kErrorBound * permanent;
  if (det > bound) return 1;  // also false for NaN: those are left undecided
  if (det < -bound) return -1;
  return kUndecided;
}

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d, PredicateStats* stats) {
  if (stats) ++stats->calls;
  if (const int filtered = orient3d_filtered(a, b, c, d); filtered != kUndecided) return filtered;
  if (stats) ++stats->exact;
  // The exact stages take every double as the rational it is; NaN or infinity is a caller's bug.
  for (const glm::dvec3* p : {&a, &b, &c, &d})
    SL_CHECK(std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->z));
  return orient3d_exact(a, b, c, d, stats);
}

int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  // Shewchuk's filter (ccwerrboundA, 1997): the double determinant's sign holds when its size
  // passes (3 + 16 eps) eps times the permanent. NaN fails the test and goes to Mpzf as before.
  const double left = (bx - ax) * (cy - ay), right = (by - ay) * (cx - ax), det = left - right;
  constexpr double kBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
  if (std::abs(det) > kBound * (std::abs(left) + std::abs(right))) return det > 0.0 ? 1 : -1;
  using M = CGAL::Mpzf;
  return sign_of((M(bx) - M(ax)) * (M(cy) - M(ay)) - (M(by) - M(ay)) * (M(cx) - M(ax)));
}

bool collinear(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  // Filter: a computed normal component above its error bound (under 5 eps * permanent, see
  // filtered_side) proves the exact cross product nonzero.
  const FilteredPlane plane = make_filtered_plane({a, b, c});
  if (plane.filter_usable)
    for (int i = 0; i < 3; ++i)
      if (std::abs(plane.normal[i]) > 6.0 * 0x1p-53 * plane.permanent[i]) return false;
  // The exact cross product vanishes: its three components are 2D orientations of projections.
  return orient2d(a.x, a.y, b.x, b.y, c.x, c.y) == 0 && orient2d(a.y, a.z, b.y, b.z, c.y, c.z) == 0 &&
         orient2d(a.z, a.x, b.z, b.x, c.z, c.x) == 0;
}

int side_of_plane_intersection_estimate(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2,
                                        const PlanePoints& query) {
  const UpwardRounding rounding;
  return plane_intersection_side_in<Extended>(p0, p1, p2, query);
}

int side_of_plane_intersection(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2,
                               const PlanePoints& query, PredicateStats* stats) {
  if (const int extended = side_of_plane_intersection_estimate(p0, p1, p2, query); extended != kUndecided) return extended;
  if (stats) ++stats->multiprecision;
  return plane_intersection_side_in<CGAL::Mpzf>(p0, p1, p2, query);
}

namespace {

// The pixel-centre ray of pixel (x, y) times W H scale_x scale_y (> 0), division-free and so exact
// in Mpzf: dir = forward K + right cx + up cy, with (ndc_x - shift_x) W = 2 x + 1 - W (1 + shift_x)
// and (ndc_y - shift_y) H = H - 2 y - 1 - H shift_y.
template <class NT>
Vec<NT> scaled_pixel_ray(const ViewTransform& view, int x, int y) {
  const NT sx(view.scale_x), sy(view.scale_y), w(static_cast<double>(view.width)), h(static_cast<double>(view.height));
  const NT cx = view.shift_x == 0.0 ? NT(static_cast<double>(2 * x + 1 - view.width)) * sy * h
                                    : (NT(static_cast<double>(2 * x + 1)) - w * (NT(1.0) + NT(view.shift_x))) * sy * h;
  const NT cy = view.shift_y == 0.0 ? NT(static_cast<double>(view.height - 2 * y - 1)) * sx * w
                                    : (NT(static_cast<double>(view.height - 2 * y - 1)) - h * NT(view.shift_y)) * sx * w;
  const NT k = sx * sy * w * h;
  return add(scale(vec<NT>(view.forward), k), add(scale(vec<NT>(view.right), cx), scale(vec<NT>(view.up), cy)));
}

// An orthographic view's pixel-centre ray, without division: it starts at
// o = eye + right (2x + 1 - W) / (W scale_x) + up (H - 2y - 1) / (H scale_y) and runs along
// forward; `origin` is k o with k = scale_x scale_y W H (> 0), and `scale` is k.
template <class NT>
struct ScaledOrthoRay {
  Vec<NT> origin;
  NT scale;
};

template <class NT>
ScaledOrthoRay<NT> scaled_ortho_ray(const ViewTransform& view, int x, int y) {
  const NT sx(view.scale_x), sy(view.scale_y), w(static_cast<double>(view.width)), h(static_cast<double>(view.height));
  const NT cx = NT(static_cast<double>(2 * x + 1 - view.width)) * sy * h;
  const NT cy = NT(static_cast<double>(view.height - 2 * y - 1)) * sx * w;
  const NT k = sx * sy * w * h;
  return {add(scale(vec<NT>(view.eye), k), add(scale(vec<NT>(view.right), cx), scale(vec<NT>(view.up), cy))), k};
}

// See pixel_ray_coverage: the same decision without division (so exact in Mpzf), kUndecided when
// NT cannot tell a sign. Returns 0 Inside, 1 OnBoundary, 2 Outside.
template <class NT>
int pixel_ray_coverage_in(const ViewTransform& view, int x, int y, const glm::dvec3& a, const glm::dvec3& b,
                          const glm::dvec3& c) {
  constexpr int kInside = 0, kOnBoundary = 1, kOutside = 2;
  // A pinhole's rays leave the eye along the scaled pixel ray; an orthographic view's leave the
  // scaled origin k o along forward, with every point scaled by the same k > 0 (signs unchanged).
  const bool ortho = view.orthographic;
  const ScaledOrthoRay<NT> ortho_ray = ortho ? scaled_ortho_ray<NT>(view, x, y) : ScaledOrthoRay<NT>{};
  const NT k = ortho ? ortho_ray.scale : NT(1.0);
  // A distorted camera's ray is the double undistorted one (a pinhole's is exact in the inputs).
  const Vec<NT> dir = ortho ? vec<NT>(view.forward)
                            : view.distortion ? vec<NT>(view.pixel_ray_direction(x, y)) : scaled_pixel_ray<NT>(view, x, y);
  const Vec<NT> eye = ortho ? ortho_ray.origin : vec<NT>(view.eye);
  const Vec<NT> qa = scale(vec<NT>(a), k), qb = scale(vec<NT>(b), k), qc = scale(vec<NT>(c), k);
  const Vec<NT> ea = sub(qa, eye), eb = sub(qb, eye), ec = sub(qc, eye);
  // Which side of each edge's plane through the eye the ray passes.
  const int s0 = sign_of(NT(dot(cross(ea, eb), dir))), s1 = sign_of(NT(dot(cross(eb, ec), dir))),
            s2 = sign_of(NT(dot(cross(ec, ea), dir)));
  const auto strictly = [](int s, int want) { return s != kUndecided && s == want; };
  // Some edge strictly on each side: outside, whatever the others are.
  if ((strictly(s0, 1) || strictly(s1, 1) || strictly(s2, 1)) && (strictly(s0, -1) || strictly(s1, -1) || strictly(s2, -1)))
    return kOutside;
  if (s0 == kUndecided || s1 == kUndecided || s2 == kUndecided) return kUndecided;
  const Vec<NT> normal = cross(sub(qb, qa), sub(qc, qa));
  const NT denominator = dot(normal, dir);
  const int sd = sign_of(denominator);
  if (sd == kUndecided) return kUndecided;
  if (sd == 0) return kOutside;  // degenerate triangle, or the ray lies in its plane
  // depth = (dir . forward) (n . ea) / (n . dir); compared with near and far times (n . dir).
  // Orthographic: the hit o + t f with t = (n . ea) / (n . f) has depth (o - eye) . f + t (f . f),
  // times k (n . f): ((k o - k eye) . f) (n . f) + (n . ea) (f . f), against k near (n . f).
  const Vec<NT> forward = vec<NT>(view.forward);
  const NT scaled_depth = ortho ? NT(dot(sub(eye, scale(vec<NT>(view.eye), k)), forward) * denominator +
                                     dot(normal, ea) * dot(forward, forward))
                                : NT(dot(dir, forward) * dot(normal, ea));
  const int below_near = sign_of(NT(scaled_depth - NT(view.near) * k * denominator));
  const int above_far = sign_of(NT(scaled_depth - NT(view.far) * k * denominator));
  if (below_near == kUndecided || above_far == kUndecided) return kUndecided;
  const int near_side = below_near * sd, far_side = above_far * sd;  // signs of depth - near, depth - far
  if (near_side < 0 || far_side > 0) return kOutside;
  const bool touching = s0 == 0 || s1 == 0 || s2 == 0 || near_side == 0 || far_side == 0;
  return touching ? kOnBoundary : kInside;
}

// See nearer_plane_along_pixel_ray. kUndecided when NT cannot tell a sign.
template <class NT>
int nearer_plane_in(const ViewTransform& view, int x, int y, const PlanePoints& a, const PlanePoints& b) {
  const PlaneNT<NT> pa = plane_nt<NT>(a), pb = plane_nt<NT>(b);
  if (view.orthographic) {
    // t = n . (p - o) / (n . forward); both numerators scaled by the same k > 0.
    const ScaledOrthoRay<NT> ray = scaled_ortho_ray<NT>(view, x, y);
    const Vec<NT> forward = vec<NT>(view.forward);
    const int sa = sign_of(NT(dot(pa.normal, forward))), sb = sign_of(NT(dot(pb.normal, forward)));
    if (sa == kUndecided || sb == kUndecided) return kUndecided;
    if (sa == 0 || sb == 0) return 0;
    const NT value = dot(pb.normal, sub(scale(pb.point, ray.scale), ray.origin)) * dot(pa.normal, forward) -
                     dot(pa.normal, sub(scale(pa.point, ray.scale), ray.origin)) * dot(pb.normal, forward);
    const int sv = sign_of(value);
    return sv == kUndecided ? kUndecided : sv * sa * sb;
  }
  // A distorted camera's ray is the double undistorted one (a pinhole's is exact in the inputs).
  const Vec<NT> dir = view.distortion ? vec<NT>(view.pixel_ray_direction(x, y)) : scaled_pixel_ray<NT>(view, x, y);
  const Vec<NT> eye = vec<NT>(view.eye);
  const int sa = sign_of(NT(dot(pa.normal, dir))), sb = sign_of(NT(dot(pb.normal, dir)));
  if (sa == kUndecided || sb == kUndecided) return kUndecided;
  if (sa == 0 || sb == 0) return 0;
  // t_b - t_a = (N_b Dn_a - N_a Dn_b) / (Dn_a Dn_b).
  const NT value = dot(pb.normal, sub(pb.point, eye)) * dot(pa.normal, dir) -
                   dot(pa.normal, sub(pa.point, eye)) * dot(pb.normal, dir);
  const int sv = sign_of(value);
  return sv == kUndecided ? kUndecided : sv * sa * sb;
}

// nearer_plane_in in double with a running error bound, for the common case of planes that are
// clearly apart along the ray: kUndecided unless every sign it needs is beyond its bound.
//   - the ray d = pixel_ray_direction = forward + right s + up t (u = 2^-53): s = (ndc_x -
//     shift_x) / scale_x is within 8 u (2 + |shift_x|) / scale_x of its exact value (ndc_x in
//     [-1, 1] carries two roundings, the difference and the quotient one each, the last relative
//     to |s| <= |d|), t likewise, so each component of d is within e_d = 8 u ((2 + |shift_x|) /
//     scale_x + (2 + |shift_y|) / scale_y) + 12 u |d|_1 of the exact pixel-centre ray with forward
//     component 1 (the axes are orthonormal, so each component's permanent |forward_i| +
//     |right_i s| + |up_i t| is at most 3 |d|);
//   - the normal n = (p1 - p0) x (p2 - p0): component i within 5 u P_i, P_i the permanent
//     |u_j v_k| + |u_k v_j| of the computed differences (each carries one rounding);
//   - Dn = n . d within 8 u sum_i P_i |d_i| + e_d sum_i P_i (the dot's own rounding included);
//     N = n . (p0 - eye) within 9 u sum_i P_i |w_i| (w = p0 - eye carries one rounding);
//   - the value N_b Dn_a - N_a Dn_b within the first-order propagation of those, plus the
//     rounding of its two products and difference; every bound doubled for the rounding of
//     computing it.
// Inputs whose magnitudes could under- or overflow those products are left to the intervals.
int nearer_plane_in_double(const ViewTransform& view, int x, int y, const PlanePoints& a, const PlanePoints& b) {
  constexpr double u = 0x1p-53;
  // An orthographic view's goes to the intervals.
  if (view.orthographic) return kUndecided;
  const glm::dvec3 d = view.pixel_ray_direction(x, y);
  // A distorted camera's ray is the computed double one itself, so it carries no error.
  const double ray_error =
      view.distortion ? 0.0
                      : 8.0 * u * ((2.0 + std::abs(view.shift_x)) / view.scale_x + (2.0 + std::abs(view.shift_y)) / view.scale_y) +
                            12.0 * u * (std::abs(d.x) + std::abs(d.y) + std::abs(d.z));
  struct Terms {
    double dn, dn_error, n_eye, n_eye_error;
  };
  const auto terms = [&](const PlanePoints& p) {
    const glm::dvec3 e0 = p[1] - p[0], e1 = p[2] - p[0], w = p[0] - view.eye;
    const glm::dvec3 n = glm::cross(e0, e1);
    const glm::dvec3 permanent{std::abs(e0.y * e1.z) + std::abs(e0.z * e1.y), std::abs(e0.z * e1.x) + std::abs(e0.x * e1.z),
                               std::abs(e0.x * e1.y) + std::abs(e0.y * e1.x)};
    const double sum = permanent.x + permanent.y + permanent.z;
    const double along = permanent.x * std::abs(d.x) + permanent.y * std::abs(d.y) + permanent.z * std::abs(d.z);
    const double weighted = permanent.x * std::abs(w.x) + permanent.y * std::abs(w.y) + permanent.z * std::abs(w.z);
    return Terms{glm::dot(n, d), 2.0 * (8.0 * u * along + 1.01 * ray_error * sum), glm::dot(n, w), 2.0 * 9.0 * u * weighted};
  };
  const Terms ta = terms(a), tb = terms(b);
  for (const Terms& t : {ta, tb}) {
    const double big = std::max({t.dn_error, t.n_eye_error, std::abs(t.dn), std::abs(t.n_eye)});
    if (!(big < 1e100) || !(t.dn_error > 1e-100) || !(t.n_eye_error > 1e-100)) return kUndecided;
    if (!(std::abs(t.dn) > t.dn_error)) return kUndecided;  // the sign of Dn (or Dn = 0) is the intervals' to decide
  }
  const double p0 = tb.n_eye * ta.dn, p1 = ta.n_eye * tb.dn;
  const double value = p0 - p1;
  const double error = 2.0 * ((std::abs(tb.n_eye) + tb.n_eye_error) * ta.dn_error + std::abs(ta.dn) * tb.n_eye_error +
                              (std::abs(ta.n_eye) + ta.n_eye_error) * tb.dn_error + std::abs(tb.dn) * ta.n_eye_error +
                              4.0 * u * (std::abs(p0) + std::abs(p1)));
  if (!(std::abs(value) > error)) return kUndecided;
  const int sv = value > 0.0 ? 1 : -1, sa = ta.dn > 0.0 ? 1 : -1, sb = tb.dn > 0.0 ? 1 : -1;
  return sv * sa * sb;
}

}  // namespace

namespace {

template <class NT>
int direction_side_in(const PlanePoints& p, const glm::dvec3& v) {
  return sign_of(NT(dot(plane_nt<NT>(p).normal, vec<NT>(v))));
}

}  // namespace

int orient3d_direction_exact(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& v,
                             PredicateStats* stats) {
  const PlanePoints p{a, b, c};
  {
    const UpwardRounding rounding;
    if (const int extended = direction_side_in<Extended>(p, v); extended != kUndecided) return extended;
  }
  if (stats) ++stats->multiprecision;
  return direction_side_in<CGAL::Mpzf>(p, v);
}

int orient3d_direction(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& v,
                       PredicateStats* stats) {
  if (stats) ++stats->calls;
  const FilteredPlane plane = make_filtered_plane({a, b, c});
  const glm::dvec3 av = glm::abs(v);
  const auto in_range = [](double x) { return x == 0.0 || (x >= 0x1p-300 && x <= 0x1p300); };
  if (plane.filter_usable && in_range(av.x) && in_range(av.y) && in_range(av.z)) {
    // As filtered_side with p - a replaced by v: no difference to round, so no offset terms.
    const double value = (plane.normal.x * v.x + plane.normal.y * v.y) + plane.normal.z * v.z;
    const double bound = 12.0 * 0x1p-53 * ((plane.permanent.x * av.x + plane.permanent.y * av.y) + plane.permanent.z * av.z);
    if (value > bound) return 1;
    if (-value > bound) return -1;
  }
  if (stats) ++stats->exact;
  return orient3d_direction_exact(a, b, c, v, stats);
}

int nearer_plane_along_pixel_ray(const ViewTransform& view, int x, int y, const PlanePoints& a, const PlanePoints& b,
                                 PredicateStats* stats) {
  if (stats) ++stats->calls;
  if (const int filtered = nearer_plane_in_double(view, x, y, a, b); filtered != kUndecided) return filtered;
  {
    const UpwardRounding rounding;
    if (const int extended = nearer_plane_in<Extended>(view, x, y, a, b); extended != kUndecided) return extended;
  }
  if (stats) ++stats->multiprecision;
  return nearer_plane_in<CGAL::Mpzf>(view, x, y, a, b);
}

VertexBox enclose_plane_intersection(const PlanePoints& p0, const PlanePoints& p1, const PlanePoints& p2) {
  VertexBox box;
  {
    // Interval arithmetic needs upward rounding for its whole scope.
    CGAL::Protect_FPU_rounding<true> rounding;
    const Meet<Interval> m = meet(plane_nt<Interval>(p0), plane_nt<Interval>(p1), plane_nt<Interval>(p2));
    const Vec<Interval> x = add(m.origin, Vec<Interval>{m.numerator.x / m.denominator, m.numerator.y / m.denominator,
                                                        m.numerator.z / m.denominator});
    const std::array<Interval, 3> c{x.x, x.y, x.z};
    double radius = 0.0, magnitude = 0.0;
    for (int i = 0; i < 3; ++i) {
      // Rounding is upward here, so (sup - inf) is an upper bound of the width.
      radius = std::max(radius, c[i].sup() - c[i].inf());
      magnitude = std::max(magnitude, std::max(std::abs(c[i].inf()), std::abs(c[i].sup())));
      box.center[i] = c[i].inf() + 0.5 * (c[i].sup() - c[i].inf());
    }
    box.radius = radius;  // >= max distance from the centre, which lies inside each interval
    // An infinite interval (the determinant's interval contains zero) falls through as well.
    if (std::isfinite(radius) && radius <= 0x1p-40 * magnitude) return box;
  }
  // Nearly parallel planes: compute the point exactly and enclose each coordinate tightly.
  const Meet<Q> m = meet(plane_nt<Q>(p0), plane_nt<Q>(p1), plane_nt<Q>(p2));
  SL_CHECK(sign_of(m.denominator) != 0);
  const Vec<Q> x = add(m.origin, scale(m.numerator, Q(Q(1) / m.denominator)));
  const std::array<Q, 3> c{x.x, x.y, x.z};
  box.radius = 0.0;
  for (int i = 0; i < 3; ++i) {
    const std::pair<double, double> bounds = CGAL::to_interval(c[i]);
    box.center[i] = bounds.first + 0.5 * (bounds.second - bounds.first);
    box.radius = std::max(box.radius, std::nextafter(bounds.second - bounds.first, HUGE_VAL));
  }
  box.exact_fallback = true;
  return box;
}

// ---- Pixel-ray predicates for the visibility check (exact rationals: they divide) ----

namespace {

using QVec = Vec<Q>;

QVec q(const glm::dvec3& v) { return vec<Q>(v); }

// The exact camera: eye, basis and the pixel-centre ray direction.
struct ExactView {
  QVec eye, right, up, forward;
  Q scale_x, scale_y, shift_x, shift_y, half_width, half_height, near, far;
  bool orthographic = false;

  explicit ExactView(const ViewTransform& v)
      : eye(q(v.eye)), right(q(v.right)), up(q(v.up)), forward(q(v.forward)), scale_x(v.scale_x),
        scale_y(v.scale_y), shift_x(v.shift_x), shift_y(v.shift_y), half_width(Q(v.width) / 2),
        half_height(Q(v.height) / 2), near(v.near), far(v.far), orthographic(v.orthographic) {}

  QVec ray_direction(int x, int y) const {
    const Q ndc_x = (Q(2 * x + 1) / 2) / half_width - 1;
    const Q ndc_y = 1 - (Q(2 * y + 1) / 2) / half_height;
    return add(forward, add(scale(right, Q((ndc_x - shift_x) / scale_x)), scale(up, Q((ndc_y - shift_y) / scale_y))));
  }
  Q depth(const QVec& p) const { return dot(sub(p, eye), forward); }
  // Screen position in pixels (x right, y down from the top-left corner). Precondition: depth > 0.
  std::array<Q, 2> project(const QVec& p) const {
    const QVec v = sub(p, eye);
    if (orthographic) return {(dot(v, right) * scale_x + 1) * half_width, (1 - dot(v, up) * scale_y) * half_height};
    const Q w = dot(v, forward);
    return {(dot(v, right) * scale_x / w + shift_x + 1) * half_width,
            (1 - dot(v, up) * scale_y / w - shift_y) * half_height};
  }
};

}  // namespace

namespace {

// pixel_centre_near_segment in double: 1 or 0 when the distance is clear of the tolerance by far
// more than its rounding error (a generous bound: 1e-9 of the screen coordinates' size, plus 8 ulps
// of the world coordinates' size seen at the nearest depth), else kUndecided.
int near_segment_in_double(const ViewTransform& view, int x, int y, const glm::dvec3& a, const glm::dvec3& b,
                           double tolerance_px) {
  // Clipped on depth (w itself for a pinhole; an orthographic view's w is 1), divided by w.
  const ClipPoint ca = view.to_clip(a), cb = view.to_clip(b);
  const double reach = 1e-9 * (std::abs(ca.depth) + std::abs(cb.depth) + view.far);
  for (const double w : {ca.depth, cb.depth})
    if (std::abs(w - view.near) <= reach || std::abs(w - view.far) <= reach || !std::isfinite(w)) return kUndecided;
  double t_lo = 0.0, t_hi = 1.0;
  for (const auto& [plane, inside_is_above] : {std::pair{view.near, true}, std::pair{view.far, false}}) {
    const double s0 = inside_is_above ? ca.depth - plane : plane - ca.depth,
                 s1 = inside_is_above ? cb.depth - plane : plane - cb.depth;
    if (s0 < 0 && s1 < 0) return 0;
    if (s0 < 0) t_lo = std::max(t_lo, s0 / (s0 - s1));
    if (s1 < 0) t_hi = std::min(t_hi, s0 / (s0 - s1));
  }
  if (t_lo > t_hi) return kUndecided;  // an empty part decided by rounding: let the exact test say
  const auto screen = [&](double t, double& sx, double& sy, double& w) {
    const double cx = ca.x + t * (cb.x - ca.x), cy = ca.y + t * (cb.y - ca.y);
    w = ca.w + t * (cb.w - ca.w);
    sx = (cx / w + 1.0) * 0.5 * view.width;
    sy = (1.0 - cy / w) * 0.5 * view.height;
  };
  double x0, y0, w0, x1, y1, w1;
  screen(t_lo, x0, y0, w0);
  screen(t_hi, x1, y1, w1);
  const glm::dvec2 sample = view.pixel_sample(x, y);
  const double px = sample.x, py = sample.y, ex = x1 - x0, ey = y1 - y0, length2 = ex * ex + ey * ey;
  const double t = length2 > 0.0 ? std::clamp(((px - x0) * ex + (py - y0) * ey) / length2, 0.0, 1.0) : 0.0;
  const double distance = std::hypot(px - (x0 + t * ex), py - (y0 + t * ey));
  const double world = glm::length(a) + glm::length(b) + glm::length(view.eye);
  const double focal = view.width * std::abs(view.scale_x) + view.height * std::abs(view.scale_y);
  const double error = 1e-9 * (1.0 + std::abs(x0) + std::abs(y0) + std::abs(x1) + std::abs(y1)) +
                       8.0 * 0x1p-52 * focal * world / std::min(w0, w1);
  if (!std::isfinite(distance) || !std::isfinite(error)) return kUndecided;
  if (distance + error < tolerance_px) return 1;
  if (distance - error > tolerance_px) return 0;
  return kUndecided;
}

}  // namespace

bool pixel_centre_near_segment(const ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, double tolerance_px) {
  if (const int filtered = near_segment_in_double(view, x, y, a, b, tolerance_px); filtered != kUndecided) return filtered == 1;
  const ExactView v(view);
  QVec p0 = q(a), p1 = q(b);
  // Keep the part of ab with near <= depth <= far (parametric clip, exact).
  const Q d0 = v.depth(p0), d1 = v.depth(p1);
  Q t_lo = 0, t_hi = 1;
  for (const auto& [plane, inside_is_above] : {std::pair{v.near, true}, std::pair{v.far, false}}) {
    const Q s0 = inside_is_above ? d0 - plane : plane - d0;
    const Q s1 = inside_is_above ? d1 - plane : plane - d1;
    if (s0 < 0 && s1 < 0) return false;
    if (s0 < 0) t_lo = CGAL::max(t_lo, Q(s0 / (s0 - s1)));
    if (s1 < 0) t_hi = CGAL::min(t_hi, Q(s0 / (s0 - s1)));
  }
  if (t_lo > t_hi) return false;
  const QVec direction = sub(p1, p0);
  const QVec c0 = add(p0, scale(direction, t_lo)), c1 = add(p0, scale(direction, t_hi));
  // Squared distance from the pixel centre to the projected segment.
  const auto s0 = v.project(c0), s1 = v.project(c1);
  // A distorted view's sample is its double undistorted point, taken as exact.
  const glm::dvec2 sample = view.pixel_sample(x, y);
  const Q px = view.distortion ? Q(sample.x) : Q(2 * x + 1) / 2, py = view.distortion ? Q(sample.y) : Q(2 * y + 1) / 2;
  const Q ex = s1[0] - s0[0], ey = s1[1] - s0[1];
  const Q fx = px - s0[0], fy = py - s0[1];
  const Q length2 = ex * ex + ey * ey;
  Q distance2;
  const Q along = fx * ex + fy * ey;
  if (length2 == 0 || along <= 0) {
    distance2 = fx * fx + fy * fy;
  } else if (along >= length2) {
    const Q gx = px - s1[0], gy = py - s1[1];
    distance2 = gx * gx + gy * gy;
  } else {
    const Q cross_z = fx * ey - fy * ex;
    distance2 = cross_z * cross_z / length2;
  }
  const Q tolerance = tolerance_px;
  return distance2 <= tolerance * tolerance;
}

namespace {

// pixel_ray_coverage in plain double, for the clear cases: Inside or Outside when every sign it
// needs is beyond a generous bound on its rounding error (32 ulps of the products' magnitudes,
// with the inputs' own rounding in a - eye and in the double ray direction), else kUndecided.
int pixel_ray_coverage_in_double(const ViewTransform& view, int x, int y, const glm::dvec3& a, const glm::dvec3& b,
                                 const glm::dvec3& c) {
  constexpr int kInside = 0, kOutside = 2;
  // The exact predicates use the pinhole ray, or a distorted view's double ray, as this does; an
  // orthographic view's goes to the intervals.
  if (view.orthographic) return kUndecided;
  const glm::dvec3 d = view.pixel_ray_direction(x, y);
  const glm::dvec3 ea = a - view.eye, eb = b - view.eye, ec = c - view.eye;
  const double eye = glm::length(view.eye);
  const double m = std::max({glm::length(a), glm::length(b), glm::length(c)}) + eye;  // bounds |v - eye| and its error's scale
  const double length_d = glm::length(d);
  const double bound = 32.0 * 0x1p-53 * m * m * length_d;
  const double s[3] = {glm::dot(glm::cross(ea, eb), d), glm::dot(glm::cross(eb, ec), d), glm::dot(glm::cross(ec, ea), d)};
  bool positive = false, negative = false, unclear = false;
  for (const double v : s) {
    positive = positive || v > bound;
    negative = negative || v < -bound;
    unclear = unclear || std::abs(v) <= bound;
  }
  if (positive && negative) return kOutside;
  if (unclear) return kUndecided;
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double denominator = glm::dot(n, d), numerator = glm::dot(n, ea);
  const double bound_n = 32.0 * 0x1p-53 * 4.0 * m * m;  // on n's components' error, n ~ (2m)^2
  const double error_den = bound_n * length_d, error_num = bound_n * m;
  if (!(std::abs(denominator) > 4.0 * error_den)) return kUndecided;
  const double depth = numerator / denominator * glm::dot(d, view.forward);
  const double error_depth = std::abs(depth) * (error_num / std::max(std::abs(numerator), 1e-300) + 2.0 * error_den / std::abs(denominator)) +
                             8.0 * 0x1p-53 * std::abs(depth);
  if (!std::isfinite(depth) || !std::isfinite(error_depth)) return kUndecided;
  if (depth < view.near - error_depth || depth > view.far + error_depth) return kOutside;
  if (depth > view.near + error_depth && depth < view.far - error_depth) return kInside;
  return kUndecided;
}

}  // namespace

RayCoverage pixel_ray_coverage(const ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c) {
  static constexpr RayCoverage kCodes[] = {RayCoverage::Inside, RayCoverage::OnBoundary, RayCoverage::Outside};
  if (const int filtered = pixel_ray_coverage_in_double(view, x, y, a, b, c); filtered != kUndecided) return kCodes[filtered];
  {
    const UpwardRounding rounding;
    if (const int extended = pixel_ray_coverage_in<Extended>(view, x, y, a, b, c); extended != kUndecided)
      return kCodes[extended];
  }
  return kCodes[pixel_ray_coverage_in<CGAL::Mpzf>(view, x, y, a, b, c)];
}

}  // namespace sightline
