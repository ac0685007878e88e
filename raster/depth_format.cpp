#include "raster/depth_format.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>

namespace sightline::raster {

const std::vector<DepthFormat>& depth_formats() {
  static const std::vector<DepthFormat> all{DepthFormat::InverseW, DepthFormat::Fixed16, DepthFormat::Fixed24,
                                            DepthFormat::Float32Standard, DepthFormat::Float32Reversed};
  return all;
}

const char* depth_format_name(DepthFormat format) {
  switch (format) {
    case DepthFormat::InverseW: return "inverse-w";
    case DepthFormat::Fixed16: return "fixed16";
    case DepthFormat::Fixed24: return "fixed24";
    case DepthFormat::Float32Standard: return "float32";
    case DepthFormat::Float32Reversed: return "float32-reversed";
  }
  return "?";
}

DepthFormat parse_depth_format(const std::string& name, const std::string& subject) {
  for (const DepthFormat f : depth_formats())
    if (name == depth_format_name(f)) return f;
  std::vector<std::string> names;
  for (const DepthFormat f : depth_formats()) names.emplace_back(depth_format_name(f));
  throw Error(ErrorKind::InvalidArgument, subject, fmt::format("unknown format '{}' ({})", name, fmt::join(names, ", ")));
}

DepthEncoder::DepthEncoder(DepthFormat format, double near, double far) : format_(format), near_(near), far_(far) {
  if (format == DepthFormat::Fixed16) levels_ = 65535.0;
  if (format == DepthFormat::Fixed24) levels_ = 16777215.0;
}

double DepthEncoder::encode(double inv_w) const {
  // Standard window depth z01 = f (w - n) / (w (f - n)): 0 at the near plane, 1 at the far one.
  const double scale = far_ / (far_ - near_);
  switch (format_) {
    case DepthFormat::InverseW: return static_cast<float>(inv_w);
    case DepthFormat::Fixed16:
    case DepthFormat::Fixed24: {
      const double z01 = std::clamp(scale * (1.0 - near_ * inv_w), 0.0, 1.0);
      return -std::nearbyint(z01 * levels_);
    }
    case DepthFormat::Float32Standard: return -static_cast<double>(static_cast<float>(scale * (1.0 - near_ * inv_w)));
    case DepthFormat::Float32Reversed:
      // 1 - z01 written so that far depths keep their digits: n (f / w - 1) / (f - n).
      return static_cast<float>(near_ * (far_ * inv_w - 1.0) / (far_ - near_));
  }
  return kClearedKey;
}

double DepthEncoder::decode(double key) const {
  const auto from_z01 = [&](double z01) { return near_ / (1.0 - z01 * (far_ - near_) / far_); };
  switch (format_) {
    case DepthFormat::InverseW: return 1.0 / key;
    case DepthFormat::Fixed16:
    case DepthFormat::Fixed24: return from_z01(-key / levels_);
    case DepthFormat::Float32Standard: return from_z01(-key);
    case DepthFormat::Float32Reversed: return far_ / (1.0 + key * (far_ - near_) / near_);
  }
  return 0.0;
}

}  // namespace sightline::raster
