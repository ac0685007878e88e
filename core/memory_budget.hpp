// The memory budget: the one place where an allocation that grows with the input (frames, working
// buffers, bins, BVHs, BSP fragments, per-view results) is counted before it is made, so that
// impossible work is refused with a clear error instead of swapping or being killed.
//
// One MemoryLedger serves one piece of work (a render call, a build, a check): every stage
// reserves what it is about to allocate, with a name ("a 1920x1080 frame", "the z-buffer's bins
// (1.2M triangle-tile pairs)"), and the first reservation that would take the total past the
// budget throws. The peak of the total is what the work needed (RenderStats::memory_bytes).
//
// A ledger with an explicit budget counts against that budget alone. Ledgers made with 0 (the
// default of every memory_budget_bytes option) share one process-wide pool: concurrent calls draw
// on one default budget, 80% of the memory this process may use (the least of physical memory and
// what its cgroups leave it, core/cgroup_memory.hpp), instead of each promising itself 80%. A
// reservation that would take the pool past it is refused, not queued; a ledger gives back what it
// counted when it is destroyed.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include <sightline/frame.hpp>

#include "core/cgroup_memory.hpp"

namespace sightline {

// Physical memory of this machine in bytes (16 GiB when the system does not say).
std::uint64_t physical_memory_bytes();

// The budget in bytes for an option's value: `requested_bytes` itself, or for 0 the default: 80% of
// the memory available to this process, the least of physical memory and what its cgroup levels
// leave (limit - usage), with what live default ledgers have counted added back to the cgroups'
// remainder (it is in their usage already, and it is the pool's own). Read afresh at most every
// 100 ms (and after a fork).
std::uint64_t resolve_memory_budget(std::uint64_t requested_bytes);

// The default budget from its inputs (resolve_memory_budget(0) passes this process's): 80% of the
// least of `physical_bytes` and the cgroups' remainder plus `held_bytes` (what the default pool
// holds); of physical memory alone when no cgroup limits the process.
std::uint64_t default_memory_budget(std::uint64_t physical_bytes, const std::optional<CgroupMemoryLimit>& cgroup,
                                    std::uint64_t held_bytes);

class MemoryLedger {
 public:
  // A ledger against `budget_bytes`, or with 0 one drawing on the shared default pool with the
  // default budget of this moment as its limit.
  explicit MemoryLedger(std::uint64_t budget_bytes = 0);
  ~MemoryLedger();  // gives back to the default pool what this ledger counted
  MemoryLedger(const MemoryLedger&) = delete;
  MemoryLedger& operator=(const MemoryLedger&) = delete;

  // Counts `bytes` for `what` before they are allocated. Throws Error(BudgetExceeded, subject,
  // "needs about N MiB for <what>, more than the M MiB budget") when the total (for a default
  // ledger: of the whole pool) would exceed the budget; the message adds what is already counted
  // here and what other work holds in the pool. Thread-safe.
  void reserve(std::uint64_t bytes, const std::string& what, const std::string& subject = "memory budget");

  // For allocators that must not throw (Embree's memory monitor): adds `bytes` (negative: freed)
  // and returns false, adding nothing, when that would exceed the budget.
  bool try_add(std::int64_t bytes);

  std::uint64_t used() const { return used_.load(); }  // what this ledger has counted
  std::uint64_t peak() const { return peak_.load(); }
  std::uint64_t limit() const { return limit_; }  // the budget (a default ledger's: fixed when it was made)
  // What a reservation could still take now: limit() less what is counted against it (for a default
  // ledger, by every ledger in the pool, so it may be less than limit() - used()).
  std::uint64_t available() const;

 private:
  void raise_peak(std::uint64_t total);
  std::atomic<std::uint64_t>& counted_against_limit();

  bool shared_;  // made with 0: draws on the default pool
  std::uint64_t limit_;
  std::atomic<std::uint64_t> used_{0}, peak_{0};
};

// A cleared frame (sightline/frame.hpp: make_frame) counted in the ledger first: the colour, depth
// and id buffers (the colour only when `color`).
Frame make_frame(int width, int height, MemoryLedger& ledger, bool color = true);

// Bytes of a frame's buffers.
std::uint64_t frame_bytes(int width, int height, bool color = true);

}  // namespace sightline
