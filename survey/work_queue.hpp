// The views still to do, handed out in chunks on demand (views differ in cost, so a static split
// would leave workers idle). Chunks shrink as the queue empties (guided self-scheduling): a chunk is
// the remaining views over four per worker, between 1 and kMaxChunkPerWorker views per worker, so
// early chunks amortise the asking and the last ones balance the end.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

namespace sightline::survey {

inline constexpr std::uint64_t kMaxChunkPerWorker = 16;

class WorkQueue {
 public:
  // `pending`: view indices in the order to hand them out; total_workers: the threads of every
  // process that will ask.
  WorkQueue(std::vector<std::uint64_t> pending, std::uint64_t total_workers);

  // The next chunk for a requester running `workers` threads; empty when nothing is left.
  // Thread-safe.
  std::vector<std::uint64_t> take(std::uint64_t workers = 1);

  std::uint64_t remaining() const;
  std::uint64_t chunks_handed_out() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::uint64_t> pending_;
  std::size_t next_ = 0;
  std::uint64_t total_workers_;
  std::uint64_t chunks_ = 0;
};

}  // namespace sightline::survey
