#include "check/stored_depth.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <sightline/error.hpp>

namespace sightline::check {
StoredDepth::StoredDepth(const FrameConvention& convention, const ViewTransform& view, const std::string& subject)
    : convention_(convention), view_(view), subject_(subject) {
  const FrameConvention& c = convention_;
  if (!(c.depth_scale > 0.0) || !std::isfinite(c.depth_scale))
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("depth scale must be positive, got {}", c.depth_scale));
  if (c.no_hit_depth && std::isnan(*c.no_hit_depth))
    throw Error(ErrorKind::InvalidArgument, subject, "the no-hit depth is NaN, which equals no stored value (NaN depths are refused)");
  if (c.depth_bits != 0 && (c.depth_bits < 8 || c.depth_bits > 32))
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("depth bits must be 0 (float) or 8..32, got {}", c.depth_bits));
  if (c.depth_kind == DepthKind::Window || c.depth_kind == DepthKind::Reversed) {
    const char* kind = depth_kind_name(c.depth_kind);
    if (!c.near || !c.far)
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("{} depth needs the near and far planes it was made with", kind));
    if (!(*c.near > 0.0) || !(*c.far > *c.near) || !std::isfinite(*c.far))
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("{} depth needs 0 < near < far (finite), got near {} and far {}", kind, *c.near, *c.far));
  } else if (c.near || c.far) {  // a caller who thinks z or distance depth needs them has misread it
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("{} depth has no clip planes: near and far go with window or reversed depth", depth_kind_name(c.depth_kind)));
  }
  plain_float_z_ = c.depth_kind == DepthKind::Z && c.depth_bits == 0 && !c.no_hit_depth;
}

double StoredDepth::transform_gain(double depth) const {
  if (convention_.depth_kind != DepthKind::Window || view_.orthographic) return 1.0;
  const double n = *convention_.near, f = *convention_.far;
  return std::max(1.0, depth * (f - n) / (n * f));
}

double StoredDepth::precision_at(double depth, int x, int y) const {
  const FrameConvention& c = convention_;
  double stored = depth / c.depth_scale;
  if (c.depth_kind == DepthKind::Distance) stored *= glm::length(view_.pixel_ray_direction(x, y));
  if (c.depth_kind == DepthKind::Window || c.depth_kind == DepthKind::Reversed) {
    const double n = *c.near, f = *c.far;
    const double window = view_.orthographic ? (depth - n) / (f - n) : f * (depth - n) / (depth * (f - n));
    stored = std::clamp(c.depth_kind == DepthKind::Reversed ? 1.0 - window : window, 0.0, 1.0);
  }
  // A value the convention reads as no hit (or a depth off the range) still had its surface tested
  // at float32's precision.
  if ((c.no_hit_depth && stored == *c.no_hit_depth) || !(stored > 0.0) || !std::isfinite(stored) ||
      (c.depth_kind == DepthKind::Window && stored == 1.0) || (c.depth_kind == DepthKind::Reversed && stored == 0.0))
    return (0x1p-22 + kRendererRelative) * depth;
  return read_any(stored, x, y).tolerance;
}

DepthReading StoredDepth::read_any(double stored, int x, int y) const {
  const FrameConvention& c = convention_;
  if (std::isnan(stored))
    throw Error(ErrorKind::InvalidArgument, subject_, fmt::format("pixel ({}, {}) has a NaN depth", x, y));
  if (c.no_hit_depth && stored == *c.no_hit_depth) return {};
  switch (c.depth_kind) {
    case DepthKind::Z:
    case DepthKind::Distance: {
      if (stored < 0.0)
        throw Error(ErrorKind::InvalidArgument, subject_, fmt::format("pixel ({}, {}) has a negative depth {}", x, y, stored));
      if (stored == 0.0 || std::isinf(stored)) return {};
      // Integer images: one stored unit (rounded or truncated); float32: a half ulp and change.
      const double unit = c.depth_bits > 0 ? c.depth_scale : 0x1p-22 * stored * c.depth_scale;
      double depth = stored * c.depth_scale, tolerance = unit;
      if (!std::isfinite(depth))  // an infinite depth would pass any comparison
        throw Error(ErrorKind::InvalidArgument, subject_,
                    fmt::format("pixel ({}, {}) has depth {} times the depth scale {}: not a finite depth", x, y, stored,
                                c.depth_scale));
      if (c.depth_kind == DepthKind::Distance) {
        const double length = glm::length(view_.pixel_ray_direction(x, y));  // forward component 1
        depth /= length;
        tolerance /= length;
      }
      return {true, depth, tolerance + kRendererRelative * depth};
    }
    case DepthKind::Window:
    case DepthKind::Reversed: {
      const bool reversed = c.depth_kind == DepthKind::Reversed;
      if (stored < 0.0 || stored > 1.0)
        throw Error(ErrorKind::InvalidArgument, subject_,
                    fmt::format("pixel ({}, {}) has {} depth {}, outside [0, 1]", x, y, depth_kind_name(c.depth_kind), stored));
      if (reversed ? stored == 0.0 : stored == 1.0) return {};
      const double n = *c.near, f = *c.far;
      const double quantum = c.depth_bits > 0 ? std::ldexp(1.0, -c.depth_bits) : 0.0;
      const double window_error = reversed ? quantum + 0x1p-21 * stored
                                           : (quantum > 0.0 ? quantum : 0x1p-23 * std::max(stored, 0x1p-10)) + 0x1p-22;
      if (view_.orthographic) {
        const double depth = reversed ? f - stored * (f - n) : n + stored * (f - n);
        return {true, depth, (f - n) * window_error + kRendererRelative * depth};
      }
      const double depth = reversed ? n * f / (n + stored * (f - n)) : n * f / (f - stored * (f - n));
      const double slope = depth * depth * (f - n) / (n * f);
      return {true, depth, slope * window_error + kRendererRelative * depth};
    }
  }
  return {};
}

}  // namespace sightline::check
