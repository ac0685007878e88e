// Threads that run views: each takes a chunk of view indices, runs them one at a time (every frame
// on that thread alone, in a one-thread TBB arena, so the threads never compete for one frame's
// tiles), and hands each record to a sink. Where chunks come from (the local queue, or rank 0 over
// MPI) and where records go (the journal, or rank 0) is the caller's.
#pragma once

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <sightline/renderer.hpp>

#include "survey/view_record.hpp"
#include "survey/view_set.hpp"

namespace sightline::survey {

// The next chunk of view indices for a worker; empty: no more work. May block. Called concurrently.
using NextChunk = std::function<std::vector<std::uint64_t>()>;
// One finished view: its record and the line for views.jsonl (with its newline). Called concurrently.
using RecordSink = std::function<void(const ViewRecord& record, std::string&& line)>;

class WorkerPool {
 public:
  // Starts `threads` (>= 1) workers. The renderer, views and callbacks must outlive the pool.
  WorkerPool(const Renderer& renderer, const ViewSet& views, int threads, NextChunk next, RecordSink sink);
  ~WorkerPool();  // stops and joins (errors of the workers are dropped: call join to see them)
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Asks every worker to stop after its current view (what it had not started is simply not done).
  void stop();
  // True once every worker has returned.
  bool finished() const { return running_.load() == 0; }
  // Waits for the workers; rethrows the first exception a worker raised (the others were stopped).
  void join();

 private:
  void work(NextChunk& next, RecordSink& sink);

  const Renderer& renderer_;
  const ViewSet& views_;
  NextChunk next_;
  RecordSink sink_;
  std::atomic<bool> stop_{false};
  std::atomic<int> running_{0};
  std::vector<std::thread> threads_;
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace sightline::survey
