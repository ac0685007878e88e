// The memory budget: the one place where an allocation that grows with the input (frames, working
// buffers, BVHs, BSP fragments) is estimated before it is made, so impossible work is refused with
// a clear error instead of swapping or being killed.
#pragma once

#include <cstdint>
#include <string>

namespace sightline {

// Physical memory of this machine in bytes (16 GiB when the system does not say).
std::uint64_t physical_memory_bytes();

// What a piece of work may allocate. A value, copied into every options struct that allocates.
struct MemoryBudget {
  std::uint64_t bytes = 0;  // 0: the default, 80% of physical memory

  // The budget in bytes, with 0 resolved to the default.
  std::uint64_t limit() const;

  // Throws Error(subject, "needs about N MiB for <what>, more than the M MiB budget") when
  // `needed` exceeds limit(). Call it before allocating.
  void require(std::uint64_t needed, const std::string& what, const std::string& subject = "memory budget") const;
};

}  // namespace sightline
