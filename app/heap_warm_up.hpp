// One-shot commands on virtual machines: the first touch of every fresh page is a kernel fault
// that costs more than the work written into it (core/large_buffer.hpp). A command that loads a
// mesh grows the heap once by about what loading (and a first frame) will allocate, advised onto
// huge pages, and has another core fault it in while this one reads the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <future>

namespace sightline::app {

// The heap grown for loading `scene`: a span of free heap memory for another core to fault in.
struct HeapSpan {
  void* data = nullptr;
  std::size_t bytes = 0;
};

// Keeps freed memory in the heap from now on (no trimming, no mmap: a later frame reuses what
// loading touched), then grows the heap by about 24 bytes per byte of `scene` when it is a mesh
// file of 4 MiB of growth or more (a 100k-triangle binary PLY: 1.9 MB of file, about 40 MB of mesh,
// its analysis and a frame's set-up), at most 256 MiB and a quarter of a non-zero memory budget.
// An empty span otherwise.
HeapSpan grow_heap_for_loading(const std::filesystem::path& scene, std::uint64_t memory_budget_bytes);

// grow_heap_for_loading, with the span faulted in on a thread of its own: wait() before the
// memory is needed at full speed (its pages are never written, only faulted in).
std::future<void> warm_heap_for_loading(const std::filesystem::path& scene, std::uint64_t memory_budget_bytes);

}  // namespace sightline::app
