// The z-buffer for cameras with lens distortion: an irregular-sample z-buffer.
//
// A distorted pixel's sample is the exact undistorted ray of its centre, which meets the
// undistorted (pinhole) image plane at a point of its own, not on a grid. So the samples are
// snapped to that plane's fixed-point grid and binned into tiles of about 16 samples, and every
// triangle is set up once on the plane by the pinhole pipeline (clip, snap, top-left edge
// functions, perspective-correct 1/w) and tested at the samples of the tiles its bounds cross,
// with the pinhole z-buffer's depth test and exact ties along each pixel's own ray. Coverage is
// decided at the snapped sample; depth is interpolated at the unsnapped one. With zero
// coefficients the samples are the pixel centres and the frame equals the pinhole z-buffer's.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <sightline/camera.hpp>
#include <sightline/frame.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

#include "raster/render_zbuffer.hpp"

namespace sightline::raster {

struct DistortedSample {
  std::int32_t x = 0, y = 0;    // snapped to the plane's fixed point (|x|, |y| <= 2^29)
  std::uint32_t pixel = 0;      // index in the distorted frame
  float dx = 0.0f, dy = 0.0f;   // the unsnapped position minus the snapped one, fixed units
};

// The bounds of a bin's samples, fixed units (empty: min > max).
struct SampleBox {
  std::int32_t min_x = 1, max_x = 0, min_y = 1, max_y = 0;
};

// The samples of one lens, sorted by bin: bin b holds samples[start[b] .. start[b + 1]). They
// depend on the intrinsics, the lens, the image size and the sub-pixel bits, not on the pose, so a
// renderer keeps them from frame to frame.
struct DistortedSamples {
  Pinhole pinhole;
  Distortion distortion;
  int width = 0, height = 0, subpixel_bits = 0;
  // The plane's image: the camera's moved by whole pixels, large enough for every sample.
  int offset_x = 0, offset_y = 0, plane_width = 1, plane_height = 1;
  std::int64_t origin_x = 0, origin_y = 0;  // the plane image's top-left corner, fixed units
  int shift = 0;                            // a bin is 2^shift fixed units on a side
  int columns = 1, rows = 1;
  std::vector<std::uint32_t> start;
  std::vector<SampleBox> boxes;  // per bin
  std::vector<DistortedSample> samples;

  // True when these are the samples of `camera` at `subpixel_bits`.
  bool fit(const Camera& camera, int subpixel_bits) const;
  std::uint64_t bytes() const {
    return start.size() * sizeof(std::uint32_t) + boxes.size() * sizeof(SampleBox) + samples.size() * sizeof(DistortedSample);
  }
};

// Computes the samples. Throws Error(InvalidArgument, "camera") when the plane's image would be
// larger than kMaxImageSide on a side (a lens close to 90 degrees off axis). Precondition:
// camera.distortion and camera.pinhole set, validate_camera(camera) passed.
DistortedSamples make_distorted_samples(const Camera& camera, int subpixel_bits);

// The pinhole camera of the plane: the same pose, focal lengths and pixel-centre convention, the
// principal point moved by whole pixels.
Camera undistorted_plane_camera(const Camera& camera, const DistortedSamples& samples);

// Throws Error(InvalidArgument, ...) for options the distorted z-buffer cannot take: sub-pixel bits
// out of range, a depth format other than the engine's.
void validate_irregular_options(const ZBufferOptions& options);

// Renders a distorted camera's id and depth (linear view depth along the optical axis) and, with
// options.resolve_colors, colour, from `samples` when they fit the camera (else computed here).
// options.path, isa, clusters and occlusion do not apply; the depth format must be the engine's
// (inverse-w). Deterministic at any thread count.
Frame render_zbuffer_irregular(const Scene& scene, const Camera& camera, const ZBufferOptions& options,
                               ZBufferStats* stats = nullptr, const DistortedSamples* samples = nullptr);
// The same into `frame`, whose buffers are reused when they have the room.
void render_zbuffer_irregular(const Scene& scene, const Camera& camera, const ZBufferOptions& options, Frame& frame,
                              ZBufferStats* stats = nullptr, const DistortedSamples* samples = nullptr);

}  // namespace sightline::raster
