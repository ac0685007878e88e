#include "core/memory_budget.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <mutex>
#include <unistd.h>

#include <sightline/error.hpp>
#include <sightline/memory.hpp>

namespace sightline {
namespace {

constexpr double kDefaultShare = 0.8;  // of the memory available to the process
constexpr auto kDefaultBudgetFreshFor = std::chrono::milliseconds(100);

std::uint64_t mib_up(std::uint64_t bytes) { return (bytes + (std::uint64_t{1} << 20) - 1) >> 20; }

// A size in messages: whole MiB (rounded up for a need, down for a limit) from 1 MiB on, below
// that KiB or bytes (a budget of 1 byte read "0 MiB", a need of 1 kB "1 MiB").
std::string size_text(std::uint64_t bytes, bool round_up) {
  if (bytes >= (std::uint64_t{1} << 20)) return fmt::format("{} MiB", round_up ? mib_up(bytes) : bytes >> 20);
  if (bytes >= 1024) return fmt::format("{} KiB", round_up ? (bytes + 1023) >> 10 : bytes >> 10);
  return fmt::format("{} byte{}", bytes, bytes == 1 ? "" : "s");
}

std::uint64_t add_saturating(std::uint64_t a, std::uint64_t b) { return a > ~std::uint64_t{0} - b ? ~std::uint64_t{0} : a + b; }

// The pool every default ledger draws on: what they have counted together, and the default budget
// as last measured. Never destroyed, so that a ledger outliving static destruction still finds it.
class DefaultPool {
 public:
  std::atomic<std::uint64_t> counted{0};

  std::uint64_t budget() {
    // Another thread measuring (or, in a forked child, a lock its parent's thread held) is not
    // waited for: this call measures for itself.
    const std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return measure(counted.load());
    const auto now = std::chrono::steady_clock::now();
    const ::pid_t pid = ::getpid();  // a forked child may sit in another cgroup: measure again
    if (!measured_ || pid != measured_by_ || now - measured_at_ >= kDefaultBudgetFreshFor) {
      budget_ = measure(counted.load());
      measured_ = true;
      measured_by_ = pid;
      measured_at_ = now;
    }
    return budget_;
  }

 private:
  // What the pool holds is in the cgroups' usage already (ledgers count just before allocating) and
  // is the pool's own: it is added back to their remainder, so that the budget does not shrink by
  // what it has already granted.
  static std::uint64_t measure(std::uint64_t held) {
    return default_memory_budget(physical_memory_bytes(), cgroup_memory_limit(), held);
  }

  std::mutex mutex_;
  bool measured_ = false;
  ::pid_t measured_by_ = 0;
  std::chrono::steady_clock::time_point measured_at_;
  std::uint64_t budget_ = 0;
};

DefaultPool& default_pool() {
  static DefaultPool* const pool = new DefaultPool;
  return *pool;
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::uint64_t{16} << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size);
}

std::uint64_t default_memory_budget(std::uint64_t physical_bytes, const std::optional<CgroupMemoryLimit>& cgroup,
                                    std::uint64_t held_bytes) {
  std::uint64_t available = physical_bytes;  // physical memory is the ceiling
  if (cgroup) available = std::min(available, add_saturating(cgroup->available_bytes, held_bytes));
  return static_cast<std::uint64_t>(kDefaultShare * static_cast<double>(available));
}

std::uint64_t resolve_memory_budget(std::uint64_t requested_bytes) {
  if (requested_bytes > 0) return requested_bytes;
  return default_pool().budget();
}

MemoryLedger::MemoryLedger(std::uint64_t budget_bytes)
    : shared_(budget_bytes == 0), limit_(resolve_memory_budget(budget_bytes)) {}

MemoryLedger::~MemoryLedger() {
  if (shared_) default_pool().counted.fetch_sub(used_.load());
}

std::atomic<std::uint64_t>& MemoryLedger::counted_against_limit() { return shared_ ? default_pool().counted : used_; }

std::uint64_t MemoryLedger::available() const {
  const std::uint64_t counted = shared_ ? default_pool().counted.load() : used_.load();
  return limit_ - std::min(limit_, counted);
}

void MemoryLedger::raise_peak(std::uint64_t total) {
  std::uint64_t peak = peak_.load();
  while (total > peak && !peak_.compare_exchange_weak(peak, total)) {
  }
}

void MemoryLedger::reserve(std::uint64_t bytes, const std::string& what, const std::string& subject) {
  // Count against the limit first (the pool's total for a default ledger), then here: the pool
  // never holds less than its ledgers have counted.
  std::atomic<std::uint64_t>& total = counted_against_limit();
  std::uint64_t counted = total.load();
  for (;;) {
    if (bytes > limit_ || counted > limit_ - bytes) {
      const std::uint64_t mine = used_.load(), others = shared_ ? counted - std::min(counted, mine) : 0;
      std::string already;
      if (mine > 0) already = fmt::format("{} already counted", size_text(mine, true));
      if (others > 0)
        already += fmt::format("{}{} held by other work sharing the default budget", already.empty() ? "" : "; ", size_text(others, true));
      throw Error(ErrorKind::BudgetExceeded, subject,
                  fmt::format("needs about {} for {}, more than the {} budget{}", size_text(bytes, true), what, size_text(limit_, false),
                              already.empty() ? std::string{} : " (" + already + ")"));
    }
    if (total.compare_exchange_weak(counted, counted + bytes)) break;
  }
  raise_peak(shared_ ? used_.fetch_add(bytes) + bytes : counted + bytes);
}

bool MemoryLedger::try_add(std::int64_t bytes) {
  if (bytes >= 0) {
    const auto b = static_cast<std::uint64_t>(bytes);
    std::atomic<std::uint64_t>& total = counted_against_limit();
    std::uint64_t counted = total.load();
    for (;;) {
      if (b > limit_ || counted > limit_ - b) return false;
      if (total.compare_exchange_weak(counted, counted + b)) break;
    }
    raise_peak(shared_ ? used_.fetch_add(b) + b : counted + b);
    return true;
  }
  // A free: never below what this ledger counted, and given back to the pool after it is taken
  // from here (the reverse order of a reservation).
  const std::uint64_t b = static_cast<std::uint64_t>(-(bytes + 1)) + 1;  // -bytes, also for INT64_MIN
  std::uint64_t used = used_.load(), freed = 0;
  do {
    freed = std::min(used, b);
  } while (!used_.compare_exchange_weak(used, used - freed));
  if (shared_) default_pool().counted.fetch_sub(freed);
  return true;
}

std::uint64_t frame_bytes(int width, int height, bool color) {
  const std::uint64_t pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  return pixels * ((color ? sizeof(glm::vec3) : 0) + sizeof(float) + sizeof(std::uint32_t));
}

void require_memory(std::uint64_t bytes, const std::string& what, std::uint64_t memory_budget_bytes,
                    const std::string& subject) {
  MemoryLedger(memory_budget_bytes).reserve(bytes, what, subject);
}

std::uint64_t default_memory_budget_bytes() { return resolve_memory_budget(0); }

}  // namespace sightline
