// `sightline survey`: what the local run and the MPI run share. The flags as parsed, the inputs
// made from them (scene, BSP tree, plan: on rank 0 only under MPI), and the end: report.md, the
// summary on stdout and the exit status.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <sightline/bsp.hpp>
#include <sightline/options.hpp>
#include <sightline/scene.hpp>

#include "survey/run_survey.hpp"
#include "survey/survey_plan.hpp"

namespace sightline::app {

struct SurveyArgs {
  std::string scene, out;
  std::optional<std::uint64_t> views;
  std::string cameras;
  std::string cells, region;
  std::optional<std::uint32_t> samples_per_cell;
  std::uint32_t test_points = 2;
  std::uint64_t seed = 1;
  std::string methods = "zbuffer";
  bool check = false;
  bool exact = false;
  std::string bsp_file;
  std::optional<int> width, height;
  int threads = 0;  // per process; 0: the cores (shared among the processes of one machine under MPI)
  RenderOptions options;
};

struct PreparedSurvey {
  std::shared_ptr<const Scene> scene;
  BspTree bsp;  // empty unless bsp is a method or the sets are exact
  survey::SurveyPlan plan;
};

// The plan's view source and options from the flags; throws UsageError for flags that do not go
// together (two view sources, --region without --cells, ...).
survey::SurveyPlan plan_from_args(const SurveyArgs& args);

// Reads the scene (and camera file), gets the BSP tree when bsp is a method or with --exact (the --bsp file, which
// must be up to date: a stale one is an error, not silently rebuilt; else the cache next to the
// scene) and binds the plan. Throws Error naming the file for an unreadable scene, camera file or
// BSP file (FileIo or FileFormat; FileStale for a stale --bsp file).
PreparedSurvey prepare_survey(const SurveyArgs& args);

// Writes report.md (and its plots) into the output directory, prints the summary, and returns the
// exit status: 0, or 1 when some views failed or (with --check) some pixel is an error.
int finish_survey(const SurveyArgs& args, const PreparedSurvey& prepared, const survey::SurveyResult& result);

}  // namespace sightline::app
