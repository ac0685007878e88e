// The memory budget, for programs that allocate beside the library (a batch of frames, say) and
// want the same refusal the library gives before it allocates: a clear error, not swapping or the
// OOM killer.
//
// Every memory_budget_bytes option means the same: a budget in bytes for that one call, or 0 for
// the default budget, which all calls of the process share: 80% of the memory the process may use
// (the least of physical memory and what its cgroup levels, v1 or v2, leave it: a container's or a
// Slurm job's limit less what the cgroup already uses), less what other calls under the default
// budget have counted at that moment. Work that would pass it is refused at once, never queued.
#pragma once

#include <cstdint>
#include <string>

#include <sightline/export.hpp>

namespace sightline {

// Throws Error(BudgetExceeded, subject, "needs about N MiB for <what>, more than the M MiB
// budget") when `bytes` exceed memory_budget_bytes (0: what the default budget has left).
SL_API void require_memory(std::uint64_t bytes, const std::string& what, std::uint64_t memory_budget_bytes = 0,
                           const std::string& subject = "memory budget");

// The default budget as it stands now, in bytes (before what other calls hold is taken off).
SL_API std::uint64_t default_memory_budget_bytes();

}  // namespace sightline
