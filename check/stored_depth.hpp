// A frame's stored depth values (sightline/frame_check.hpp's DepthKinds) as linear view depth, each
// with its precision: the half-width of the depths the stored value can stand for.
//
// Precision, with q the format's quantum in stored units (one unit for integer images and fixed-point
// window depth, 0 for float32) and 2^-20 z the float32 arithmetic of the renderer that wrote it:
//   z, distance: (q scale + 2^-22 z) + 2^-20 z    (distance divided by the pixel ray's length)
//   window:      z^2 (f - n) / (n f) (2^-bits or 2^-23 max(w, 2^-10), + 2^-22) + 2^-20 z
//   reversed:    z^2 (f - n) / (n f) (2^-bits + 2^-21 w_r) + 2^-20 z
// (window = f (z - n) / (z (f - n)), so dz/dw = z^2 (f - n) / (n f); reversed = 1 - window.)
// An orthographic view's window depth is affine, (z - n) / (f - n) as glOrtho's, so dz/dw = f - n
// takes the place of z^2 (f - n) / (n f) in both.
#pragma once

#include <limits>
#include <string>

#include <sightline/frame_check.hpp>

#include "core/view_transform.hpp"

namespace sightline::check {

struct DepthReading {
  bool hit = false;
  double depth = 0.0;      // linear view depth
  double tolerance = 0.0;  // its precision
};

class StoredDepth {
 public:
  // Throws Error(InvalidArgument, subject, ...) for window or reversed depth without a valid near
  // and far, a non-positive or non-finite depth_scale, or depth_bits outside {0, 8..32}.
  StoredDepth(const FrameConvention& convention, const ViewTransform& view, const std::string& subject);

  // The stored value at pixel (x, y). Throws Error(InvalidArgument, subject, ...) naming the pixel for
  // a NaN, a negative value, or a window value beyond [0, 1].
  DepthReading read(double stored, int x, int y) const {
    // Float linear z, the common frame, inline: every pixel of a frame is read once.
    if (plain_float_z_ && stored > 0.0 && stored < kInfinity) {
      const double depth = stored * convention_.depth_scale;
      if (depth < kInfinity) return {true, depth, 0x1p-22 * depth + kRendererRelative * depth};  // else read_any says why
    }
    return read_any(stored, x, y);
  }

  // The precision of a hit at linear depth `depth` on pixel (x, y) stored in this kind: how far apart
  // two surfaces there can be and still be one value to a depth test at this precision. For frames
  // without depth too, their convention naming the buffer the renderer tested depth with.
  double precision_at(double depth, int x, int y) const;

  // Whether `stored` is plain float linear z (a hit, read inline by `read`).
  bool plain_float_z(double stored) const { return plain_float_z_ && stored > 0.0 && stored < kInfinity; }
  // Whether `stored` is plain float linear z's no hit (+inf or 0).
  bool plain_no_hit(double stored) const { return plain_float_z_ && (stored == kInfinity || stored == 0.0); }

  // How much an error in a renderer's clip-space z (relative to w) grows on its way to this kind's
  // depth at linear depth `depth`: z (f - n) / (n f) for a pinhole's window depth, whose stored
  // value is f (z - n) / (z (f - n)); 1 for the others (an orthographic window depth is affine).
  double transform_gain(double depth) const;

 private:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  static constexpr double kRendererRelative = 0x1p-20;  // the float32 arithmetic that made a depth
  DepthReading read_any(double stored, int x, int y) const;

  FrameConvention convention_;
  bool plain_float_z_ = false;  // Z, float, no no-hit value but 0 and inf
  const ViewTransform& view_;
  std::string subject_;
};

}  // namespace sightline::check
