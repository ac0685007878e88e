// Private to bsp/: the build driver, written once for both kernels (build_tree.cpp instantiates
// the exact one, build_baseline.cpp the plain-double benchmark baseline).
//
// Work items are (fragment list, parent node, side, seed); a task builds its items depth first
// with an explicit stack (no recursion depth limit) and hands subtrees of kParallelGrain fragments
// or more to the task group. Fragments live in a shared pool and lists hold indices, so a
// fragment is moved only when it is cut.
#pragma once

#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include <chrono>
#include <cstdlib>
#include <fmt/format.h>
#include <memory>
#include <mutex>

#include "bsp/build_tree.hpp"
#include "bsp/split_fragment_p.hpp"
#include "core/clock.hpp"
#include "core/invariant.hpp"

namespace sightline::bsp::detail {

// Nodes and lists are numbered canonically from the pools (build_finalize.cpp).
Tree finalize_tree(const Scene& scene, BuildPools& pools, BspBuildStats stats);

// Exactly collinear triangles get no plane and no fragment; the others get their apex point.
void prepare_triangles(const Scene& scene, BuildGeometry& geometry, std::vector<std::uint8_t>& degenerate);

// SplitMix64 (Steele, Lea and Flood 2014): a tiny, well-mixed stream per node.
struct NodeRandom {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

inline std::uint64_t child_seed(std::uint64_t seed, int side) {
  NodeRandom r{seed ^ (side ? 0xA0761D6478BD642Full : 0xE7037ED1A0B428DBull)};
  return r.next();
}

enum class Side { Front, Back, Coplanar, Straddling };

template <class Kernel>
class TreeBuilder {
 public:
  static constexpr std::size_t kParallelGrain = 2048;  // fragments in a subtree worth its own task
  static constexpr std::size_t kScoreSample = 48;      // fragments a candidate is scored on, at least
  static constexpr double kSampleScale = 16.0;          // ... and 16 sqrt(n) of the node's n
  static constexpr std::int64_t kSplitWeight = 8;
  // Small scenes may split quadratically (100 random triangles: 5000 fragments) without harm.
  static constexpr std::uint64_t kFragmentSlack = 10000;
  // What one fragment costs while building and in the tree (its build record with four corners,
  // the tree's fragment and corners, a lineage step and a chord), and the ledger's block.
  static constexpr std::uint64_t kBytesPerFragment =
      sizeof(BuildFragment) + sizeof(Fragment) + 4 * sizeof(FragmentCorner) + sizeof(LineageStep) + sizeof(Chord);
  static constexpr std::uint64_t kLedgerBlock = 4096;

  TreeBuilder(const Scene& scene, const BuildOptions& options) : scene_(scene), options_(options) {}

  Tree build() {
    const auto start = StageClock::now();
    const BspBuildOptions& p = options_.parameters;
    const std::string subject = scene_.source.string();
    if (p.candidates == 0) throw Error(subject, "BSP build: BspBuildOptions::candidates must be at least 1");
    if (scene_.triangles.size() >= kMaxTriangles)
      throw Error(subject, fmt::format("BSP build: {} triangles; a BSP file holds at most {}", scene_.triangles.size(),
                                       kMaxTriangles - 1));

    // Triangles: apex points, degenerate ones left out; one fragment per usable triangle.
    geometry_.scene = &scene_;
    std::vector<std::uint8_t> degenerate;
    prepare_triangles(scene_, geometry_, degenerate);
    BspBuildStats stats;
    stats.input_triangles = scene_.triangles.size();
    WorkItem root;
    root.seed = NodeRandom{p.seed}.next();
    for (std::uint32_t t = 0; t < scene_.triangles.size(); ++t) {
      if (degenerate[t]) {
        ++stats.degenerate_triangles;
        continue;
      }
      BuildFragment f;
      f.triangle = t;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t v = scene_.triangles[t][i];
        f.corners.push_back({scene_.vertices[v], 0.0f, v, PlaneRef::make(t, static_cast<PlaneKind>(i))});
      }
      root.fragments.push_back(static_cast<std::uint32_t>(pools_.fragments.size()));
      pools_.fragments.push_back(std::move(f));
    }
    const std::uint64_t usable = root.fragments.size();
    fragment_limit_ = static_cast<std::uint64_t>(p.max_fragment_ratio * static_cast<double>(usable)) + kFragmentSlack;
    fragment_limit_ = std::min<std::uint64_t>(fragment_limit_, kNone - 1);
    fragment_count_ = usable;
    if (options_.ledger)
      options_.ledger->reserve((usable + kLedgerBlock) * kBytesPerFragment + scene_.triangles.size() * sizeof(glm::dvec3),
                               fmt::format("the BSP build of {} triangles", usable), subject);
    if (options_.progress) options_.progress->total = usable;

