// 2D Fourier analysis of rendered images (FFTW 3, private to spectrum.cpp) and the aliased energy
// of an anti-aliasing method.
//
// A method with pixel filter g outputs samples of g * s at the pixel centres, whose spectrum is
// the sum over k of G(f + k) S(f + k): the k = 0 term is the alias-free part, the others are the
// energy above the Nyquist frequency folded back. So the aliased energy of an output image M is
// ||M - B||^2 over the output's frequencies, with B the alias-free image: a reference rendered at
// `scale` times the resolution, convolved with g (multiplied by G in its own spectrum), then
// cropped to the output's band (and shifted by the offset between the two grids' first samples).
// Sampling noise of stochastic patterns counts as aliasing too (energy that does not belong to B).
// Both images are multiplied by the same Hann window (after filtering), so the images' borders do
// not leak into every frequency.
#pragma once

#include <complex>
#include <vector>

#include <sightline/frame.hpp>
#include "core/pixel_filter.hpp"

namespace sightline::app {

struct Spectrum {
  int size = 0;                              // size x size bins, FFTW order (frequency 0 at [0])
  std::vector<std::complex<double>> bins;
};

// Forward DFT of a size x size image (row-major) multiplied by the Hann window sin^2(pi x / L)
// in both axes (x = pixel centre, L = size * pixel width, the same window at any resolution).
Spectrum windowed_spectrum(const std::vector<double>& image, int size);

// The reference (size x size, `scale` pixels per output pixel) convolved with the filter, as a
// periodic convolution through its unwindowed spectrum (the window hides the wrap at the border).
std::vector<double> apply_filter(const std::vector<double>& image, int size, int scale, const PixelFilter& filter);

// The band-limited signal at `size`: the reference spectrum (size * scale square) cropped to the
// output band, scaled and phase-shifted to the output grid.
Spectrum band_limited(const Spectrum& reference, int scale, int size);

struct AliasEnergy {
  double alias_rms = 0.0;    // RMS of the aliased part per pixel (windowed, normalised by the window's mean square)
  double alias_to_signal_db = 0.0;  // 10 log10(||M - B||^2 / ||B||^2)
};

AliasEnergy aliased_energy(const Spectrum& method, const Spectrum& band_limited_signal);

// The log magnitude spectrum as an 8-bit grey image (n x n pixels, row-major), frequency 0 in the
// centre.
std::vector<Rgba8> spectrum_image(const Spectrum& spectrum);

}  // namespace sightline::app
