// Reconstruction / pre-filters shared by area sampling (exact coverage) and supersampling, so that
// supersampling with a filter converges to the exact area-sampled image with the same filter.
//
// Every filter is normalised to integrate to one over the plane, centred on a pixel centre, in
// pixel units:
// - Box: the pixel square, half-width 0.5 (unweighted area sampling).
// - Tent: the radial cone 1 - r / R for r < R (default R = 1), the 2D "tent".
// - Gaussian: exp(-r^2 / 2 s^2) - exp(-R^2 / 2 s^2) for r < R, with s = R / 3 (default R = 1.5,
//   s = 0.5); the value at the radius is subtracted so the filter is continuous (as pbrt does).
//
// filter_integral integrates a filter over a polygon: exact for the box (clip, then area), closed
// form for the cone (per edge: the triangle spanned with the centre, split where the edge crosses
// the support circle, with sec^3 integrated exactly), and for the Gaussian the same split with the
// one non-elementary term (an Owen's T integral) by adaptive Gauss-Legendre quadrature in the
// angle: 8 against 16 points per interval, bisected until they agree to kGaussianTolerance
// (absolute, per edge), so the error of a polygon's integral stays below vertices * 1e-14 (the
// tests check it against erf products to 1e-12).
#pragma once

#include <cstddef>
#include <glm/vec2.hpp>
#include <string>
#include <sightline/options.hpp>

namespace sightline {

inline constexpr double kGaussianTolerance = 1e-14;

// The filter of a kind with its default radius (Box 0.5, Tent 1, Gaussian 1.5).
PixelFilter default_filter(FilterKind kind);

// "box" | "tent" | "gaussian" (throws Error(InvalidArgument, subject, ...) otherwise).
FilterKind parse_filter_kind(const std::string& name, const std::string& subject = "PixelFilter::kind");
const char* filter_name(FilterKind kind);

// Throws Error(InvalidArgument, "PixelFilter::radius", ...) unless the radius is finite and in
// [0.5, 8] (box: exactly 0.5).
void validate_filter(const PixelFilter& filter);

// The normalised filter at offset (dx, dy) from the pixel centre. The box is half-open,
// [-0.5, 0.5)^2, so every sample position lies in exactly one pixel's box.
double filter_value(const PixelFilter& filter, double dx, double dy);

// Integral of the normalised filter, centred at `centre`, over the polygon p[0..n) (any
// orientation: the result has the sign of the polygon's signed area, positive for
// counter-clockwise in a y-up frame; convex for the box, any simple polygon for the others).
double filter_integral(const PixelFilter& filter, glm::dvec2 centre, const glm::dvec2* p, std::size_t n);

// The filter's Fourier transform at frequency (fx, fy) in cycles per pixel (real: every filter is
// even). Box: sinc(fx) sinc(fy); tent and Gaussian: the Hankel transform 2 pi int g(r) J0(2 pi rho r) r dr
// by composite 16-point Gauss-Legendre quadrature (16 panels over [0, R]). 1 at frequency 0.
double filter_transfer(const PixelFilter& filter, double fx, double fy);

// Signed area of the polygon (shoelace).
double polygon_area(const glm::dvec2* p, std::size_t n);

}  // namespace sightline