    // Build: every task runs to completion without waiting, so nested spawning cannot pile up stacks.
    if (!root.fragments.empty()) {
      group_.run([this, item = std::make_shared<WorkItem>(std::move(root))] { process(std::move(*item)); });
      group_.wait();
    }
    if (cancelled()) throw Cancelled(subject + ": BSP build");
    stats.splits = splits_;
    stats.predicates = totals_.predicates;
    stats.score_estimates = totals_.estimates;
    stats.constructions = totals_.constructions;
    stats.threads = static_cast<std::uint32_t>(
        std::min<std::size_t>(static_cast<std::size_t>(tbb::this_task_arena::max_concurrency()),
                              tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism)));
    Tree tree = finalize_tree(scene_, pools_, stats);
    tree.parameters = p;
    tree.stats.build_ms = elapsed_ms(start);
    return tree;
  }

  std::uint64_t lost_fragments() const { return totals_.lost_fragments; }

 private:
  bool cancelled() const { return options_.progress && options_.progress->cancel.load(std::memory_order_relaxed); }

  struct WorkItem {
    std::vector<std::uint32_t> fragments;
    std::uint32_t parent = kNone;
    int side = 0;
    std::uint64_t seed = 0;
    std::uint32_t depth = 1;
  };

  void process(WorkItem first) {
    KernelStats stats;
    std::uint64_t splits = 0;
    std::vector<WorkItem> stack;
    stack.push_back(std::move(first));
    std::vector<WorkItem> children;
    while (!stack.empty() && !cancelled()) {
      WorkItem item = std::move(stack.back());
      stack.pop_back();
      children.clear();
      build_node(item, children, stats, splits);
      for (WorkItem& child : children) {
        if (child.fragments.size() >= kParallelGrain)
          group_.run([this, c = std::make_shared<WorkItem>(std::move(child))] { process(std::move(*c)); });
        else
          stack.push_back(std::move(child));
      }
    }
    const std::lock_guard lock(totals_mutex_);
    totals_.predicates += stats.predicates;
    totals_.estimates += stats.estimates;
    totals_.constructions += stats.constructions;
    totals_.lost_fragments += stats.lost_fragments;
    splits_ += splits;
  }

  // Sides of every corner of f, exactly (the partition).
  Side classify(const SplitterPlane& s, const BuildFragment& f, int* sides, KernelStats& stats) const {
    if (f.triangle == s.triangle) return Side::Coplanar;
    bool positive = false, negative = false;
    for (std::size_t k = 0; k < f.corners.size(); ++k) {
      sides[k] = Kernel::side(geometry_, s, f, k, stats);
      positive |= sides[k] > 0;
      negative |= sides[k] < 0;
    }
    if (positive && negative) return Side::Straddling;
    return positive ? Side::Front : negative ? Side::Back : Side::Coplanar;
  }

