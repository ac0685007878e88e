#include "mesh/scene_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <unistd.h>

#include "mesh/error.hpp"

namespace sightline {

void check_scene_precision(const Scene& scene, const std::string& subject) {
  if (scene.bounds.empty()) throw Error(subject, "the scene has no vertices in use");
  const double extent = scene.bounds.diagonal();
  const double offset = std::max({std::abs(scene.bounds.min.x), std::abs(scene.bounds.min.y), std::abs(scene.bounds.min.z),
                                  std::abs(scene.bounds.max.x), std::abs(scene.bounds.max.y), std::abs(scene.bounds.max.z)});
  if (!(extent > 0.0))
    throw Error(subject, "all vertices are at one point: the scene has no extent to render");
  if (offset > kMaxOffsetToExtent * extent)
    throw Error(subject, fmt::format("the scene lies {:.3g} units from the origin but is only {:.3g} across; beyond {:.3g} "
                                     "times its size doubles cannot resolve it (move it towards the origin)",
                                     offset, extent, kMaxOffsetToExtent));
}

std::uint64_t memory_budget_bytes() {
  if (const char* env = std::getenv("SIGHTLINE_MEMORY_LIMIT_MB"); env && *env) {
    const double mb = std::atof(env);
    if (mb > 0) return static_cast<std::uint64_t>(mb * 1024.0 * 1024.0);
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::uint64_t{16} << 30;
  return static_cast<std::uint64_t>(0.8 * static_cast<double>(pages) * static_cast<double>(page_size));
}

void check_memory_estimate(std::uint64_t bytes, const std::string& what, const std::string& subject) {
  const std::uint64_t budget = memory_budget_bytes();
  if (bytes > budget)
    throw Error(subject, fmt::format("needs about {} MiB for {}, more than the {} MiB budget (set SIGHTLINE_MEMORY_LIMIT_MB "
                                     "to change it)",
                                     bytes >> 20, what, budget >> 20));
}

}  // namespace sightline
