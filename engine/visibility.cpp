#include <sightline/visibility.hpp>

#include <algorithm>
#include <atomic>
#include <bit>
#include <memory>
#include <mutex>
#include <thread>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "core/invariant.hpp"
#include "core/memory_budget.hpp"
#include "engine/renderer_p.hpp"

#include <fmt/format.h>

namespace sightline {

std::vector<std::uint32_t> visible_triangles(const Frame& frame) {
  // A bitmap of the ids seen, read back in order: linear in pixels plus ids / 64, where sorting the
  // runs of ids cost a quarter of a 640x480 survey view (1.8 ms against 6.3 ms for the frame).
  std::vector<std::uint64_t> seen;
  std::uint32_t last = kNoHit;
  for (const std::uint32_t id : frame.id) {
    if (id == last || id == kNoHit) continue;  // runs of one id are common: skip them here
    last = id;
    const std::size_t word = id >> 6;
    if (word >= seen.size()) seen.resize(std::max<std::size_t>(word + 1, 2 * seen.size()), 0);
    seen[word] |= std::uint64_t{1} << (id & 63);
  }
  std::vector<std::uint32_t> ids;
  for (std::size_t w = 0; w < seen.size(); ++w)
    for (std::uint64_t bits = seen[w]; bits != 0; bits &= bits - 1)
      ids.push_back(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
  return ids;
}

void count_visible_triangles(const Frame& frame, std::span<std::uint32_t> counts) {
  for (const std::uint32_t id : visible_triangles(frame)) {
    SL_CHECK(id < counts.size());
    ++counts[id];
  }
}

namespace {

// Frames kept between views: a fresh 1080p frame (16 MB of depth and ids) takes longer to fault
// in than to render here. A pool rather than a slot per thread: a worker waiting inside one view's
// parallel loops may start another view.
class FramePool {
 public:
  std::unique_ptr<RenderResult> take() {
    const std::lock_guard lock(mutex_);
    if (free_.empty()) return std::make_unique<RenderResult>();
    std::unique_ptr<RenderResult> r = std::move(free_.back());
    free_.pop_back();
    return r;
  }
  void give_back(std::unique_ptr<RenderResult> r) {
    const std::lock_guard lock(mutex_);
    free_.push_back(std::move(r));
  }

 private:
  std::mutex mutex_;
  std::vector<std::unique_ptr<RenderResult>> free_;
};

}  // namespace

FaceVisibility visible_faces(const Renderer& renderer, std::span<const Camera> cameras, Method method,
                             const RenderOptions& options, bool per_view, const Progress& progress) {
  // Views render at once, one per worker (each frame's own parallel loops nest inside): small
  // frames use cores that one frame alone leaves idle. Counts are per-worker sums, so the result
  // does not depend on the schedule.
  RenderOptions ids_only = options;
  ids_only.color = false;
  ids_only.threads = 0;  // the arena below already has options.threads workers
  const std::size_t triangles = renderer.scene().triangles.size();
  FaceVisibility out;
  out.views = cameras.size();
  if (per_view) out.per_view.resize(cameras.size());
  // What the call keeps: the summed counts, one count array per worker, and with per_view every
  // view's visible set until the end.
  MemoryLedger kept(options.memory_budget_bytes);
  const std::uint64_t count_bytes = triangles * sizeof(std::uint32_t);
  kept.reserve(count_bytes, "the per-triangle view counts");
  tbb::enumerable_thread_specific<std::vector<std::uint32_t>> counts([&] {
    kept.reserve(count_bytes, "a worker's per-triangle view counts");
    return std::vector<std::uint32_t>(triangles, 0);
  });
  std::atomic<std::uint64_t> done{0};
  std::atomic<bool> cancel{false};
  const std::thread::id caller = std::this_thread::get_id();
  const auto report = [&] {
    if (progress && !progress(done.load(), cameras.size())) cancel.store(true);
  };
  FramePool frames;
  engine::run_on_threads(options.threads, [&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cameras.size(), 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i < r.end() && !cancel.load(); ++i) {
        std::unique_ptr<RenderResult> rendered = frames.take();
        renderer.render(cameras[i], method, ids_only, *rendered);
        std::vector<std::uint32_t> seen = visible_triangles(rendered->frame);
        frames.give_back(std::move(rendered));
        std::vector<std::uint32_t>& mine = counts.local();
        for (const std::uint32_t id : seen) ++mine[id];
        if (per_view) {
          kept.reserve(seen.size() * sizeof(std::uint32_t) + sizeof(seen),
                       fmt::format("the visible set of view {} of {} (kept until the end)", i + 1, cameras.size()));
          out.per_view[i] = std::move(seen);
        }
        done.fetch_add(1);
        if (std::this_thread::get_id() == caller) report();  // progress runs on the calling thread only
      }
    });
    return 0;
  });
  if (!cancel.load()) report();  // once more with every view done
  if (cancel.load()) throw Cancelled("visible_faces");
  out.views_seeing.assign(triangles, 0);
  for (const std::vector<std::uint32_t>& c : counts)
    for (std::size_t t = 0; t < triangles; ++t) out.views_seeing[t] += c[t];
  return out;
}

}  // namespace sightline
