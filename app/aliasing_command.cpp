// sightline aliasing [--out DIR] [--size N] [--scale S] [--edge-frequency F]: the frequency-domain
// view of aliasing. A zone plate and a rotated checkerboard in perspective are rendered with each
// anti-aliasing method; each image is written beside its 2D Fourier magnitude spectrum, and the
// energy each method lets alias back from above the Nyquist frequency is measured against a
// reference rendered at S times the resolution (app/aliasing/spectrum.hpp explains the measure).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <memory>

#include <sightline/renderer.hpp>

#include "app/aliasing/aliasing_scenes.hpp"
#include "app/aliasing/spectrum.hpp"
#include "app/antialias.hpp"
#include "app/commands.hpp"
#include "app/number_checks.hpp"
#include "app/output_file.hpp"
#include "app/render_flags.hpp"
#include <sightline/error.hpp>
#include "app/usage_error.hpp"
#include "core/clock.hpp"
#include "core/composite.hpp"
#include "core/memory_budget.hpp"
#include "core/output_file.hpp"
#include "core/reconstruction.hpp"
#include "raster/image_io.hpp"
#include "raster/render_zbuffer.hpp"

namespace sightline::app {
namespace {

namespace fs = std::filesystem;

struct AliasingArgs {
  std::string out = "out/aliasing";
  int size = 256;
  int scale = 8;
  double edge_frequency = 1.0;
  int samples = 16;
};

struct AliasingMethod {
  std::string aa;           // "none", "exact" or a sampling name
  FilterKind filter;
};

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

std::vector<double> luminance_of(const LinearImage& image) {
  std::vector<double> y(image.color.size());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = luminance(image.color[i]);
  return y;
}

// The reference: the z-buffer at scale x the resolution (the same view), one sample per fine pixel.
std::vector<double> reference_luminance(const Scene& scene, const Camera& camera, int scale) {
  Camera fine = camera;
  fine.width *= scale;
  fine.height *= scale;
  RenderOptions options;
  options.color = false;
  const Frame frame = Renderer(scene).render(fine, Method::ZBuffer, options).frame;
  const std::vector<glm::dvec3> shades = primitive_shades(scene, camera);
  const double background = luminance(glm::dvec3(background_linear()));
  std::vector<double> y(frame.pixel_count());
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = frame.id[i] == kNoHit ? background : luminance(shades[frame.id[i]]);
  return y;
}

// The image (sRGB) and its spectrum side by side.
void write_side_by_side(const LinearImage& image, const Spectrum& spectrum, const fs::path& png) {
  const std::vector<Rgba8> right = spectrum_image(spectrum);
  const auto w = static_cast<std::size_t>(image.width);
  std::vector<Rgba8> both(2 * w * static_cast<std::size_t>(image.height));
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height); ++y)
    for (std::size_t x = 0; x < w; ++x) {
      both[y * 2 * w + x] = encode_srgb8(glm::vec3(image.color[y * w + x]));
      both[y * 2 * w + w + x] = right[y * w + x];  // the spectrum is as wide as the image is high: square
    }
  raster::write_rgba8_image(2 * image.width, image.height, both, png);
}

