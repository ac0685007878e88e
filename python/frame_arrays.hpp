// Engine frames as numpy arrays without copies: the Frame is moved into a py::capsule that owns
// it, and depth, id and color are views whose base is that capsule. A batch of views is one
// allocation per buffer ([B, H, W]), each view's frame copied in once as it is rendered.
//
// The colour is the one place that knows the frame's colour format: Frame::color is linear RGB in
// float32 (issue 14), so `color` is float32 [H, W, 3]; another format changes only ColorChannel and
// kColorChannels below (and the stub's dtype).
#pragma once

#include <cstdint>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <sightline/frame.hpp>

namespace sightline::python {

namespace py = pybind11;

using ColorChannel = float;  // linear light
inline constexpr int kColorChannels = 3;  // R, G, B
using ColorPixel = decltype(Frame::color)::value_type;
static_assert(sizeof(ColorPixel) == kColorChannels * sizeof(ColorChannel), "the colour view must match Frame::color");

// The arrays of one frame, or of a batch ([B, H, W] and [B, H, W, C]); color is None when the
// frame was rendered without colour.
struct FrameArrays {
  py::object depth, id, color;
};

// Takes the frame: the returned views own it through their common base, a capsule named
// "sightline.Frame".
FrameArrays frame_arrays(Frame&& frame);

// The buffers of the last frame whose arrays Python freed (an empty frame when there is none), to
// render the next frame into: its pages are already faulted in. Its contents are stale.
Frame take_recycled_frame();
// Keeps `frame`'s buffers for take_recycled_frame, when none are kept yet (and they are not too large).
void offer_recycled_frame(Frame&& frame);

// Frames of one size written one by one into [B, H, W] buffers (capsule "sightline.FrameBatch").
class FrameBatchBuffers {
 public:
  // Throws Error(BudgetExceeded, "cameras", ...) when the batch would exceed the memory budget
  // (0: 80% of RAM).
  FrameBatchBuffers(std::size_t views, int width, int height, bool color, std::uint64_t memory_budget_bytes);
  // Copies view `index`'s buffers in. Thread-safe for distinct indices; no GIL needed.
  void store(std::size_t index, const Frame& frame);
  // The views; hands the buffers over to a capsule (call once, with the GIL).
  FrameArrays release();

 private:
  struct Buffers {
    std::vector<float> depth;
    std::vector<std::uint32_t> id;
    std::vector<ColorPixel> color;
  };
  std::size_t views_;
  int width_, height_;
  bool color_;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace sightline::python
