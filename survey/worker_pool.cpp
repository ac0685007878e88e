#include "survey/worker_pool.hpp"

#include <tbb/task_arena.h>

#include "survey/run_view.hpp"

namespace sightline::survey {

WorkerPool::WorkerPool(const Renderer& renderer, const ViewSet& views, int threads, NextChunk next, RecordSink sink)
    : renderer_(renderer), views_(views), next_(std::move(next)), sink_(std::move(sink)) {
  running_ = std::max(1, threads);
  for (int t = 0; t < std::max(1, threads); ++t) threads_.emplace_back([this] { work(next_, sink_); });
}

WorkerPool::~WorkerPool() {
  stop();
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
}

void WorkerPool::stop() { stop_ = true; }

void WorkerPool::join() {
  for (std::thread& t : threads_)
    if (t.joinable()) t.join();
  if (error_) std::rethrow_exception(error_);
}

void WorkerPool::work(NextChunk& next, RecordSink& sink) {
  try {
    // Everything the engine runs in parallel inside one view (the checker's ray casting, the
    // comparison) stays on this thread: the survey's parallelism is across views.
    tbb::task_arena arena(1);
    arena.execute([&] {
      while (!stop_) {
        const std::vector<std::uint64_t> chunk = next();
        if (chunk.empty()) break;
        for (const std::uint64_t index : chunk) {
          if (stop_) break;
          ViewRecord record = run_view(renderer_, views_.plan(), views_.view(index), 1);
          std::string line = record_to_line(record);
          line += '\n';
          sink(record, std::move(line));
        }
      }
    });
  } catch (...) {
    const std::lock_guard lock(error_mutex_);
    if (!error_) error_ = std::current_exception();
    stop_ = true;
  }
  --running_;
}

}  // namespace sightline::survey
