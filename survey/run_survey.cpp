#include "survey/run_survey.hpp"

#include <chrono>
#include <mutex>
#include <tbb/info.h>

#include <sightline/error.hpp>

#include "core/clock.hpp"
#include "mesh/scene_hash.hpp"
#include "survey/journal.hpp"
#include "survey/survey_dir.hpp"
#include "survey/view_set.hpp"
#include "survey/work_queue.hpp"
#include "survey/worker_pool.hpp"

namespace sightline::survey {

std::uint64_t bsp_digest(const BspTree& tree) {
  if (tree.empty()) return 0;
  const BspInfo info = tree.info();
  ContentHasher h;
  for (const std::uint64_t v : {std::uint64_t{info.format_version}, info.scene_hash, std::uint64_t{info.options.candidates},
                                info.options.seed, info.nodes, info.fragments, info.corners, info.chords})
    h.add(v);
  h.add(info.options.max_fragment_ratio);
  return h.digest();
}

SurveyResult run_survey(const Renderer& renderer, const SurveyPlan& plan, const std::filesystem::path& dir, int threads,
                        const Progress& progress) {
  validate_plan(plan);
  if (plan.triangles != renderer.scene().triangles.size()) throw InternalError("run_survey: the plan is not bound to this scene");
  SurveyResult result;
  RunStats& run = result.run;
  run.threads = threads > 0 ? threads : tbb::info::default_concurrency();
  const ViewSet views(plan);
  OpenedSurvey opened = open_survey_dir(dir, plan);
  run.views = views.size();
  run.recorded_before = opened.journal.records;
  run.torn_bytes = opened.journal.torn_bytes;

  // Views: from one queue, records into the journal in finishing order.
  const auto start = StageClock::now();
  {
    JournalWriter journal(dir / kJournalFile, opened.journal.valid_bytes);
    WorkQueue queue(std::move(opened.pending), static_cast<std::uint64_t>(run.threads));
    std::mutex mutex;
    std::uint64_t done = run.recorded_before;
    WorkerPool pool(
        renderer, views, run.threads, [&] { return queue.take(1); },
        [&](const ViewRecord& record, std::string&& line) {
          const std::lock_guard lock(mutex);
          journal.append(line);
          ++done;
          ++run.run;
          run.failed_this_run += record.failed();
        });
    bool cancelled = false;
    while (!pool.finished()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::uint64_t now = 0;
      {
        const std::lock_guard lock(mutex);
        now = done;
      }
      if (progress && !cancelled && !progress(now, run.views)) {
        cancelled = true;
        pool.stop();
      }
    }
    pool.join();
    if (cancelled) throw Cancelled("survey");
    if (progress) (void)progress(done, run.views);
    run.chunks = queue.chunks_handed_out();
  }
  run.views_ms = elapsed_ms(start);

  const auto finishing = StageClock::now();
  result.summary = finalize_survey(dir, views, renderer.scene());
  run.finalize_ms = elapsed_ms(finishing);
  return result;
}

}  // namespace sightline::survey
