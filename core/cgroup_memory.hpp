// The memory a Linux control group leaves this process: under a container, a Slurm job or a
// systemd slice the kernel kills a process that passes its cgroup's limit, however much RAM the
// machine has, so the default memory budget (core/memory_budget.hpp) starts from this figure.
//
// The process's cgroup comes from /proc/self/cgroup, the hierarchies' mount points and roots from
// /proc/self/mountinfo (the usual /sys/fs/cgroup layout when mountinfo names none). Every level from
// the process's cgroup up to the root of the mount counts:
//   cgroup v2: memory.max ("max": no limit) and memory.current;
//   cgroup v1: memory.limit_in_bytes (a value of 2^60 or more: no limit) and memory.usage_in_bytes
//              of the memory controller's hierarchy.
// Usage is the working set, as cAdvisor and the kubelet count it: the charge less the inactive file
// cache (memory.stat's inactive_file, v1's total_inactive_file), which the kernel reclaims before it
// kills anything; a level without memory.stat counts its whole charge. What is left is the least
// limit - usage over the levels (0 for a level already past its limit).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

namespace sightline {

struct CgroupMemoryLimit {
  std::uint64_t available_bytes = 0;  // the least limit - usage over the levels
  std::uint64_t limit_bytes = 0;      // the limit of the level that gives it
  std::uint64_t usage_bytes = 0;      // and that level's working set
  std::filesystem::path level;        // that level's directory, as found under `root`
  int version = 0;                    // its hierarchy: 1 or 2
};

// What the cgroups of a system rooted at `root` leave its process: reads
// root/proc/self/cgroup, root/proc/self/mountinfo and the cgroup files under root/<mount point>, so
// that a test can point it at a fixture tree ("/" reads the real system). Nothing (std::nullopt)
// when no level has a limit or the files are missing or unreadable (not Linux, no cgroup mounted):
// the caller falls back on physical memory. Throws nothing but std::bad_alloc.
std::optional<CgroupMemoryLimit> read_cgroup_memory_limit(const std::filesystem::path& root);

// read_cgroup_memory_limit("/"): this process's cgroups, read afresh on each call (a few small
// kernel files; resolve_memory_budget keeps the figure for 100 ms).
std::optional<CgroupMemoryLimit> cgroup_memory_limit();

}  // namespace sightline
