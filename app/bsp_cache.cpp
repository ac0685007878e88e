#include "app/bsp_cache.hpp"
#include "core/clock.hpp"

#include <chrono>
#include <fmt/format.h>

#include "app/progress_bar.hpp"
#include "bsp/bsp_file.hpp"
#include <sightline/error.hpp>
#include "mesh/scene_hash.hpp"

namespace sightline::app {
namespace {


}  // namespace

std::filesystem::path default_bsp_path(const std::filesystem::path& scene_file) {
  std::filesystem::path path = scene_file;
  path.replace_extension(".bsp");
  return path;
}

bsp::BspTree build_tree_with_progress(const Scene& scene, const bsp::BuildParameters& parameters) {
  bsp::BuildProgress progress;
  bsp::BuildOptions options{parameters, &progress};
  const ProgressBar bar("building BSP tree", [&] { return std::pair{progress.placed.load(), progress.total.load()}; });
  return bsp::build_tree(scene, options);
}

const bsp::BspTree& BspCache::tree_for(const Scene& scene) {
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path path = override_.empty() ? default_bsp_path(scene.source) : std::filesystem::path(override_);
  if (tree_ && tree_->scene_hash == scene_content_hash(scene)) return *tree_;  // the report stays as it was

  // A scene made in memory (stress cases, benchmarks, tests) has no file to keep a cache beside:
  // its tree is built and kept in memory only, silently.
  if (override_.empty() && !std::filesystem::is_regular_file(scene.source)) {
    tree_ = std::make_unique<bsp::BspTree>(bsp::build_tree(scene, {}));
    report_ = {{"file", nullptr}, {"source", "built"}, {"ms", elapsed_ms(start)}};
    return *tree_;
  }
  report_ = {{"file", path.string()}};

  // An up-to-date file: use it.
  std::string reason = "there is none";
  if (std::filesystem::exists(path)) {
    try {
      tree_ = std::make_unique<bsp::BspTree>(bsp::read_bsp_file(path, &scene));
      report_["source"] = "file";
      report_["ms"] = elapsed_ms(start);
      return *tree_;
    } catch (const Error& e) {
      reason = e.detail();
    }
  }

  // Else build it, say so, and write it for next time.
  fmt::print(stderr, "sightline: building the BSP tree of {} ({} triangles): no usable cache at {} ({})\n",
             scene.source.string(), scene.triangles.size(), path.string(), reason);
  tree_ = std::make_unique<bsp::BspTree>(build_tree_with_progress(scene, {}));
  try {
    bsp::write_bsp_file(*tree_, scene, path);
    fmt::print(stderr, "sightline: wrote {} ({} nodes, {} fragments, {:.0f} ms)\n", path.string(), tree_->stats.nodes,
               tree_->stats.fragments, tree_->stats.build_ms);
  } catch (const Error& e) {
    fmt::print(stderr, "sightline: warning: the BSP tree was not cached: {}\n", e.what());
  }
  report_["source"] = "built";
  report_["ms"] = elapsed_ms(start);
  return *tree_;
}

nlohmann::json bsp_stats_json(const bsp::BuildStats& s, const bsp::BuildParameters& p) {
  return {{"candidates", p.candidates},
          {"seed", p.seed},
          {"max_fragment_ratio", p.max_fragment_ratio},
          {"input_triangles", s.input_triangles},
          {"degenerate_triangles", s.degenerate_triangles},
          {"nodes", s.nodes},
          {"fragments", s.fragments},
          {"fragment_ratio", s.fragment_ratio()},
          {"splits", s.splits},
          {"max_depth", s.max_depth},
          {"mean_depth", s.mean_depth},
          {"predicates", {{"calls", s.predicates.calls}, {"exact", s.predicates.exact}}},
          {"constructions", {{"calls", s.constructions.calls}, {"exact", s.constructions.exact}}},
          {"build_ms", s.build_ms},
          {"threads", s.threads}};
}

}  // namespace sightline::app