  // The estimated side of a sampled fragment (corners [first, last) of the sample), stopping at
  // the first sign of straddling.
  Side estimate(const SplitterPlane& s, const std::vector<SampleCorner>& corners, std::size_t first, std::size_t last,
                KernelStats& stats) const {
    if (corners[first].triangle == s.triangle) return Side::Coplanar;
    bool positive = false, negative = false;
    for (std::size_t k = first; k < last; ++k) {
      const int side = Kernel::estimate(geometry_, s, corners[k], stats);
      positive |= side > 0;
      negative |= side < 0;
      if (positive && negative) return Side::Straddling;
    }
    return positive ? Side::Front : negative ? Side::Back : Side::Coplanar;
  }

  // K random candidates, each scored on the same sample of the node's fragments (all of them up to
  // 256, else 16 sqrt(n): the top of the tree, where a plane cuts through everything, deserves the
  // closer look). A candidate is dropped as soon as its score cannot beat the best so far.
  // Returns the winner's position in the node's list (the first of equal scores).
  std::size_t choose_splitter(const WorkItem& item, NodeRandom& random, KernelStats& stats) const {
    const std::vector<std::uint32_t>& list = item.fragments;
    const std::size_t n = list.size();
    const std::size_t k = std::min<std::size_t>(options_.parameters.candidates, n);
    std::vector<std::size_t> candidates;
    while (candidates.size() < k) candidates.push_back(random.below(n));
    if (k == 1 || n == 1) return candidates[0];
    const auto sample_size = std::max(kScoreSample, static_cast<std::size_t>(kSampleScale * std::sqrt(static_cast<double>(n))));
    std::vector<std::size_t> sample;
    if (n <= sample_size) {
      for (std::size_t i = 0; i < n; ++i) sample.push_back(i);
    } else {
      for (std::size_t i = 0; i < sample_size; ++i) sample.push_back(random.below(n));
    }
    // The sample's corners, copied once and scanned by every candidate.
    std::vector<SampleCorner> corners;
    std::vector<std::size_t> starts;
    for (const std::size_t j : sample) {
      const BuildFragment& f = pools_.fragments[list[j]];
      starts.push_back(corners.size());
      const std::size_t m = f.corners.size();
      for (std::size_t q = 0; q < m; ++q) {
        const BuildCorner& c = f.corners[q];
        corners.push_back({c.point, c.radius, c.input, f.triangle, f.corners[(q + m - 1) % m].edge, c.edge});
      }
    }
    starts.push_back(corners.size());
    std::size_t winner = candidates[0];
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const std::size_t c = candidates[i];
      if (std::find(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(i), c) !=
          candidates.begin() + static_cast<std::ptrdiff_t>(i))
        continue;  // drawn twice
      const SplitterPlane s = geometry_.splitter(pools_.fragments[list[c]].triangle);
      std::int64_t front = 0, back = 0, straddling = 0;
      bool dropped = false;
      for (std::size_t j = 0; j < sample.size() && !dropped; ++j) {
        switch (estimate(s, corners, starts[j], starts[j + 1], stats)) {
          case Side::Front: ++front; break;
          case Side::Back: ++back; break;
          case Side::Straddling: ++straddling; break;
          case Side::Coplanar: break;
        }
        // The final score is at least this, whatever the remaining samples do.
        const auto remaining = static_cast<std::int64_t>(sample.size() - j - 1);
        dropped = kSplitWeight * straddling + std::max<std::int64_t>(0, std::abs(front - back) - remaining) >= best;
      }
      const std::int64_t score = kSplitWeight * straddling + std::abs(front - back);
      if (!dropped && score < best) {
        best = score;
        winner = c;
      }
    }
    return winner;
  }

  void build_node(WorkItem& item, std::vector<WorkItem>& children, KernelStats& stats, std::uint64_t& splits) {
    // Choose the plane.
    NodeRandom random{item.seed};
    const std::size_t chosen = choose_splitter(item, random, stats);
    const SplitterPlane s = geometry_.splitter(pools_.fragments[item.fragments[chosen]].triangle);

    // Partition the fragments: behind, in front, in the plane, or cut in two.
    BuildNode node;
    node.splitter = s.triangle;
    node.depth = item.depth;
    std::array<WorkItem, 2> child;  // [0] back, [1] front
    boost::container::small_vector<int, 16> sides;
    for (const std::uint32_t index : item.fragments) {
      BuildFragment& f = pools_.fragments[index];
      sides.resize(f.corners.size());
      switch (classify(s, f, sides.data(), stats)) {
        case Side::Coplanar: node.coplanar.push_back(index); break;
        case Side::Straddling: split(s, index, sides, child, stats, splits); break;
        case Side::Front: child[1].fragments.push_back(index); break;
        case Side::Back: child[0].fragments.push_back(index); break;
      }
    }
    // Link the node and queue its children.
    const auto node_index = static_cast<std::uint32_t>(pools_.nodes.push_back(std::move(node)) - pools_.nodes.begin());
    if (item.parent == kNone)
      pools_.root = node_index;
    else
      pools_.nodes[item.parent].child[static_cast<std::size_t>(item.side)] = node_index;
    if (options_.progress) options_.progress->placed += pools_.nodes[node_index].coplanar.size();
    for (int side = 0; side < 2; ++side) {
      if (child[side].fragments.empty()) continue;
      child[side].parent = node_index;
      child[side].side = side;
      child[side].seed = child_seed(item.seed, side);
      child[side].depth = item.depth + 1;
      children.push_back(std::move(child[side]));
    }
  }

  void split(const SplitterPlane& s, std::uint32_t index, const boost::container::small_vector<int, 16>& sides,
             std::array<WorkItem, 2>& child, KernelStats& stats, std::uint64_t& splits) {
    BuildFragment& f = pools_.fragments[index];
    BuildFragment front, back;
    Chord chord;
    if (!split_fragment<Kernel>(geometry_, s, f, std::span<const int>(sides.data(), sides.size()), front, back, chord, stats)) {
      SL_CHECK(!Kernel::kExact);  // exact decisions always give two proper pieces
      ++stats.lost_fragments;
      child[1].fragments.push_back(index);
      return;
    }
    // Record the cut in both lineages.
    const auto chord_index = static_cast<std::uint32_t>(pools_.chords.push_back(chord) - pools_.chords.begin());
    front.lineage = static_cast<std::uint32_t>(pools_.steps.push_back({f.lineage, chord_index, true}) - pools_.steps.begin());
    back.lineage = static_cast<std::uint32_t>(pools_.steps.push_back({f.lineage, chord_index, false}) - pools_.steps.begin());
    f = std::move(front);  // the front piece takes the fragment's slot
    const auto back_index = static_cast<std::uint32_t>(pools_.fragments.push_back(std::move(back)) - pools_.fragments.begin());
    child[0].fragments.push_back(back_index);
    child[1].fragments.push_back(index);
    ++splits;
    if (options_.progress) ++options_.progress->total;
    // The count only grows, so whether it ever passes the limit does not depend on scheduling.
    if (fragment_count_.fetch_add(1) + 1 > fragment_limit_)
      throw Error(scene_.source.string(),
                  fmt::format("BSP build: fragment explosion: more than {} fragments (ratio limit {} to the input "
                              "triangles); try another seed, more candidates or a higher max_fragment_ratio "
                              "(BspBuildOptions)",
                              fragment_limit_, options_.parameters.max_fragment_ratio));
    // Fragments are counted in the ledger a block at a time, as the count crosses each block.
    if (options_.ledger && (fragment_count_.load() % kLedgerBlock) == 0)
      options_.ledger->reserve(kLedgerBlock * kBytesPerFragment,
                               fmt::format("the BSP build's fragments (past {})", fragment_count_.load()),
                               scene_.source.string());
  }

  const Scene& scene_;
  const BuildOptions& options_;
  BuildGeometry geometry_;
  BuildPools pools_;
  tbb::task_group group_;
  std::atomic<std::uint64_t> fragment_count_{0};
  std::uint64_t fragment_limit_ = 0;
  std::mutex totals_mutex_;
  KernelStats totals_;
  std::uint64_t splits_ = 0;
};

}  // namespace sightline::bsp::detail
