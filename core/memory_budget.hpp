// The memory budget: the one place where an allocation that grows with the input (frames, working
// buffers, bins, BVHs, BSP fragments, per-view results) is counted before it is made, so that
// impossible work is refused with a clear error instead of swapping or being killed.
//
// One MemoryLedger serves one piece of work (a render call, a build, a check): every stage
// reserves what it is about to allocate, with a name ("a 1920x1080 frame", "the z-buffer's bins
// (1.2M triangle-tile pairs)"), and the first reservation that would take the total past the
// budget throws. The peak of the total is what the work needed (RenderStats::memory_bytes).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include <sightline/frame.hpp>

namespace sightline {

// Physical memory of this machine in bytes (16 GiB when the system does not say).
std::uint64_t physical_memory_bytes();

// The budget in bytes for an option's value: 0 means the default, 80% of physical memory.
std::uint64_t resolve_memory_budget(std::uint64_t requested_bytes);

class MemoryLedger {
 public:
  explicit MemoryLedger(std::uint64_t budget_bytes = 0) : limit_(resolve_memory_budget(budget_bytes)) {}
  MemoryLedger(const MemoryLedger&) = delete;
  MemoryLedger& operator=(const MemoryLedger&) = delete;

  // Counts `bytes` for `what` before they are allocated. Throws Error(subject, "needs about N MiB
  // for <what>, more than the M MiB budget") when the total would exceed the budget (the message
  // adds what is already counted). Thread-safe.
  void reserve(std::uint64_t bytes, const std::string& what, const std::string& subject = "memory budget");

  // For allocators that must not throw (Embree's memory monitor): adds `bytes` (negative: freed)
  // and returns false, adding nothing, when that would exceed the budget.
  bool try_add(std::int64_t bytes);

  std::uint64_t used() const { return used_.load(); }
  std::uint64_t peak() const { return peak_.load(); }
  std::uint64_t limit() const { return limit_; }

 private:
  void raise_peak(std::uint64_t total);

  std::uint64_t limit_;
  std::atomic<std::uint64_t> used_{0}, peak_{0};
};

// A cleared frame (sightline/frame.hpp: make_frame) counted in the ledger first: the colour, depth
// and id buffers (the colour only when `color`).
Frame make_frame(int width, int height, MemoryLedger& ledger, bool color = true);

// Bytes of a frame's buffers.
std::uint64_t frame_bytes(int width, int height, bool color = true);

}  // namespace sightline
