// A whole survey on this machine's threads: open (or resume) the output directory, run the views
// not yet recorded on `threads` workers from one queue, append each record to the journal as it
// finishes, and finalize. The MPI transport (app/survey_mpi.cpp) is the same steps with the queue
// on rank 0 and records sent to it.
#pragma once

#include <cstdint>
#include <filesystem>

#include <sightline/bsp.hpp>
#include <sightline/progress.hpp>
#include <sightline/renderer.hpp>

#include "survey/finalize.hpp"
#include "survey/survey_plan.hpp"

namespace sightline::survey {

struct RunStats {
  std::uint64_t views = 0;           // in the plan
  std::uint64_t recorded_before = 0;  // found in the journal when the run started (resumed)
  std::uint64_t run = 0;             // views computed by this run
  std::uint64_t failed_this_run = 0;
  std::uint64_t torn_bytes = 0;      // cut off the journal's end (a record torn by a kill)
  int processes = 1, threads = 1;    // threads: per process
  double views_ms = 0.0;             // wall time of the views
  double finalize_ms = 0.0;
  std::uint64_t bytes_sent = 0;      // MPI: messages between processes while the views ran, both ways
  std::uint64_t broadcast_bytes = 0;  // MPI: scene, tree and plan sent to the other processes at the start
  std::uint64_t chunks = 0;          // chunks handed out
};

struct SurveyResult {
  RunStats run;
  SurveySummary summary;
};

// A digest of a BSP tree's identity (its build options and counts), for SurveyPlan::bsp_hash.
std::uint64_t bsp_digest(const BspTree& tree);

// Runs the plan (bound to the renderer's scene) into `dir`; threads 0 means all cores. progress
// counts views (the journal's too) and is called on this thread; returning false stops the workers
// after their current views and throws Cancelled, with the journal intact for a later resume.
// Throws what open_survey_dir, the views (other than view errors, which become records) and
// finalize_survey throw.
SurveyResult run_survey(const Renderer& renderer, const SurveyPlan& plan, const std::filesystem::path& dir, int threads = 0,
                        const Progress& progress = {});

}  // namespace sightline::survey