void run_aliasing(const AliasingArgs& args) {
  if (args.size % 2 != 0) throw UsageError("--size must be even");
  const int fine_side = args.size * args.scale;
  if (fine_side > kMaxImageSide)
    throw UsageError(fmt::format("--size x --scale: the reference would be {}x{}, more than {} on a side", fine_side, fine_side,
                                 kMaxImageSide));
  // The reference's frame and luminance, and the spectrum of each filtered copy: about 64 bytes a
  // reference pixel at once, said before the render rather than as an allocation failure.
  MemoryLedger ledger(memory_budget_bytes(0.0));
  ledger.reserve(static_cast<std::uint64_t>(fine_side) * static_cast<std::uint64_t>(fine_side) * 64,
                 fmt::format("the {}x{} reference and its spectra", fine_side, fine_side), "aliasing");
  const int side = static_cast<int>(std::lround(std::sqrt(args.samples)));
  if (side * side != args.samples)  // the grid pattern's, checked here so the message names this flag
    throw UsageError(fmt::format("--samples: the grid pattern needs a square sample count, got {}", args.samples));
  create_output_directory(args.out);
  const std::string n = std::to_string(args.samples);
  const std::vector<AliasingMethod> methods{
      {"none", FilterKind::Box},          {"grid:" + n, FilterKind::Box},
      {"jitter:" + n, FilterKind::Box},   {"random:" + n, FilterKind::Box},
      {"halton:" + n, FilterKind::Box},   {"jitter:" + n, FilterKind::Gaussian},
      {"exact", FilterKind::Box},         {"exact", FilterKind::Tent},
      {"exact", FilterKind::Gaussian}};
  std::string csv = "scene,method,filter,frame_ms,alias_rms,alias_to_signal_db\n";
  std::string md = fmt::format("## Aliasing in the frequency domain ({}x{}, reference at {}x, zone plate at {} cycles/pixel "
                               "at the image sides)\n\nAliased energy: ||M - B||^2 with B the alias-free image: the reference convolved with "
                               "the method's filter and cropped to the output band (app/aliasing/spectrum.hpp); luminance, Hann-windowed.\n\n"
                               "| scene | method | filter | frame ms | alias RMS | alias / signal (dB) |\n|---|---|---|---:|---:|---:|\n",
                               args.size, args.size, args.scale, args.edge_frequency);
  std::vector<AliasingScene> scenes;
  scenes.push_back(zone_plate_scene(args.size, args.edge_frequency));
  scenes.push_back(checkerboard_scene(args.size));
  for (const AliasingScene& test : scenes) {
    const int fine = args.size * args.scale;
    const std::vector<double> reference = reference_luminance(test.scene, test.camera, args.scale);
    // The alias-free image of each filter (point sampling: the reference itself).
    std::map<std::string, Spectrum> signals;
    signals["point"] = band_limited(windowed_spectrum(reference, fine), args.scale, args.size);
    for (const FilterKind kind : {FilterKind::Box, FilterKind::Tent, FilterKind::Gaussian})
      signals[filter_name(kind)] = band_limited(
          windowed_spectrum(apply_filter(reference, fine, args.scale, default_filter(kind)), fine), args.scale, args.size);
    const Renderer renderer(test.scene);
    renderer.prepare(Method::Bsp);  // exact coverage's tree, built before the timed frames
    for (const AliasingMethod& m : methods) {
      AntiAliasing aa = parse_aa_method(m.aa);
      aa.filter = default_filter(m.filter);
      const auto start = StageClock::now();
      const LinearImage image = renderer.antialias(test.camera, aa).image;
      const double ms = elapsed_ms(start);
      for (std::size_t i = 0; i < image.color.size(); ++i)
        if (!std::isfinite(image.color[i].x + image.color[i].y + image.color[i].z))
          throw InternalError(
              fmt::format("{}: {} with the {} filter left pixel {} non-finite", test.name, m.aa, filter_name(m.filter), i));
      const Spectrum spectrum = windowed_spectrum(luminance_of(image), args.size);
      // One sample at the pixel centre is a point sample: no filter (G = 1).
      const std::string label = m.aa;
      const std::string filter_label = m.aa == "none" ? "point" : filter_name(m.filter);
      const AliasEnergy e = aliased_energy(spectrum, signals.at(filter_label));
      std::string file = fmt::format("{}_{}_{}.png", test.name, label, filter_label);
      std::replace(file.begin(), file.end(), ':', '_');
      write_side_by_side(image, spectrum, fs::path(args.out) / file);
      csv += fmt::format("{},{},{},{:.3f},{:.6e},{:.3f}\n", test.name, label, filter_label, ms, e.alias_rms, e.alias_to_signal_db);
      md += fmt::format("| {} | {} | {} | {:.1f} | {:.4e} | {:.2f} |\n", test.name, label, filter_label, ms, e.alias_rms,
                        e.alias_to_signal_db);
    }
  }
  md += "\nImages: <scene>_<method>_<filter>.png, the image on the left and its log-magnitude spectrum (frequency 0 in the "
        "middle) on the right.\n";
  write_text_file(fs::path(args.out) / "aliasing.csv", csv);
  write_text_file(fs::path(args.out) / "aliasing.md", md);
  fmt::print("{}", md);
}

}  // namespace

void add_aliasing_command(CLI::App& root, CommandContext& /*context*/) {
  auto args = std::make_shared<AliasingArgs>();
  CLI::App* cmd = root.add_subcommand("aliasing", "Zone plate and checkerboard with every AA method: images, spectra, aliased energy");
  cmd->add_option("--out", args->out, "Output folder")->capture_default_str();
  cmd->add_option("--size", args->size, "Image side in pixels (even)")->check(CLI::Range(16, 2048))->capture_default_str();
  cmd->add_option("--scale", args->scale, "Resolution factor of the reference")->check(CLI::Range(2, 16))->capture_default_str();
  cmd->add_option("--edge-frequency", args->edge_frequency, "Zone plate frequency at the image sides, cycles per pixel")
      ->check(finite_in(0.05, 4.0))
      ->capture_default_str();
  cmd->add_option("--samples", args->samples, "Samples per pixel of the supersampling methods (a square)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  cmd->callback([args] { run_aliasing(*args); });
}

}  // namespace sightline::app
