// The filters against closed forms: each integrates to one, the Gaussian over rectangles inside
// its support matches erf products, the cone over squares matches the sec^3 closed form and its
// symmetric parts, and arbitrary polygons match brute-force midpoint integration.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>
#include <vector>

#include <sightline/error.hpp>
#include "core/pixel_filter.hpp"

namespace sightline::raster {
namespace {

std::vector<glm::dvec2> rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

double integral(const PixelFilter& f, glm::dvec2 c, const std::vector<glm::dvec2>& p) {
  return filter_integral(f, c, p.data(), p.size());
}

TEST(PixelFilter, EveryFilterIntegratesToOneOverItsSupport) {
  for (const FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian})
    for (const double radius : {0.5, 1.0, 1.5, 2.5}) {
      if (kind == FilterKind::Box && radius != 0.5) continue;
      const PixelFilter f{kind, radius};
      const glm::dvec2 c{3.25, -1.5};
      EXPECT_NEAR(integral(f, c, rect(c.x - 9, c.y - 9, c.x + 9, c.y + 9)), 1.0, 1e-13) << filter_name(kind) << radius;
      // Four quadrants add up to one: the split at the centre and across the support circle.
      double sum = 0.0;
      for (int q = 0; q < 4; ++q) {
        const double sx = q & 1 ? 1.0 : -1.0, sy = q & 2 ? 1.0 : -1.0;
        sum += std::abs(integral(f, c, rect(c.x, c.y, c.x + 9 * sx, c.y + 9 * sy)));
      }
      EXPECT_NEAR(sum, 1.0, 1e-13) << filter_name(kind);
    }
}

TEST(PixelFilter, PointValuesIntegrateToOneByMidpointRule) {
  for (const PixelFilter f : {default_filter(FilterKind::Box), default_filter(FilterKind::Tent), default_filter(FilterKind::Gaussian)}) {
    const int n = 800;
    const double h = 4.0 / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) sum += filter_value(f, -2.0 + (i + 0.5) * h, -2.0 + (j + 0.5) * h) * h * h;
    EXPECT_NEAR(sum, 1.0, 1e-4) << filter_name(f.kind);
  }
}

TEST(PixelFilter, GaussianOverRectanglesInsideTheSupportMatchesErfProducts) {
  const PixelFilter f = default_filter(FilterKind::Gaussian);  // R = 1.5, s = 0.5
  const double s = 0.5, tail = std::exp(-4.5);
  const double norm = 1.0 / (2.0 * std::numbers::pi * (s * s * (1.0 - tail) - tail * 1.125));
  const auto erf_part = [s](double a, double b) {
    return s * std::sqrt(std::numbers::pi / 2.0) * (std::erf(b / (s * std::sqrt(2.0))) - std::erf(a / (s * std::sqrt(2.0))));
  };
  for (const auto& r : std::vector<std::array<double, 4>>{{-0.5, -0.5, 0.5, 0.5}, {0.1, -0.7, 0.9, 0.2}, {-1.0, -1.0, 1.0, 1.0}, {-0.3, 0.25, 0.35, 1.1}}) {
    const double expected = norm * (erf_part(r[0], r[2]) * erf_part(r[1], r[3]) - tail * (r[2] - r[0]) * (r[3] - r[1]));
    EXPECT_NEAR(integral(f, {0.0, 0.0}, rect(r[0], r[1], r[2], r[3])), expected, 1e-13);
  }
}

