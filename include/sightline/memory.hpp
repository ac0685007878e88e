// The memory budget, for programs that allocate beside the library (a batch of frames, say) and
// want the same refusal the library gives before it allocates: a clear error, not swapping.
#pragma once

#include <cstdint>
#include <string>

namespace sightline {

// Throws Error(subject, "needs about N MiB for <what>, more than the M MiB budget") when `bytes`
// exceed memory_budget_bytes, or 80% of physical memory when it is 0 (the rule of every
// memory_budget_bytes option).
void require_memory(std::uint64_t bytes, const std::string& what, std::uint64_t memory_budget_bytes = 0,
                    const std::string& subject = "memory budget");

}  // namespace sightline
