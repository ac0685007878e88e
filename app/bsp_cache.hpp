// Getting the BSP tree of a scene for the command: from the precomputed file next to the scene
// when it is up to date, else built (saying so on stderr, with a progress bar on a terminal) and
// written there for next time. The cache file is the scene file with the extension .bsp
// (scene.json -> scene.bsp, bunny.ply -> bunny.bsp), or the --bsp path.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include <sightline/bsp.hpp>
#include <sightline/scene.hpp>

namespace sightline::app {

// scene.json -> scene.bsp (same directory).
std::filesystem::path default_bsp_path(const std::filesystem::path& scene_file);

// Builds the tree with a progress bar on stderr when that is a terminal (and the build takes over
// a second). Throws what BspTree::build throws.
BspTree build_tree_with_progress(const Scene& scene, const BspBuildOptions& options);

// Holds one tree per run, so rendering several views loads or builds it once.
class BspCache {
 public:
  // path_override: the --bsp file ("" for the default next to the scene).
  // options: how a tree is built when one must be (its memory budget included).
  explicit BspCache(std::string path_override = {}, BspBuildOptions options = {})
      : override_(std::move(path_override)), options_(options) {}

  // The tree for this scene: kept from an earlier call, loaded from the file, or built and written.
  // A file named with --bsp is an input: when it exists but is stale, corrupted, truncated or of
  // another version, that is an Error naming it (the load's kind: FileStale, FileFormat or FileIo),
  // and it is never overwritten (when it does not exist it is built and written). The implicit
  // cache beside the scene is rebuilt instead (the reason goes to stderr); a cache that cannot be
  // written is a warning, not an error. A scene that is not read from a file (and no --bsp path)
  // gets its tree built in memory, no file.
  BspTree tree_for(const Scene& scene);

  // How the tree was obtained: {"file" (null for in-memory scenes), "source": "file" | "built", "ms"}.
  const nlohmann::json& report() const { return report_; }

 private:
  std::string override_;
  BspBuildOptions options_;
  BspTree tree_;
  nlohmann::json report_;
};

// The build statistics as JSON (for `bsp build --stats`, `render --stats` and `bsp info`).
nlohmann::json bsp_stats_json(const BspBuildStats& stats, const BspBuildOptions& options);

}  // namespace sightline::app
