#include "survey/work_queue.hpp"

#include <algorithm>

namespace sightline::survey {

WorkQueue::WorkQueue(std::vector<std::uint64_t> pending, std::uint64_t total_workers)
    : pending_(std::move(pending)), total_workers_(std::max<std::uint64_t>(1, total_workers)) {}

std::vector<std::uint64_t> WorkQueue::take(std::uint64_t workers) {
  const std::lock_guard lock(mutex_);
  const std::uint64_t remaining = pending_.size() - next_;
  if (remaining == 0) return {};
  workers = std::max<std::uint64_t>(1, workers);
  const std::uint64_t per_worker =
      std::clamp<std::uint64_t>((remaining + 4 * total_workers_ - 1) / (4 * total_workers_), 1, kMaxChunkPerWorker);
  const std::uint64_t n = std::min(remaining, per_worker * workers);
  std::vector<std::uint64_t> chunk(pending_.begin() + static_cast<std::ptrdiff_t>(next_),
                                   pending_.begin() + static_cast<std::ptrdiff_t>(next_ + n));
  next_ += n;
  ++chunks_;
  return chunk;
}

std::uint64_t WorkQueue::remaining() const {
  const std::lock_guard lock(mutex_);
  return pending_.size() - next_;
}

std::uint64_t WorkQueue::chunks_handed_out() const {
  const std::lock_guard lock(mutex_);
  return chunks_;
}

}  // namespace sightline::survey
