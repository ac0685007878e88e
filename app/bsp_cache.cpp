#include "app/bsp_cache.hpp"

#include <fmt/format.h>

#include <sightline/error.hpp>

#include "app/progress_bar.hpp"
#include "core/clock.hpp"

namespace sightline::app {

std::filesystem::path default_bsp_path(const std::filesystem::path& scene_file) {
  std::filesystem::path path = scene_file;
  path.replace_extension(".bsp");
  return path;
}

BspTree build_tree_with_progress(const Scene& scene, const BspBuildOptions& options) {
  ProgressBar bar("building BSP tree");
  return BspTree::build(scene, options, bar.callback());
}

BspTree BspCache::tree_for(const Scene& scene) {
  const auto start = StageClock::now();
  const std::filesystem::path path = override_.empty() ? default_bsp_path(scene.source) : std::filesystem::path(override_);
  if (tree_.matches(scene)) return tree_;  // the report stays as it was

  // A scene made in memory (stress cases, benchmarks, tests) has no file to keep a cache beside:
  // its tree is built and kept in memory only, silently.
  if (override_.empty() && !std::filesystem::is_regular_file(scene.source)) {
    tree_ = BspTree::build(scene, options_);
    report_ = {{"file", nullptr}, {"source", "built"}, {"ms", elapsed_ms(start)}};
    return tree_;
  }
  report_ = {{"file", path.string()}};

  // A file the user named is an input: used when it is good, refused (never replaced) when not.
  if (!override_.empty() && std::filesystem::exists(path)) {
    try {
      tree_ = BspTree::load(path, scene);
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Internal) throw;
      throw Error(e.kind(), path.string(),
                  e.detail() + " (a file given with --bsp is read, never replaced; `sightline bsp build " +
                      scene.source.string() + " -o " + path.string() + "` rebuilds it)");
    }
    report_["source"] = "file";
    report_["ms"] = elapsed_ms(start);
    return tree_;
  }

  // The cache beside the scene: used when up to date.
  std::string reason = "there is none";
  if (std::filesystem::exists(path)) {
    try {
      tree_ = BspTree::load(path, scene);
      report_["source"] = "file";
      report_["ms"] = elapsed_ms(start);
      return tree_;
    } catch (const Error& e) {
      if (e.kind() == ErrorKind::Internal) throw;  // a bug, not a bad cache
      reason = e.detail();  // FileIo, FileFormat or FileStale: rebuilt
    }
  }

  // Else build it, say so, and write it for next time.
  fmt::print(stderr, "sightline: building the BSP tree of {} ({} triangles): no usable cache at {} ({})\n",
             scene.source.string(), scene.triangles.size(), path.string(), reason);
  tree_ = build_tree_with_progress(scene, options_);
  const BspInfo info = tree_.info();
  try {
    tree_.save(path);
    fmt::print(stderr, "sightline: wrote {} ({} nodes, {} fragments, {:.0f} ms)\n", path.string(), info.nodes,
               info.fragments, info.stats.build_ms);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;
    fmt::print(stderr, "sightline: warning: the BSP tree was not cached: {}\n", e.what());
  }
  report_["source"] = "built";
  report_["ms"] = elapsed_ms(start);
  return tree_;
}

nlohmann::json bsp_stats_json(const BspBuildStats& s, const BspBuildOptions& p) {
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
