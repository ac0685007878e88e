// sightline survey SCENE --out DIR (--views N | --cameras FILE | --cells NX,NY,NZ [--region ...]
//                  --samples-per-cell K [--test-points T] [--seed S]) [--methods zbuffer,...] [--check]
//                  [--exact] [--bsp FILE] [--width W --height H] [--threads N]: what many views see, per face and
//                  per cell, resumable; under mpirun across processes (app/survey_mpi.hpp).
#include <CLI/CLI.hpp>
#include <memory>

#include <sightline/renderer.hpp>

#include "app/commands.hpp"
#include "app/number_checks.hpp"
#include "app/progress_bar.hpp"
#include "app/render_flags.hpp"
#include "app/survey_mpi.hpp"
#include "app/survey_setup.hpp"
#include "app/usage_error.hpp"

namespace sightline::app {
namespace {

int run_local(const SurveyArgs& args) {
  PreparedSurvey prepared = prepare_survey(args);
  Renderer renderer(prepared.scene);
  if (!prepared.bsp.empty()) renderer.set_bsp(prepared.bsp);
  if (prepared.plan.check) renderer.prepare(Method::RayCast);  // one BVH, built before the threads start
  ProgressBar bar("surveying views");
  const survey::SurveyResult result = survey::run_survey(renderer, prepared.plan, args.out, args.threads, bar.callback());
  return finish_survey(args, prepared, result);
}

int run_survey_command(SurveyArgs& args) {
  apply_environment(args.options);
  int processes = 1;
  if (launched_by_mpi(&processes)) {
#if SIGHTLINE_HAVE_MPI
    return run_survey_mpi(args);
#else
    if (processes > 1)
      throw UsageError("this sightline was built without MPI (SIGHTLINE_MPI=OFF): run it without mpirun, or rebuild with "
                       "libopenmpi-dev installed");
#endif
  }
  return run_local(args);
}

}  // namespace

void add_survey_command(CLI::App& root, CommandContext& context) {
  auto args = std::make_shared<SurveyArgs>();
  CLI::App* cmd = root.add_subcommand(
      "survey", "Survey what many views see: per-face visibility and sampled PVS, resumable, across processes with mpirun");
  cmd->add_option("scene", args->scene, "Scene JSON or mesh file")->required();
  cmd->add_option("--out", args->out, "Output directory (views.jsonl, faces, faces.csv, pvs, pvs.csv, report.md)")->required();
  cmd->add_option("--views", args->views, "N views on a sphere around the scene (as check --views)")
      ->check(whole_number(1, survey::kMaxSurveyViews));
  cmd->add_option("--cameras", args->cameras,
                  "One camera JSON per line (a .jsonl file; blank lines skipped), or a camera file: a COLMAP model, "
                  "transforms.json, Open3D JSON (every camera it holds is a view)");
  cmd->add_option("--cells", args->cells, "NX,NY,NZ cells over the region, each with sample points seen as cubes of 6 views");
  cmd->add_option("--region", args->region, "xmin,ymin,zmin,xmax,ymax,zmax of the cells (default: the scene's bounds)");
  cmd->add_option("--samples-per-cell", args->samples_per_cell, "K sample points per cell")->check(CLI::Range(1, 1000000));
  cmd->add_option("--test-points", args->test_points, "Test points per cell measuring the PVS's accuracy (0: none)")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the sample and test points")->check(whole_number(0, UINT64_MAX))->capture_default_str();
  cmd->add_option("--methods", args->methods, "Comma-separated methods, or 'all'; the first makes faces and pvs")->capture_default_str();
  cmd->add_flag("--check", args->check, "Also classify every method against the ray caster, per view");
  cmd->add_flag("--exact", args->exact,
                "Exact visible sets make faces and pvs: every triangle with visible area in a view, however small, with "
                "its area (from the BSP tree; the methods are still rendered and compared with them)");
  cmd->add_option("--bsp", args->bsp_file,
                  "BSP tree file for the bsp method and --exact (must be up to date; default: next to the scene)");
  cmd->add_option("--width", args->width, "Image width (default 640, cube faces 256)")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--height", args->height, "Image height (default 480, cube faces 256)")->check(CLI::Range(1, kMaxImageSide));
  cmd->add_option("--threads", args->threads, "Worker threads per process (default: the cores, shared among the processes "
                                              "of a machine)")
      ->check(CLI::Range(1, kMaxThreads));
  add_render_flags(*cmd, args->options);
  cmd->callback([args, &context] { context.exit_status = run_survey_command(*args); });
}

}  // namespace sightline::app
