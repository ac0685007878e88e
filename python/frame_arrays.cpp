// Frames -> numpy views owned by capsules (python/frame_arrays.hpp).
#include "frame_arrays.hpp"

#include <algorithm>
#include <memory>
#include <mutex>
#include <string>

#include <sightline/memory.hpp>

#include "arrays.hpp"
#include "errors.hpp"

namespace sightline::python {
namespace {

template <class T>
py::capsule owning_capsule(std::unique_ptr<T> owned, const char* name) {
  // The destructor gets the capsule object back, and asks it for its pointer under its own name.
  T* raw = owned.release();
  try {
    return py::capsule(raw, name, [](PyObject* capsule) {
      delete static_cast<T*>(PyCapsule_GetPointer(capsule, PyCapsule_GetName(capsule)));
    });
  } catch (...) {
    delete raw;
    throw;
  }
}

// The last frame Python let go of, kept for the next render: a loop `f = renderer.render(...)`
// frees each frame after the next one is made, so one kept frame lets every frame reuse the
// buffers of the one before instead of faulting in fresh pages (which cost more than the frame:
// 1080p ids and depth 5 ms steady against 11-16 ms in fresh memory). Only frames up to
// kMostRecycledBytes are kept, so a large frame's memory goes back when Python drops it.
constexpr std::size_t kMostRecycledBytes = std::size_t{64} << 20;
std::mutex recycled_mutex;
std::unique_ptr<Frame> recycled;

std::size_t frame_capacity_bytes(const Frame& f) {
  return f.depth.capacity() * sizeof(float) + f.id.capacity() * sizeof(std::uint32_t) + f.color.capacity() * sizeof(ColorPixel);
}

void recycle(Frame* frame) {
  std::unique_ptr<Frame> owned(frame);
  if (frame_capacity_bytes(*owned) > kMostRecycledBytes) return;
  const std::lock_guard lock(recycled_mutex);
  if (!recycled) recycled = std::move(owned);
}

py::capsule frame_capsule(std::unique_ptr<Frame> owned) {
  Frame* raw = owned.release();
  try {
    return py::capsule(raw, "sightline.Frame", [](PyObject* capsule) {
      recycle(static_cast<Frame*>(PyCapsule_GetPointer(capsule, PyCapsule_GetName(capsule))));
    });
  } catch (...) {
    delete raw;
    throw;
  }
}

FrameArrays views(const float* depth, const std::uint32_t* id, const ColorPixel* color, std::vector<py::ssize_t> shape,
                  const py::capsule& owner) {
  FrameArrays out;
  out.depth = view_of(depth, shape, owner, true);
  out.id = view_of(id, shape, owner, true);
  if (color) {
    shape.push_back(kColorChannels);
    out.color = view_of(reinterpret_cast<const ColorChannel*>(color), shape, owner, true);
  } else {
    out.color = py::none();
  }
  return out;
}

}  // namespace

FrameArrays frame_arrays(Frame&& frame) {
  auto owned = std::make_unique<Frame>(std::move(frame));
  const Frame& f = *owned;
  const bool has_color = f.color.size() == f.pixel_count() && f.pixel_count() > 0;
  const py::capsule owner = frame_capsule(std::move(owned));
  return views(f.depth.data(), f.id.data(), has_color ? f.color.data() : nullptr, {f.height, f.width}, owner);
}

void offer_recycled_frame(Frame&& frame) { recycle(new Frame(std::move(frame))); }

Frame take_recycled_frame() {
  const std::lock_guard lock(recycled_mutex);
  if (!recycled) return {};
  Frame f = std::move(*recycled);
  recycled.reset();
  return f;
}

FrameBatchBuffers::FrameBatchBuffers(std::size_t views, int width, int height, bool color,
                                     std::uint64_t memory_budget_bytes)
    : views_(views), width_(width), height_(height), color_(color), buffers_(std::make_unique<Buffers>()) {
  const std::size_t n = views * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  // Refused before allocating, as the engine refuses a frame: an error, not the OOM killer.
  const std::uint64_t pixel_bytes = sizeof(float) + sizeof(std::uint32_t) + (color ? sizeof(ColorPixel) : 0);
  require_memory(n * pixel_bytes,
                 "a batch of " + std::to_string(views) + " frames of " + std::to_string(width) + "x" + std::to_string(height),
                 memory_budget_bytes, "cameras");
  buffers_->depth.resize(n);
  buffers_->id.resize(n);
  if (color) buffers_->color.resize(n);
}

void FrameBatchBuffers::store(std::size_t index, const Frame& frame) {
  const std::size_t n = frame.pixel_count();
  std::copy_n(frame.depth.data(), n, buffers_->depth.data() + index * n);
  std::copy_n(frame.id.data(), n, buffers_->id.data() + index * n);
  if (color_ && frame.color.size() == n) std::copy_n(frame.color.data(), n, buffers_->color.data() + index * n);
}

FrameArrays FrameBatchBuffers::release() {
  const Buffers& b = *buffers_;
  const py::capsule owner = owning_capsule(std::move(buffers_), "sightline.FrameBatch");
  return views(b.depth.data(), b.id.data(), color_ ? b.color.data() : nullptr,
               {static_cast<py::ssize_t>(views_), height_, width_}, owner);
}

}  // namespace sightline::python
