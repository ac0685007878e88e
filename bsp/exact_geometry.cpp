#include "bsp/exact_geometry.hpp"

#include <CGAL/Exact_rational.h>

#include <array>

namespace sightline::bsp {
namespace {

using Q = CGAL::Exact_rational;

struct QVec {
  Q x, y, z;
};

QVec q(const glm::dvec3& v) { return {Q(v.x), Q(v.y), Q(v.z)}; }
QVec sub(const QVec& a, const QVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
QVec add(const QVec& a, const QVec& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
QVec scale(const QVec& a, const Q& s) { return {a.x * s, a.y * s, a.z * s}; }
Q dot(const QVec& a, const QVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
QVec cross(const QVec& a, const QVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
int sign(const Q& v) { return CGAL::sign(v); }

// The exact camera: eye, basis and the pixel-centre ray direction.
struct ExactView {
  QVec eye, right, up, forward;
  Q scale_x, scale_y, half_width, half_height, near, far;

  explicit ExactView(const raster::ViewTransform& v)
      : eye(q(v.eye)), right(q(v.right)), up(q(v.up)), forward(q(v.forward)), scale_x(v.scale_x),
        scale_y(v.scale_y), half_width(Q(v.width) / 2), half_height(Q(v.height) / 2), near(v.near), far(v.far) {}

  QVec ray_direction(int x, int y) const {
    const Q ndc_x = (Q(2 * x + 1) / 2) / half_width - 1;
    const Q ndc_y = 1 - (Q(2 * y + 1) / 2) / half_height;
    return add(forward, add(scale(right, ndc_x / scale_x), scale(up, ndc_y / scale_y)));
  }
  Q depth(const QVec& p) const { return dot(sub(p, eye), forward); }
  // Screen position in pixels (x right, y down from the top-left corner). Precondition: depth > 0.
  std::array<Q, 2> project(const QVec& p) const {
    const QVec v = sub(p, eye);
    const Q w = dot(v, forward);
    return {(dot(v, right) * scale_x / w + 1) * half_width, (1 - dot(v, up) * scale_y / w) * half_height};
  }
};

}  // namespace

int orient3d(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
  const QVec qa = q(a);
  return sign(dot(cross(sub(q(b), qa), sub(q(c), qa)), sub(q(d), qa)));
}

int orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
  return sign((Q(bx) - Q(ax)) * (Q(cy) - Q(ay)) - (Q(by) - Q(ay)) * (Q(cx) - Q(ax)));
}

bool pixel_centre_near_segment(const raster::ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, double tolerance_px) {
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
  const Q px = Q(2 * x + 1) / 2, py = Q(2 * y + 1) / 2;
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

RayCoverage pixel_ray_coverage(const raster::ViewTransform& view, int x, int y, const glm::dvec3& a,
                               const glm::dvec3& b, const glm::dvec3& c) {
  const ExactView v(view);
  const QVec d = v.ray_direction(x, y);
  const QVec qa = q(a), qb = q(b), qc = q(c);
  const QVec ea = sub(qa, v.eye), eb = sub(qb, v.eye), ec = sub(qc, v.eye);
  // Which side of each edge's plane through the eye the ray passes.
  const int s0 = sign(dot(cross(ea, eb), d)), s1 = sign(dot(cross(eb, ec), d)), s2 = sign(dot(cross(ec, ea), d));
  const bool all_nonnegative = s0 >= 0 && s1 >= 0 && s2 >= 0, all_nonpositive = s0 <= 0 && s1 <= 0 && s2 <= 0;
  if (!all_nonnegative && !all_nonpositive) return RayCoverage::Outside;
  const QVec normal = cross(sub(qb, qa), sub(qc, qa));
  const Q denominator = dot(normal, d);
  if (denominator == 0) return RayCoverage::Outside;  // degenerate triangle, or the ray lies in its plane
  // Depth of the hit: t * (d . forward) with t = n . (a - eye) / n . d.
  const Q depth = dot(normal, ea) / denominator * dot(d, v.forward);
  if (depth < v.near || depth > v.far) return RayCoverage::Outside;
  const bool touching = s0 == 0 || s1 == 0 || s2 == 0 || depth == v.near || depth == v.far;
  return touching ? RayCoverage::OnBoundary : RayCoverage::Inside;
}

}  // namespace sightline::bsp
