// The check's result types (sightline/checker.hpp): names and sums.
#include <sightline/checker.hpp>

#include <algorithm>
#include <cmath>

namespace sightline {

const char* pixel_class_name(PixelClass c) {
  switch (c) {
    case PixelClass::Agree: return "agree";
    case PixelClass::Edge: return "edge";
    case PixelClass::DepthTie: return "depth_tie";
    case PixelClass::Error: return "error";
    case PixelClass::Depth: return "depth";
    case PixelClass::Coverage: return "coverage";
  }
  return "?";
}

const char* depth_kind_name(DepthKind kind) {
  switch (kind) {
    case DepthKind::Z: return "z";
    case DepthKind::Distance: return "distance";
    case DepthKind::Window: return "window";
    case DepthKind::Reversed: return "reversed";
  }
  return "?";
}

std::optional<DepthKind> depth_kind_from_name(const std::string& name) {
  for (DepthKind kind : {DepthKind::Z, DepthKind::Distance, DepthKind::Window, DepthKind::Reversed})
    if (name == depth_kind_name(kind)) return kind;
  return std::nullopt;
}

const char* frame_ids_name(FrameIds ids) { return ids == FrameIds::Faces ? "face" : "triangle"; }

std::optional<FrameIds> frame_ids_from_name(const std::string& name) {
  for (FrameIds ids : {FrameIds::Triangles, FrameIds::Faces})
    if (name == frame_ids_name(ids)) return ids;
  return std::nullopt;
}

ComparisonStats& ComparisonStats::operator+=(const ComparisonStats& o) {
  pixels += o.pixels;
  covered_reference += o.covered_reference;
  agree += o.agree;
  id_mismatch += o.id_mismatch;
  hit_miss += o.hit_miss;
  depth_rel_max = std::max(depth_rel_max, o.depth_rel_max);
  depth_rel_sum_sq += o.depth_rel_sum_sq;
  depth_samples += o.depth_samples;
  return *this;
}

double ColorStats::rms_levels(int channel) const {
  return pixels ? std::sqrt(sum_sq_levels[static_cast<std::size_t>(channel)] / static_cast<double>(pixels)) : 0.0;
}

ColorStats& ColorStats::operator+=(const ColorStats& o) {
  pixels += o.pixels;
  for (std::size_t c = 0; c < 3; ++c) {
    max_levels[c] = std::max(max_levels[c], o.max_levels[c]);
    sum_sq_levels[c] += o.sum_sq_levels[c];
  }
  above_one_level += o.above_one_level;
  explained += o.explained;
  if (unexplained_x < 0) {
    unexplained_x = o.unexplained_x;
    unexplained_y = o.unexplained_y;
  }
  return *this;
}

std::uint64_t ViewCheck::error_pixels() const {
  std::uint64_t errors = 0;
  for (const MethodCheck& m : methods) errors += m.comparison.stats.all().error;
  return errors;
}

}  // namespace sightline
