// The BSP tree of a static scene: built once with exact predicates deciding every split, saved to
// a file (or bytes), loaded for any number of views, traversed back to front by the painter.
//
// A tree belongs to the scene it was built from: it records the scene's content hash (its
// vertices and triangles; colours, names and cameras may change), and loading it for another
// scene is refused as "stale". Files are versioned little-endian with a checksum; reading
// validates every count, index and value before use and throws Error(kind, path, detail): FileIo
// when the file cannot be read, FileStale for a tree of another scene, FileFormat otherwise, the detail
// starting with "not a Sightline BSP file", "unsupported format version", "truncated",
// "corrupted" or "stale".
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <sightline/export.hpp>
#include <sightline/options.hpp>
#include <sightline/progress.hpp>
#include <sightline/scene.hpp>
#include <sightline/stats.hpp>

namespace sightline {

namespace bsp {
struct Tree;
}

// What a tree (or a file's header) says about itself.
struct BspInfo {
  std::uint32_t format_version = 0;
  std::uint64_t scene_hash = 0;
  std::uint64_t scene_triangles = 0, scene_vertices = 0;
  std::uint64_t nodes = 0, fragments = 0, corners = 0, lineage_steps = 0, chords = 0;
  std::uint64_t bytes = 0;  // of the file (or of to_bytes())
  BspBuildOptions options;
  BspBuildStats stats;
};

// A built tree. Cheap to copy (copies share the tree, which never changes after it is built or
// loaded); safe to use from several threads at once.
class SL_API BspTree {
 public:
  BspTree();  // empty: no tree

  // Builds the tree of the scene on all cores (the result does not depend on the thread count).
  // Throws Error(InvalidArgument, scene source, ...) for candidates 0 or too many triangles,
  // Error(BudgetExceeded, ...) for a fragment explosion
  // (more fragments than max_fragment_ratio times the triangles), and Cancelled when progress
  // returns false.
  static BspTree build(const Scene& scene, const BspBuildOptions& options = {}, const Progress& progress = {});

  // Reads a file written by save (or `sightline bsp build`) for this scene; throws Error(kind, path, ...)
  // as described above.
  static BspTree load(const std::filesystem::path& path, const Scene& scene);
  // The same from bytes written by to_bytes; `subject` names them in errors.
  static BspTree from_bytes(std::span<const std::uint8_t> bytes, const Scene& scene,
                            const std::string& subject = "BSP bytes");
  // A file's header and counts, validated, without a scene.
  static BspInfo read_info(const std::filesystem::path& path);

  // Writes the tree atomically (a temporary file renamed into place). Throws Error(FileIo, path, ...).
  void save(const std::filesystem::path& path) const;
  std::vector<std::uint8_t> to_bytes() const;

  bool empty() const { return tree_ == nullptr; }
  BspInfo info() const;
  // True when the tree was built from this scene's geometry.
  bool matches(const Scene& scene) const;

 private:
  friend class Renderer;  // a Renderer keeps the tree it is given or builds, and draws it
  std::shared_ptr<const bsp::Tree> tree_;
  std::uint64_t scene_triangles_ = 0, scene_vertices_ = 0;
};

}  // namespace sightline
