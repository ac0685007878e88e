#include "raster/fixed_point.hpp"

#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline::raster {

void validate_subpixel_bits(int bits) {
  if (bits < 1 || bits > kMaxSubpixelBits)
    throw Error(ErrorKind::InvalidArgument, "RenderOptions::subpixel_bits", fmt::format("must be in 1..{}, got {}", kMaxSubpixelBits, bits));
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
  // |ndc| * fixed_per_ndc <= 7/8 * kMaxFixedCoordinate, leaving room for clipping round-off.
  const double limit = 0.875 * static_cast<double>(kMaxFixedCoordinate);
  volume.guard_x = limit / mapping.fixed_per_ndc_x;
  volume.guard_y = limit / mapping.fixed_per_ndc_y;
  return volume;
}

}  // namespace sightline::raster
