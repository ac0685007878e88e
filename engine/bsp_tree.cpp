// sightline::BspTree: the public handle of a built tree (bsp/bsp_tree.hpp holds the tree itself).
#include <sightline/bsp.hpp>

#include <fmt/format.h>
#include <sstream>

#include <sightline/error.hpp>

#include "bsp/bsp_file.hpp"
#include "bsp/build_tree.hpp"
#include "engine/bsp_tree_p.hpp"
#include "engine/progress_runner_p.hpp"
#include "mesh/scene_hash.hpp"

namespace sightline {
namespace {

BspInfo info_of(const bsp::BspFileHeader& h) {
  BspInfo info;
  info.format_version = h.version;
  info.scene_hash = h.scene_hash;
  info.scene_triangles = h.scene_triangles;
  info.scene_vertices = h.scene_vertices;
  info.nodes = h.nodes;
  info.fragments = h.fragments;
  info.corners = h.corners;
  info.lineage_steps = h.lineage;
  info.chords = h.chords;
  info.bytes = h.file_bytes;
  info.options = h.parameters;
  info.stats = h.stats;
  return info;
}

}  // namespace

BspTree::BspTree() = default;

std::shared_ptr<const bsp::Tree> engine::build_bsp_tree(const Scene& scene, const BspBuildOptions& options,
                                                        const Progress& progress, MemoryLedger& ledger) {
  bsp::BuildProgress counters;
  bsp::BuildOptions build_options{options, &counters, &ledger};
  return std::make_shared<const bsp::Tree>(engine::run_with_progress(
      progress, counters.cancel, scene.source.string() + ": BSP build", [&] { return bsp::build_tree(scene, build_options); },
      [&] { return std::pair{counters.placed.load(), counters.total.load()}; }));
}

BspTree BspTree::build(const Scene& scene, const BspBuildOptions& options, const Progress& progress) {
  MemoryLedger ledger(options.memory_budget_bytes);
  BspTree out;
  out.tree_ = engine::build_bsp_tree(scene, options, progress, ledger);
  out.scene_triangles_ = scene.triangles.size();
  out.scene_vertices_ = scene.vertices.size();
  return out;
}

BspTree BspTree::load(const std::filesystem::path& path, const Scene& scene) {
  BspTree out;
  out.tree_ = std::make_shared<const bsp::Tree>(bsp::read_bsp_file(path, &scene));
  out.scene_triangles_ = scene.triangles.size();
  out.scene_vertices_ = scene.vertices.size();
  return out;
}

BspTree BspTree::from_bytes(std::span<const std::uint8_t> bytes, const Scene& scene, const std::string& subject) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()), std::ios::binary);
  BspTree out;
  out.tree_ = std::make_shared<const bsp::Tree>(bsp::read_bsp(in, bytes.size(), subject, &scene));
  out.scene_triangles_ = scene.triangles.size();
  out.scene_vertices_ = scene.vertices.size();
  return out;
}

BspInfo BspTree::read_info(const std::filesystem::path& path) { return info_of(bsp::read_bsp_header(path)); }

void BspTree::save(const std::filesystem::path& path) const {
  if (empty()) throw Error(ErrorKind::InvalidArgument, path.string(), "there is no tree to save (an empty BspTree)");
  bsp::write_bsp_file(*tree_, scene_triangles_, scene_vertices_, path);
}

std::vector<std::uint8_t> BspTree::to_bytes() const {
  if (empty()) throw Error(ErrorKind::InvalidArgument, "BspTree", "there is no tree to encode (an empty BspTree)");
  std::ostringstream out(std::ios::binary);
  bsp::write_bsp(*tree_, scene_triangles_, scene_vertices_, out);
  const std::string bytes = std::move(out).str();
  return {bytes.begin(), bytes.end()};
}

BspInfo BspTree::info() const {
  if (empty()) return {};
  const bsp::Tree& t = *tree_;
  BspInfo info;
  info.format_version = bsp::kBspFormatVersion;
  info.scene_hash = t.scene_hash;
  info.scene_triangles = scene_triangles_;
  info.scene_vertices = scene_vertices_;
  info.nodes = t.nodes.size();
  info.fragments = t.fragments.size();
  info.corners = t.corners.size();
  info.lineage_steps = t.lineage.size();
  info.chords = t.chords.size();
  info.bytes = bsp::encoded_bytes(t);
  info.options = t.parameters;
  info.stats = t.stats;
  return info;
}

bool BspTree::matches(const Scene& scene) const {
  return !empty() && scene_triangles_ == scene.triangles.size() && scene_vertices_ == scene.vertices.size() &&
         tree_->scene_hash == scene_content_hash(scene);
}

}  // namespace sightline
