#include "app/heap_warm_up.hpp"

#include <algorithm>
#include <cstdlib>
#include <malloc.h>

#include "core/large_buffer.hpp"

namespace sightline::app {

HeapSpan grow_heap_for_loading(const std::filesystem::path& scene, std::uint64_t memory_budget_bytes) {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
  std::error_code error;
  const std::uint64_t file_bytes = std::filesystem::is_regular_file(scene, error) ? std::filesystem::file_size(scene, error) : 0;
  const std::uint64_t bytes = std::min<std::uint64_t>(error ? 0 : 24 * file_bytes, std::uint64_t{256} << 20);
  if (bytes < kLargeBufferBytes || (memory_budget_bytes && bytes * 4 > memory_budget_bytes)) return {};
  void* data = std::malloc(bytes);
  if (!data) return {};
  advise_huge_pages(data, bytes);
  std::free(data);  // kept at the heap's top: what the loader allocates next
  return {data, bytes};
}

std::future<void> warm_heap_for_loading(const std::filesystem::path& scene, std::uint64_t memory_budget_bytes) {
  const HeapSpan span = grow_heap_for_loading(scene, memory_budget_bytes);
  if (!span.data) return {};
  return std::async(std::launch::async, [span] { prefault_pages_here(span.data, span.bytes); });
}

}  // namespace sightline::app
