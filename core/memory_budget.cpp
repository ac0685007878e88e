#include "core/memory_budget.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <sightline/error.hpp>
#include <sightline/memory.hpp>

namespace sightline {
namespace {

std::uint64_t mib_up(std::uint64_t bytes) { return (bytes + (std::uint64_t{1} << 20) - 1) >> 20; }

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::uint64_t{16} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t resolve_memory_budget(std::uint64_t requested_bytes) {
  if (requested_bytes > 0) return requested_bytes;
  return static_cast<std::uint64_t>(0.8 * static_cast<double>(physical_memory_bytes()));
}

void MemoryLedger::raise_peak(std::uint64_t total) {
  std::uint64_t peak = peak_.load();
  while (total > peak && !peak_.compare_exchange_weak(peak, total)) {
  }
}

void MemoryLedger::reserve(std::uint64_t bytes, const std::string& what, const std::string& subject) {
  std::uint64_t used = used_.load();
  for (;;) {
    if (bytes > limit_ || used > limit_ - bytes) {
      const std::string already = used > 0 ? fmt::format(" ({} MiB already counted)", mib_up(used)) : std::string{};
      throw Error(subject, fmt::format("needs about {} MiB for {}, more than the {} MiB budget{}", mib_up(bytes), what,
                                       limit_ >> 20, already));
    }
    if (used_.compare_exchange_weak(used, used + bytes)) break;
  }
  raise_peak(used + bytes);
}

bool MemoryLedger::try_add(std::int64_t bytes) {
  std::uint64_t used = used_.load();
  for (;;) {
    std::uint64_t next = 0;
    if (bytes >= 0) {
      const auto b = static_cast<std::uint64_t>(bytes);
      if (b > limit_ || used > limit_ - b) return false;
      next = used + b;
    } else {
      const auto b = static_cast<std::uint64_t>(-bytes);
      next = used > b ? used - b : 0;
    }
    if (used_.compare_exchange_weak(used, next)) {
      raise_peak(next);
      return true;
    }
  }
}

std::uint64_t frame_bytes(int width, int height, bool color) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  return pixels * ((color ? sizeof(glm::vec3) : 0) + sizeof(float) + sizeof(std::uint32_t));
}

void require_memory(std::uint64_t bytes, const std::string& what, std::uint64_t memory_budget_bytes,
                    const std::string& subject) {
  MemoryLedger(memory_budget_bytes).reserve(bytes, what, subject);
}

}  // namespace sightline
