// Progress and cancellation of long work (BSP builds, multi-view checks, surveys).
#pragma once

#include <cstdint>
#include <functional>

namespace sightline {

// Called on the thread that started the work, about ten times a second and once at the end, with
// the units done so far and the total (the total may grow, e.g. as a BSP build splits fragments).
// Return false to cancel: the work stops soon after and throws sightline::Cancelled. An empty
// function means no reports.
using Progress = std::function<bool(std::uint64_t done, std::uint64_t total)>;

}  // namespace sightline
