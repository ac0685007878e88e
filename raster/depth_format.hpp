// Depth-buffer formats: how a fragment's depth is stored, and so which of two nearly coplanar
// surfaces wins.
//
// The engine's own buffer (InverseW) holds float32 1/w, larger = nearer: the reversed float
// mapping with the far plane at infinity, ~1e-7 relative precision at every depth. The other
// formats model what other pipelines store, with w the linear view depth and n, f the camera's
// near and far planes:
//   Fixed16, Fixed24    round(z01 * (2^b - 1)) in b-bit unsigned integers, smaller = nearer,
//                       with z01 = f (w - n) / (w (f - n)), the standard (D3D/Vulkan) window depth;
//   Float32Standard     float32(z01), smaller = nearer;
//   Float32Reversed     float32(1 - z01) = float32(n (f - w) / (w (f - n))), larger = nearer.
// The value is computed exactly enough (double, from the exact 1/w of the sample) and then
// rounded to the format, so the experiment measures what the storage loses; the arithmetic a
// real pipeline does in float32 before storing can only lose more.
#pragma once

#include <string>
#include <vector>
#include <sightline/options.hpp>

namespace sightline::raster {

// Every format, the engine's first.
const std::vector<DepthFormat>& depth_formats();

// "inverse-w", "fixed16", "fixed24", "float32", "float32-reversed".
const char* depth_format_name(DepthFormat format);

// Throws Error(InvalidArgument, subject, ...) naming the accepted names.
DepthFormat parse_depth_format(const std::string& name, const std::string& subject = "RenderOptions::depth_format");

// Encodes and decodes one format for one camera's near and far planes. Encoded values are keys
// where larger = nearer for every format (the smaller-is-nearer formats are stored negated), so
// one comparison serves them all; every key beats the cleared buffer (kClearedKey).
class DepthEncoder {
 public:
  // Precondition: 0 < near < far (validate_camera).
  DepthEncoder(DepthFormat format, double near, double far);

  // Key of a sample with reciprocal linear depth inv_w (in [1/far, 1/near] after clipping).
  double encode(double inv_w) const;
  // Linear view depth the stored key stands for (what a depth AOV would read back).
  double decode(double key) const;

 private:
  DepthFormat format_;
  double near_, far_;
  double levels_ = 0.0;  // 2^b - 1 for the fixed formats
};

// Key of an empty pixel: every drawn sample's key is larger.
inline constexpr double kClearedKey = -1e300;

}  // namespace sightline::raster
