#include "core/large_buffer.hpp"

#include <sys/mman.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <utility>

namespace sightline {
namespace {

constexpr std::uintptr_t kPage = 4096;

// The whole pages inside [data, data + bytes), as [begin, end).
std::pair<std::uintptr_t, std::uintptr_t> whole_pages(const void* data, std::size_t bytes) {
  const auto first = reinterpret_cast<std::uintptr_t>(data);
  return {(first + kPage - 1) & ~(kPage - 1), (first + bytes) & ~(kPage - 1)};
}

}  // namespace

void advise_huge_pages(const void* data, std::size_t bytes) {
  const auto [begin, end] = whole_pages(data, bytes);
  // The advice is a hint: an error (no THP in this kernel) changes nothing, so it is not reported.
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void prefault_pages(const void* data, std::size_t bytes) {
  const auto [begin, end] = whole_pages(data, bytes);
  if (end <= begin) return;
  // Chunks on huge-page boundaries, so that no huge page is faulted by two threads.
  constexpr std::uintptr_t kChunk = std::uintptr_t{2} << 20;
  const std::uintptr_t base = begin & ~(kChunk - 1);
  const std::uintptr_t chunks = (end - base + kChunk - 1) / kChunk;
  // Captured by value: clang 14 (the fuzzers' compiler) cannot capture structured bindings.
  tbb::parallel_for(tbb::blocked_range<std::uintptr_t>(0, chunks), [begin = begin, end = end, base](const tbb::blocked_range<std::uintptr_t>& r) {
    const std::uintptr_t from = std::max(begin, base + r.begin() * kChunk);
    const std::uintptr_t to = std::min(end, base + r.end() * kChunk);
    // A hint as well: where the kernel refuses, the first write faults the pages in instead.
    (void)madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
  });
}

void prefault_pages_here(const void* data, std::size_t bytes) {
  const auto [begin, end] = whole_pages(data, bytes);
  if (end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_POPULATE_WRITE);
}

}  // namespace sightline