TEST(PixelFilter, ConeOverSquaresMatchesClosedForms) {
  // Inside the support: int over [0, h]^2 of r is h^3 (sqrt 2 + asinh 1) / 3.
  const PixelFilter f{FilterKind::Tent, 1.0};
  const double norm = 3.0 / std::numbers::pi;
  for (const double h : {0.1, 0.5, 0.7}) {
    const double expected = norm * (4 * h * h - 4.0 * h * h * h * (std::sqrt(2.0) + std::asinh(1.0)) / 3.0);
    EXPECT_NEAR(integral(f, {0.0, 0.0}, rect(-h, -h, h, h)), expected, 1e-14);
  }
  // Half the plane through the centre, at any slant, holds half the filter.
  for (const double angle : {0.0, 0.3, 1.1, 2.9}) {
    const glm::dvec2 d{std::cos(angle), std::sin(angle)}, n{-d.y, d.x};
    const std::vector<glm::dvec2> half{-5.0 * d, 5.0 * d, 5.0 * d + 5.0 * n, -5.0 * d + 5.0 * n};
    EXPECT_NEAR(integral(f, {0.0, 0.0}, half), 0.5, 1e-14);
  }
}

TEST(PixelFilter, RandomPolygonsMatchBruteForceIntegration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  for (const PixelFilter f : {default_filter(FilterKind::Box), default_filter(FilterKind::Tent), default_filter(FilterKind::Gaussian)})
    for (int t = 0; t < 6; ++t) {
      std::vector<glm::dvec2> tri{{u(rng), u(rng)}, {u(rng), u(rng)}, {u(rng), u(rng)}};
      const double exact = integral(f, {0.0, 0.0}, tri);
      // Midpoint rule over a fine grid, counting cells whose centre is inside the triangle.
      const double area = (tri[1].x - tri[0].x) * (tri[2].y - tri[0].y) - (tri[1].y - tri[0].y) * (tri[2].x - tri[0].x);
      const double sign = area > 0 ? 1.0 : -1.0;
      const int n = 1500;
      const double h = 4.0 / n;
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const glm::dvec2 p{-2.0 + (i + 0.5) * h, -2.0 + (j + 0.5) * h};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            const glm::dvec2 a = tri[static_cast<std::size_t>(k)], b = tri[static_cast<std::size_t>((k + 1) % 3)];
            inside &= sign * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) >= 0.0;
          }
          if (inside) sum += filter_value(f, p.x, p.y) * h * h;
        }
      EXPECT_NEAR(exact, sign * sum, 2e-3) << filter_name(f.kind) << " triangle " << t;
    }
}

TEST(PixelFilter, TransferIsOneAtZeroAndMatchesABruteForceFourierSum) {
  for (const PixelFilter f : {default_filter(FilterKind::Box), default_filter(FilterKind::Tent), default_filter(FilterKind::Gaussian)}) {
    EXPECT_NEAR(filter_transfer(f, 0.0, 0.0), 1.0, 1e-12) << filter_name(f.kind);
    for (const glm::dvec2 freq : {glm::dvec2{0.3, 0.0}, glm::dvec2{0.25, 0.4}, glm::dvec2{0.9, -0.2}}) {
      const int n = 1000;
      const double h = 4.0 / n;
      double sum = 0.0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const double x = -2.0 + (i + 0.5) * h, y = -2.0 + (j + 0.5) * h;
          sum += filter_value(f, x, y) * std::cos(2.0 * std::numbers::pi * (freq.x * x + freq.y * y)) * h * h;
        }
      EXPECT_NEAR(filter_transfer(f, freq.x, freq.y), sum, 2e-4) << filter_name(f.kind) << " " << freq.x << "," << freq.y;
    }
  }
}

TEST(PixelFilter, BadNamesAndRadiiAreErrors) {
  EXPECT_THROW(parse_filter_kind("mitchell"), Error);
  EXPECT_THROW(validate_filter({FilterKind::Box, 1.0}), Error);
  EXPECT_THROW(validate_filter({FilterKind::Tent, 0.1}), Error);
  EXPECT_THROW(validate_filter({FilterKind::Gaussian, std::nan("")}), Error);
  EXPECT_NO_THROW(validate_filter(default_filter(FilterKind::Gaussian)));
}

}  // namespace
}  // namespace sightline::raster
