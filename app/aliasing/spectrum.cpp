#include "app/aliasing/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <fftw3.h>
#include <mutex>
#include <numbers>

#include "core/invariant.hpp"

namespace sightline::app {
namespace {

int signed_bin(int k, int n) { return k < n / 2 ? k : k - n; }
int bin_index(int signed_k, int n) { return signed_k >= 0 ? signed_k : signed_k + n; }

double hann(double x, double length) {
  const double s = std::sin(std::numbers::pi * x / length);
  return s * s;
}

double window_mean_square(int size) {
  double sum = 0.0;
  for (int i = 0; i < size; ++i) sum += std::pow(hann(i + 0.5, size), 2);
  return std::pow(sum / size, 2);  // separable: the 2D mean is the square of the 1D one
}

// A size x size complex DFT (sign -1 forward, +1 backward, unnormalised).
std::vector<std::complex<double>> dft(std::vector<std::complex<double>> in, int size, int sign) {
  std::vector<std::complex<double>> out(in.size());
  // FFTW's planner is not thread-safe; plans are cheap to make with FFTW_ESTIMATE.
  static std::mutex planner;
  fftw_plan plan;
  {
    std::lock_guard<std::mutex> lock(planner);
    plan = fftw_plan_dft_2d(size, size, reinterpret_cast<fftw_complex*>(in.data()), reinterpret_cast<fftw_complex*>(out.data()),
                            sign < 0 ? FFTW_FORWARD : FFTW_BACKWARD, FFTW_ESTIMATE);
  }
  fftw_execute(plan);
  {
    std::lock_guard<std::mutex> lock(planner);
    fftw_destroy_plan(plan);
  }
  return out;
}

}  // namespace

Spectrum windowed_spectrum(const std::vector<double>& image, int size) {
  SL_CHECK(image.size() == static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  std::vector<std::complex<double>> in(image.size());
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x);
      in[i] = image[i] * hann(x + 0.5, size) * hann(y + 0.5, size);
    }
  return {size, dft(std::move(in), size, -1)};
}

std::vector<double> apply_filter(const std::vector<double>& image, int size, int scale, const PixelFilter& filter) {
  SL_CHECK(image.size() == static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
  std::vector<std::complex<double>> bins = dft(std::vector<std::complex<double>>(image.begin(), image.end()), size, -1);
  // Bin k of the fine grid is k / size cycles per fine pixel = k * scale / size per output pixel.
  // Radial filters: G depends on |f| only; tabulated (linear interpolation, error ~1e-8 at this
  // step) since each value is a quadrature of Bessel functions.
  const double step = 1.0 / 2048.0, reach = std::sqrt(2.0) * scale / 2.0 + 2.0 * step;
  std::vector<double> table;
  if (filter.kind != FilterKind::Box)
    for (double rho = 0.0; rho <= reach + step; rho += step) table.push_back(filter_transfer(filter, rho, 0.0));
  const auto transfer = [&](double fx, double fy) {
    if (filter.kind == FilterKind::Box) return filter_transfer(filter, fx, fy);
    const double t = std::sqrt(fx * fx + fy * fy) / step;
    const std::size_t i = static_cast<std::size_t>(t);
    const double a = t - static_cast<double>(i);
    return table[i] * (1.0 - a) + table[i + 1] * a;
  };
  for (int ky = 0; ky < size; ++ky)
    for (int kx = 0; kx < size; ++kx)
      bins[static_cast<std::size_t>(ky) * static_cast<std::size_t>(size) + static_cast<std::size_t>(kx)] *=
          transfer(double(signed_bin(kx, size)) * scale / size, double(signed_bin(ky, size)) * scale / size);
  const std::vector<std::complex<double>> back = dft(std::move(bins), size, 1);
  std::vector<double> out(image.size());
  const double norm = double(size) * double(size);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = back[i].real() / norm;
  return out;
}

Spectrum band_limited(const Spectrum& reference, int scale, int size) {
  SL_CHECK(reference.size == scale * size && size % 2 == 0);
  // Output sample j sits at j + 0.5 pixels, reference sample i at (i + 0.5) / scale: for a
  // band-limited signal M_k = H_k / scale^2 * exp(2 pi i k delta / size), delta = 0.5 - 0.5 / scale.
  const double delta = 0.5 - 0.5 / scale;
  Spectrum out{size, std::vector<std::complex<double>>(static_cast<std::size_t>(size) * static_cast<std::size_t>(size))};
  for (int ky = 0; ky < size; ++ky)
    for (int kx = 0; kx < size; ++kx) {
      const int sx = signed_bin(kx, size), sy = signed_bin(ky, size);
      const std::complex<double> h =
          reference.bins[static_cast<std::size_t>(bin_index(sy, reference.size)) * static_cast<std::size_t>(reference.size) +
                         static_cast<std::size_t>(bin_index(sx, reference.size))];
      const double phase = 2.0 * std::numbers::pi * (sx + sy) * delta / size;
      out.bins[static_cast<std::size_t>(ky) * static_cast<std::size_t>(size) + static_cast<std::size_t>(kx)] =
          h / double(scale * scale) * std::polar(1.0, phase);
    }
  return out;
}

AliasEnergy aliased_energy(const Spectrum& method, const Spectrum& signal) {
  SL_CHECK(method.size == signal.size);
  const int n = method.size;
  double alias = 0.0, through = 0.0;
  for (int ky = 0; ky < n; ++ky)
    for (int kx = 0; kx < n; ++kx) {
      const std::size_t i = static_cast<std::size_t>(ky) * static_cast<std::size_t>(n) + static_cast<std::size_t>(kx);
      const std::complex<double> expected = signal.bins[i];
      alias += std::norm(method.bins[i] - expected);
      through += std::norm(expected);
    }
  // Parseval: sum |x|^2 = sum |X|^2 / n^2; per pixel, another / n^2.
  const double pixels = double(n) * double(n);
  return {std::sqrt(alias / (pixels * pixels) / window_mean_square(n)), 10.0 * std::log10(alias / through)};
}

std::vector<Rgba8> spectrum_image(const Spectrum& spectrum) {
  const int n = spectrum.size;
  std::vector<Rgba8> image(static_cast<std::size_t>(n) * static_cast<std::size_t>(n));
  double peak = 0.0;
  for (const auto& b : spectrum.bins) peak = std::max(peak, std::log1p(std::abs(b)));
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int kx = (x + n / 2) % n, ky = (y + n / 2) % n;  // frequency 0 in the middle
      const double m = std::log1p(std::abs(spectrum.bins[static_cast<std::size_t>(ky) * static_cast<std::size_t>(n) + static_cast<std::size_t>(kx)]));
      const auto v = static_cast<std::uint8_t>(std::lround(255.0 * (peak > 0.0 ? m / peak : 0.0)));
      image[static_cast<std::size_t>(y) * static_cast<std::size_t>(n) + static_cast<std::size_t>(x)] = {v, v, v, 255};
    }
  return image;
}

}  // namespace sightline::app
