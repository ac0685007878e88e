#include "core/pixel_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/invariant.hpp"
#include "core/clip_half_space.hpp"

namespace sightline {
namespace {

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }
double dot(glm::dvec2 a, glm::dvec2 b) { return a.x * b.x + a.y * b.y; }
// Signed angle from a to b, in (-pi, pi].
double angle_between(glm::dvec2 a, glm::dvec2 b) { return std::atan2(cross(a, b), dot(a, b)); }

// Gauss-Legendre nodes and weights on [-1, 1], by Newton's iteration on P_n (converged to
// rounding; the rule with n points is exact for polynomials of degree 2n - 1).
template <int N>
struct GaussLegendre {
  std::array<double, N> x{}, w{};
  GaussLegendre() {
    for (int i = 0; i < N; ++i) {
      double z = std::cos(std::numbers::pi * (i + 0.75) / (N + 0.5)), dp = 0.0;
      for (int iter = 0; iter < 100; ++iter) {
        double p0 = 1.0, p1 = z;  // P_0, P_1, then the recurrence up to P_N
        for (int k = 2; k <= N; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = N * (z * p1 - p0) / (z * z - 1.0);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-17) break;
      }
      x[static_cast<std::size_t>(i)] = z;
      w[static_cast<std::size_t>(i)] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
  template <class F>
  double integrate(F&& f, double a, double b) const {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    double sum = 0.0;
    for (std::size_t i = 0; i < N; ++i) sum += w[i] * f(mid + half * x[i]);
    return sum * half;
  }
};

const GaussLegendre<8>& gauss8() {
  static const GaussLegendre<8> rule;
  return rule;
}
const GaussLegendre<16>& gauss16() {
  static const GaussLegendre<16> rule;
  return rule;
}

// Adaptive Gauss-Legendre: the 16-point value where it agrees with the 8-point one to `tolerance`,
// else both halves (each with half the tolerance), down to a depth that only pathological inputs reach.
template <class F>
double integrate_adaptive(F&& f, double a, double b, double tolerance, int depth = 0) {
  const double coarse = gauss8().integrate(f, a, b), fine = gauss16().integrate(f, a, b);
  if (std::abs(fine - coarse) <= tolerance || depth >= 40) return fine;
  const double mid = 0.5 * (a + b);
  return integrate_adaptive(f, a, mid, 0.5 * tolerance, depth + 1) + integrate_adaptive(f, mid, b, 0.5 * tolerance, depth + 1);
}

// A radial profile g(r) on [0, R] and its moment F(rho) = int_0^rho g(r) r dr, unnormalised.
struct RadialProfile {
  FilterKind kind;
  double radius;
  double sigma = 0.0, tail = 0.0;  // Gaussian: s and exp(-R^2 / 2 s^2)

  double moment_at_radius() const {
    if (kind == FilterKind::Tent) return radius * radius / 6.0;
    return sigma * sigma * (1.0 - tail) - tail * radius * radius / 2.0;
  }
  // int over the angle of F(rho(theta)) for the segment p1 -> p2 (relative to the centre), wholly
  // inside the support circle.
  double inner(glm::dvec2 p1, glm::dvec2 p2) const {
    const double k = cross(p1, p2);
    const glm::dvec2 d = p2 - p1;
    const double length = std::sqrt(dot(d, d));
    if (k == 0.0 || length == 0.0) return 0.0;
    // Foot distance p and arc-length positions s1 < s2 along the segment's line.
    const glm::dvec2 u = d / length;
    const double p = std::abs(cross(u, p1)), s1 = dot(p1, u), s2 = dot(p2, u);
    const double sign = k > 0.0 ? 1.0 : -1.0;
    const double area_term = 0.5 * k;  // int rho^2 / 2 dtheta = the triangle's signed area
    if (!(p > 0.0)) return area_term;  // the line passes through the centre: only rounding made k nonzero
    if (kind == FilterKind::Tent) {
      // int rho^3 dtheta = p int sqrt(p^2 + s^2) ds (dtheta = p ds / rho^2), the sec^3 integral.
      const auto cube = [p](double s) { return 0.5 * p * (s * std::sqrt(p * p + s * s) + p * p * std::asinh(s / p)); };
      return area_term - sign * (cube(s2) - cube(s1)) / (3.0 * radius);
    }
    // Gaussian: s^2 dtheta - s^2 int exp(-rho^2 / 2 s^2) dtheta - tail * area, the middle term in
    // psi = atan(s / p), where rho = p / cos(psi).
    const double psi1 = std::atan2(s1, p), psi2 = std::atan2(s2, p);
    const double h = p * p / (2.0 * sigma * sigma);
    const auto integrand = [h](double psi) {
      const double c = std::cos(psi);
      return std::exp(-h / (c * c));
    };
    const double exp_term = integrate_adaptive(integrand, psi1, psi2, kGaussianTolerance / (sigma * sigma));
    return sigma * sigma * angle_between(p1, p2) - sign * sigma * sigma * exp_term - tail * area_term;
  }

  // int over the triangle (centre, a, b) of g, signed (a, b relative to the centre).
  double edge(glm::dvec2 a, glm::dvec2 b) const {
    if (cross(a, b) == 0.0) return 0.0;
    // Where the segment a + t (b - a) crosses the circle |.| = R: inside for t in (t1, t2).
    const glm::dvec2 d = b - a;
    const double qa = dot(d, d), qb = dot(a, d), qc = dot(a, a) - radius * radius;
    const double disc = qb * qb - qa * qc;
    if (!(disc > 0.0)) return moment_at_radius() * angle_between(a, b);
    const double root = std::sqrt(disc);
    const double t1 = std::clamp((-qb - root) / qa, 0.0, 1.0), t2 = std::clamp((-qb + root) / qa, 0.0, 1.0);
    const glm::dvec2 p1 = a + t1 * d, p2 = a + t2 * d;
    double sum = inner(p1, p2);
    if (t1 > 0.0) sum += moment_at_radius() * angle_between(a, p1);
    if (t2 < 1.0) sum += moment_at_radius() * angle_between(p2, b);
    return sum;
  }
};

double normalisation(const RadialProfile& g) {
  if (g.kind == FilterKind::Tent) return 3.0 / (std::numbers::pi * g.radius * g.radius);
  return 1.0 / (2.0 * std::numbers::pi * g.moment_at_radius());
}

RadialProfile profile_of(const PixelFilter& filter) {
  RadialProfile g{filter.kind, filter.radius};
  if (filter.kind == FilterKind::Gaussian) {
    g.sigma = filter.radius / 3.0;
    g.tail = std::exp(-filter.radius * filter.radius / (2.0 * g.sigma * g.sigma));
  }
  return g;
}

double box_integral(glm::dvec2 centre, const glm::dvec2* p, std::size_t n) {
  // Clip to the four sides of the pixel square, then take the area.
  std::array<glm::dvec2, 64> a{}, b{};
  SL_CHECK(n + 4 <= a.size());
  std::copy(p, p + n, a.begin());
  const auto lerp = [](const glm::dvec2& u, const glm::dvec2& v, double t) { return u + t * (v - u); };
  const double lo_x = centre.x - 0.5, hi_x = centre.x + 0.5, lo_y = centre.y - 0.5, hi_y = centre.y + 0.5;
  n = clip_to_half_space(a.data(), n, b.data(), [&](const glm::dvec2& v) { return v.x - lo_x; }, lerp);
  n = clip_to_half_space(b.data(), n, a.data(), [&](const glm::dvec2& v) { return hi_x - v.x; }, lerp);
  n = clip_to_half_space(a.data(), n, b.data(), [&](const glm::dvec2& v) { return v.y - lo_y; }, lerp);
  n = clip_to_half_space(b.data(), n, a.data(), [&](const glm::dvec2& v) { return hi_y - v.y; }, lerp);
  return polygon_area(a.data(), n);
}

}  // namespace

PixelFilter default_filter(FilterKind kind) {
  switch (kind) {
    case FilterKind::Box: return {kind, 0.5};
    case FilterKind::Tent: return {kind, 1.0};
    case FilterKind::Gaussian: return {kind, 1.5};
  }
  return {};
}

FilterKind parse_filter_kind(const std::string& name, const std::string& subject) {
  if (name == "box") return FilterKind::Box;
  if (name == "tent") return FilterKind::Tent;
  if (name == "gaussian") return FilterKind::Gaussian;
  throw Error(ErrorKind::InvalidArgument, subject, fmt::format("unknown filter '{}' (box, tent, gaussian)", name));
}

const char* filter_name(FilterKind kind) {
  switch (kind) {
    case FilterKind::Box: return "box";
    case FilterKind::Tent: return "tent";
    case FilterKind::Gaussian: return "gaussian";
  }
  return "?";
}

void validate_filter(const PixelFilter& filter) {
  if (filter.kind == FilterKind::Box && filter.radius != 0.5)
    throw Error(ErrorKind::InvalidArgument, "PixelFilter::radius",
                fmt::format("the box filter is the pixel square (radius 0.5), got {}", filter.radius));
  if (!(filter.radius >= 0.5 && filter.radius <= 8.0))
    throw Error(ErrorKind::InvalidArgument, "PixelFilter::radius",
                fmt::format("must be in [0.5, 8] pixels, got {}", filter.radius));
}

double filter_value(const PixelFilter& filter, double dx, double dy) {
  if (filter.kind == FilterKind::Box) return (dx >= -0.5 && dx < 0.5 && dy >= -0.5 && dy < 0.5) ? 1.0 : 0.0;
  const RadialProfile g = profile_of(filter);
  const double r = std::sqrt(dx * dx + dy * dy);
  if (!(r < g.radius)) return 0.0;
  const double value = g.kind == FilterKind::Tent ? 1.0 - r / g.radius : std::exp(-r * r / (2.0 * g.sigma * g.sigma)) - g.tail;
  return value * normalisation(g);
}

double filter_integral(const PixelFilter& filter, glm::dvec2 centre, const glm::dvec2* p, std::size_t n) {
  if (n < 3) return 0.0;
  if (filter.kind == FilterKind::Box) return box_integral(centre, p, n);
  // Sum over the edges of the signed integrals over the triangles (centre, edge): the fan from
  // any point covers the polygon with signs that cancel outside it.
  const RadialProfile g = profile_of(filter);
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) sum += g.edge(p[i] - centre, p[(i + 1) % n] - centre);
  return sum * normalisation(g);
}

double filter_transfer(const PixelFilter& filter, double fx, double fy) {
  if (filter.kind == FilterKind::Box) {
    const auto sinc = [](double u) { return u == 0.0 ? 1.0 : std::sin(std::numbers::pi * u) / (std::numbers::pi * u); };
    return sinc(fx) * sinc(fy);
  }
  const RadialProfile g = profile_of(filter);
  const double rho = std::sqrt(fx * fx + fy * fy);
  const auto integrand = [&](double r) {
    const double value = g.kind == FilterKind::Tent ? 1.0 - r / g.radius : std::exp(-r * r / (2.0 * g.sigma * g.sigma)) - g.tail;
    return value * std::cyl_bessel_j(0.0, 2.0 * std::numbers::pi * rho * r) * r;
  };
  constexpr int kPanels = 16;
  double sum = 0.0;
  for (int i = 0; i < kPanels; ++i) sum += gauss16().integrate(integrand, g.radius * i / kPanels, g.radius * (i + 1) / kPanels);
  return 2.0 * std::numbers::pi * sum * normalisation(g);
}

double polygon_area(const glm::dvec2* p, std::size_t n) {
  // Relative to the first vertex: far from the origin the products of absolute coordinates
  // would round away the area of a small piece.
  double twice = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) twice += cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * twice;
}

}  // namespace sightline
