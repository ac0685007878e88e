#include "raster/fixed_point.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <sightline/error.hpp>

namespace sightline::raster {

void validate_subpixel_bits(int bits) {
  if (bits < 1 || bits > kMaxSubpixelBits)
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::subpixel_bits", fmt::format("must be in 1..{}, got {}", kMaxSubpixelBits, bits));
}

namespace {
// |ndc| * fixed_per_ndc <= 7/8 * kMaxFixedCoordinate, leaving room for clipping round-off.
constexpr double kGuardLimit = 0.875 * static_cast<double>(kMaxFixedCoordinate);
}  // namespace

void validate_fixed_point_range(int width, int height, int subpixel_bits) {
  const int side = std::max(width, height);
  // The guard band (make_clip_volume) must hold the image: side * 2^(bits - 1) <= the limit.
  if (std::ldexp(static_cast<double>(side), subpixel_bits - 1) <= kGuardLimit) return;
  int bits = subpixel_bits;
  while (bits > 1 && std::ldexp(static_cast<double>(side), bits - 1) > kGuardLimit) --bits;
  throw Error(ErrorKind::InvalidArgument, "RenderOptions::subpixel_bits",
              fmt::format("{} sub-pixel bits do not fit an image {} pixels across in the rasterizer's fixed point "
                          "(a side times 2^bits must stay within {}): use at most {} bits, or a side of at most {}",
                          subpixel_bits, side, static_cast<std::int64_t>(2 * kGuardLimit), bits,
                          static_cast<std::int64_t>(std::ldexp(kGuardLimit, 1 - subpixel_bits))));
}

void validate_orthographic_magnification(const Camera& camera, const Bounds& scene_bounds) {
  if (!camera.orthographic || scene_bounds.empty()) return;
  const double reach = glm::length(camera.eye - scene_bounds.center()) + 0.5 * glm::length(scene_bounds.extent());
  const int side = std::max(camera.width, camera.height);
  const double half_extent = 0.5 * camera.orthographic->pixel_size * std::min(camera.width, camera.height);
  if (reach / half_extent * side <= 0x1p40) return;
  throw Error(ErrorKind::InvalidArgument, "camera",
              fmt::format("an orthographic image {:.3g} scene units across sees a scene reaching {:.3g} from its eye: "
                          "the rasterizers cannot place its vertices to a pixel (reach / half extent x side must stay "
                          "within 2^40); use a pixel_size of at least {:.3g}, or the ray caster",
                          2.0 * half_extent, reach, camera.orthographic->pixel_size * (reach / half_extent * side) / 0x1p40));
}

ScreenMapping make_screen_mapping(int width, int height, int subpixel_bits) {
  ScreenMapping m;
  m.width = width;
  m.height = height;
  m.subpixel_bits = subpixel_bits;
  m.fixed_per_ndc_x = std::ldexp(static_cast<double>(width), subpixel_bits - 1);
  m.fixed_per_ndc_y = std::ldexp(static_cast<double>(height), subpixel_bits - 1);
  return m;
}

ClipVolume make_clip_volume(const ViewTransform& view, const ScreenMapping& mapping) {
  ClipVolume volume;
  volume.near = view.near;
  volume.far = view.far;
  volume.orthographic = view.orthographic;
  volume.guard_x = kGuardLimit / mapping.fixed_per_ndc_x;
  volume.guard_y = kGuardLimit / mapping.fixed_per_ndc_y;
  return volume;
}

}  // namespace sightline::raster
