#include "core/memory_budget.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <sightline/error.hpp>
#include <sightline/memory.hpp>

namespace sightline {

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::uint64_t{16} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t MemoryBudget::limit() const {
  if (bytes > 0) return bytes;
  return static_cast<std::uint64_t>(0.8 * static_cast<double>(physical_memory_bytes()));
}

void MemoryBudget::require(std::uint64_t needed, const std::string& what, const std::string& subject) const {
  const std::uint64_t budget = limit();
  if (needed > budget)
    throw Error(subject, fmt::format("needs about {} MiB for {}, more than the {} MiB budget", (needed + (1u << 20) - 1) >> 20,
                                     what, budget >> 20));
}

void require_memory(std::uint64_t bytes, const std::string& what, std::uint64_t memory_budget_bytes,
                    const std::string& subject) {
  MemoryBudget{memory_budget_bytes}.require(bytes, what, subject);
}

}  // namespace sightline
