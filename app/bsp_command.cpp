// sightline bsp build SCENE [-o FILE.bsp] [--candidates K] [--seed S] [--max-fragment-ratio R]
//                     [--threads N] [--stats stats.json]
// sightline bsp info FILE.bsp [--scene SCENE]
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include "app/bsp_cache.hpp"
#include "app/commands.hpp"
#include "app/number_checks.hpp"
#include "app/output_file.hpp"
#include "app/render_flags.hpp"
#include "app/scene_input.hpp"
#include <sightline/bsp.hpp>
#include <sightline/error.hpp>
#include <sightline/scene.hpp>

namespace sightline::app {
namespace {

struct BuildArgs {
  std::string scene, out, stats;
  BspBuildOptions parameters;
  int threads = 0;
  double memory_mib = 0.0;
};

struct InfoArgs {
  std::string file, scene;
};

std::string stats_text(const BspBuildStats& s, const BspBuildOptions& p) {
  const auto percent = [](std::uint64_t part, std::uint64_t whole) { return whole ? 100.0 * double(part) / double(whole) : 0.0; };
  return fmt::format(
      "  {} input triangles ({} degenerate, left out) -> {} fragments (ratio {:.3f}), {} splits\n"
      "  {} nodes, depth {} (mean over fragments {:.1f})\n"
      "  {} side-of-plane predicates, {} exact ({:.3f}%); {} split vertices, {} exact\n"
      "  built in {:.1f} ms on {} threads with {} candidates per node, seed {}, fragment limit ratio {}\n",
      s.input_triangles, s.degenerate_triangles, s.fragments, s.fragment_ratio(), s.splits, s.nodes, s.max_depth,
      s.mean_depth, s.predicates.calls, s.predicates.exact, percent(s.predicates.exact, s.predicates.calls),
      s.constructions.calls, s.constructions.exact, s.build_ms, s.threads, p.candidates, p.seed, p.max_fragment_ratio);
}

void run_build(const BuildArgs& args) {
  const int threads = args.threads > 0 ? args.threads : tbb::info::default_concurrency();
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  BspBuildOptions parameters = args.parameters;
  parameters.memory_budget_bytes = memory_budget_bytes(args.memory_mib);
  const Scene scene = load_input_scene(args.scene, parameters.memory_budget_bytes);
  const std::filesystem::path out = args.out.empty() ? default_bsp_path(scene.source) : std::filesystem::path(args.out);
  const BspTree tree = build_tree_with_progress(scene, parameters);
  tree.save(out);
  const BspInfo info = tree.info();
  if (!args.stats.empty()) {
    nlohmann::json stats = bsp_stats_json(info.stats, info.options);
    stats["scene"] = scene.source.string();
    stats["file"] = out.string();
    write_text_file(args.stats, stats.dump(2) + "\n");
  }
  fmt::print("{}: wrote {}\n{}", args.scene, out.string(), stats_text(info.stats, info.options));
}

void run_info(const InfoArgs& args) {
  const BspInfo h = BspTree::read_info(args.file);
  fmt::print("{}: Sightline BSP file, format version {}, {} bytes\n", args.file, h.format_version, h.bytes);
  fmt::print("  built from a scene with {} triangles, {} vertices (content hash {:016x})\n", h.scene_triangles,
             h.scene_vertices, h.scene_hash);
  fmt::print("  {} nodes, {} fragments, {} corners, {} lineage steps, {} chords\n", h.nodes, h.fragments, h.corners,
             h.lineage_steps, h.chords);
  fmt::print("{}", stats_text(h.stats, h.options));
  if (!args.scene.empty()) {
    // Loading against the scene is the staleness check (it throws "stale: ..." on a mismatch).
    const Scene scene = load_input_scene(args.scene);
    (void)BspTree::load(args.file, scene);
    fmt::print("  up to date for {}\n", args.scene);
  }
}

}  // namespace

void add_bsp_command(CLI::App& root, CommandContext& /*context*/) {
  CLI::App* bsp = root.add_subcommand("bsp", "Precompute and inspect BSP trees (.bsp files)");
  bsp->require_subcommand(1);

  auto build = std::make_shared<BuildArgs>();
  CLI::App* b = bsp->add_subcommand("build", "Build the BSP tree of a scene and write it");
  b->add_option("scene", build->scene, "Scene JSON or mesh file")->required();
  b->add_option("-o,--out", build->out, "Output file (default: the scene file with extension .bsp)");
  b->add_option("--candidates", build->parameters.candidates, "Candidate planes sampled per node (K)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  b->add_option("--seed", build->parameters.seed, "Seed of the candidate sampling")->check(whole_number(0, UINT64_MAX))->capture_default_str();
  b->add_option("--max-fragment-ratio", build->parameters.max_fragment_ratio,
                "Give up when fragments exceed this many per input triangle")
      ->check(finite_in(1.0, 1e6))
      ->capture_default_str();
  b->add_option("--threads", build->threads, "Worker threads (default: all cores; the tree is the same)")
      ->check(CLI::Range(1, kMaxThreads));
  b->add_option("--stats", build->stats, "Write the build statistics as JSON");
  add_memory_flag(*b, build->memory_mib);
  b->callback([build] { run_build(*build); });

  auto info = std::make_shared<InfoArgs>();
  CLI::App* i = bsp->add_subcommand("info", "Validate a .bsp file and print its statistics");
  i->add_option("file", info->file, ".bsp file")->required();
  i->add_option("--scene", info->scene, "Also check that the file is up to date for this scene");
  i->callback([info] { run_info(*info); });
}

}  // namespace sightline::app
