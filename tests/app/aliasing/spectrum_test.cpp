// The aliased-energy measure: a cosine below the Nyquist frequency, point sampled, has none (the
// band-limited reference predicts it exactly, grid offsets included); one above it aliases all of
// its energy; the box average of a band-limited signal matches the filtered reference.
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

#include "app/aliasing/aliasing_scenes.hpp"
#include "app/aliasing/spectrum.hpp"
#include "bsp/build_tree.hpp"
#include "bsp/exact_coverage.hpp"

namespace sightline::app {
namespace {

// cos(2 pi (fx x + fy y) + phase) at the pixel centres of a size x size image whose pixels are
// 1 / scale output pixels wide (frequencies in cycles per output pixel).
std::vector<double> cosine(int size, int scale, double fx, double fy) {
  std::vector<double> v;
  for (int y = 0; y < size * scale; ++y)
    for (int x = 0; x < size * scale; ++x)
      v.push_back(std::cos(2.0 * std::numbers::pi * (fx * (x + 0.5) / scale + fy * (y + 0.5) / scale) + 0.3));
  return v;
}

TEST(AliasSpectrum, BandLimitedSignalHasNoAliasedEnergy) {
  const int n = 64, scale = 4;
  const Spectrum signal = band_limited(windowed_spectrum(cosine(n, scale, 3.0 / n, 5.0 / n), n * scale), scale, n);
  const AliasEnergy e = aliased_energy(windowed_spectrum(cosine(n, 1, 3.0 / n, 5.0 / n), n), signal);
  EXPECT_LT(e.alias_rms, 1e-9);
  EXPECT_LT(e.alias_to_signal_db, -150.0);
}

TEST(AliasSpectrum, CosineAboveNyquistAliasesAllItsEnergy) {
  const int n = 64, scale = 4;
  const double f = 44.0 / n;  // 0.69 cycles per pixel
  const Spectrum signal = band_limited(windowed_spectrum(cosine(n, scale, f, 0.0), n * scale), scale, n);
  const AliasEnergy e = aliased_energy(windowed_spectrum(cosine(n, 1, f, 0.0), n), signal);
  EXPECT_NEAR(e.alias_rms, std::sqrt(0.5), 0.02);  // the RMS of a unit cosine
}

TEST(AliasSpectrum, BoxFilteredCosineMatchesTheFilterTransfer) {
  // The box average of cos over a pixel is sinc(f) cos(...) exactly: no aliasing for a signal
  // below Nyquist, once G is applied.
  const int n = 64, scale = 4;
  const double f = 7.0 / n;
  const PixelFilter box = default_filter(FilterKind::Box);
  std::vector<double> averaged = cosine(n, 1, f, 0.0);
  for (double& v : averaged) v *= filter_transfer(box, f, 0.0);
  const std::vector<double> fine = cosine(n, scale, f, 0.0);
  const Spectrum filtered = band_limited(windowed_spectrum(apply_filter(fine, n * scale, scale, box), n * scale), scale, n);
  const Spectrum unfiltered = band_limited(windowed_spectrum(fine, n * scale), scale, n);
  EXPECT_LT(aliased_energy(windowed_spectrum(averaged, n), filtered).alias_rms, 1e-9);
  EXPECT_GT(aliased_energy(windowed_spectrum(averaged, n), unfiltered).alias_rms, 1e-3);  // the filter matters
}

TEST(AliasingScenes, ZonePlateAndCheckerboardAreNonEmptyAndInView) {
  const AliasingScene zone = zone_plate_scene(64, 1.0), board = checkerboard_scene(64);
  EXPECT_GT(zone.scene.triangles.size(), 1000u);
  EXPECT_GT(board.scene.triangles.size(), 1000u);
  EXPECT_NO_THROW(validate_camera(zone.camera, "zone"));
  EXPECT_NO_THROW(validate_camera(board.camera, "board"));
}

TEST(AliasingScenes, ExactCoverageOfTheZonePlateIsFiniteAndAtMostOne) {
  // 512 ring triangles meet at the centre pixel; thousands of ring edges cross the outer pixels.
  for (const int size : {32, 64}) {
    const AliasingScene zone = zone_plate_scene(size, 1.0);
    const bsp::Tree tree = bsp::build_tree(zone.scene, {});
    for (const FilterKind kind : {FilterKind::Box, FilterKind::Gaussian}) {
      const bsp::CoverageImage image = bsp::render_exact_coverage(zone.scene, tree, zone.camera, {default_filter(kind)});
      for (std::size_t i = 0; i < image.color.size(); ++i) {
        ASSERT_TRUE(std::isfinite(image.color[i].x) && std::isfinite(image.coverage[i])) << "pixel " << i << " size " << size;
        ASSERT_LE(image.coverage[i], 1.0 + 1e-9) << "pixel " << i;
        ASSERT_GE(image.coverage[i], -1e-12) << "pixel " << i;
      }
    }
  }
}

}  // namespace
}  // namespace sightline::app
