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
#include <unordered_map>

#include "bsp/build_tree.hpp"
#include "bsp/hull_support.hpp"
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
  // A child holding all but 1/kLopsided of its parent's fragments, and at least kPeelMinimum, is
  // the mark of a convex stretch: its hull-face triangles are placed as a chain at once (peel).
  static constexpr std::size_t kLopsided = 32;
  static constexpr std::size_t kPeelMinimum = 64;

  TreeBuilder(const Scene& scene, const BuildOptions& options) : scene_(scene), options_(options) {}

  Tree build() {
    const auto start = StageClock::now();
    const BspBuildOptions& p = options_.parameters;
    const std::string subject = scene_.source.string();
    if (p.candidates == 0) throw Error(ErrorKind::InvalidArgument, subject, "BSP build: BspBuildOptions::candidates must be at least 1");
    if (scene_.triangles.size() >= kMaxTriangles)
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("BSP build: {} triangles; a BSP file holds at most {}", scene_.triangles.size(), kMaxTriangles - 1));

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
    // Peel only sets smaller than this: half of the last set peeled on the way down, so the hulls
    // along one path cost a geometric series.
    std::size_t peel_below = std::numeric_limits<std::size_t>::max();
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
        if (child.fragments.empty()) continue;  // wholly peeled into a chain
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
    const std::array<std::size_t, 2> sizes{child[0].fragments.size(), child[1].fragments.size()};
    for (int side = 0; side < 2; ++side) {
      if (child[side].fragments.empty()) continue;
      child[side].parent = node_index;
      child[side].side = side;
      child[side].seed = child_seed(item.seed, side);
      child[side].depth = item.depth + 1;
      child[side].peel_below = item.peel_below;
      const std::size_t size = sizes[side], other = sizes[1 - side];
      if (Kernel::kExact && options_.peel_convex && size >= kPeelMinimum && size < item.peel_below && other * kLopsided <= size)
        peel(child[side], children, stats);
      children.push_back(std::move(child[side]));
    }
  }

  static constexpr std::size_t kCapVertices = 8;      // hull vertices a cap may have
  static constexpr std::size_t kCapFragments = 16;    // fragments a cap-side child may hold
  static constexpr std::size_t kInsidePoints = 64;    // points inside the hull worth testing per plane
  static constexpr int kCapPasses = 8;               // passes over the set while caps place something

  // Whether a few planes of the set, drawn at random, each leave nearly all of a sample of it on
  // one side: a few hundred exact tests that spare a bumpy surface (where one lopsided plane is
  // chance) the hull. A plane of a rounded, tessellated sphere may cut the few triangles around
  // one vertex (1% of a small one), a plane of a bumpy surface a good part of it.
  static constexpr std::size_t kConvexProbes = 8, kConvexSample = 64, kProbeMinority = 8;
  bool looks_convex(const WorkItem& item, KernelStats& stats) const {
    const std::size_t n = item.fragments.size();
    NodeRandom random{item.seed ^ 0x5851F42D4C957F2Dull};
    boost::container::small_vector<int, 16> sides;
    for (std::size_t probe = 0; probe < kConvexProbes; ++probe) {
      const SplitterPlane s = geometry_.splitter(pools_.fragments[item.fragments[random.below(n)]].triangle);
      std::size_t counts[4] = {0, 0, 0, 0};  // by Side
      for (std::size_t k = 0; k < kConvexSample; ++k) {
        const BuildFragment& f = pools_.fragments[item.fragments[random.below(n)]];
        sides.resize(f.corners.size());
        ++counts[static_cast<int>(classify(s, f, sides.data(), stats))];
      }
      const std::size_t minority = std::min(counts[static_cast<int>(Side::Front)], counts[static_cast<int>(Side::Back)]) +
                                   counts[static_cast<int>(Side::Straddling)];
      if (minority * kProbeMinority > kConvexSample) return false;
    }
    return true;
  }

  // On a convex set every auto-partition plane leaves all the other fragments on one side, and
  // building one node per plane, each partitioning the rest again, is quadratic. Peeling places
  // such planes as a chain at once, each node with the rest of the set on one side, using the
  // convex hull of the set's triangles (every fragment lies in its triangle):
  // - a whole triangle whose plane supports the hull has the whole set on one side: one node per
  //   hull face (its triangles coplanar), the rest on the hull side;
  // - a whole triangle whose plane leaves only a small cap of the hull on its other side (the
  //   rounded, slightly concave quads of a tessellated sphere) has there only the fragments of
  //   triangles with a vertex in that cap: the cap's hull vertices (a walk on the hull) and the
  //   set's few points inside the hull, tested one by one. When those fragments lie wholly on the
  //   cap side, the node takes them as its cap-side child, built as usual, and the rest goes on.
  // What is left (the dents of a nearly convex set, what lies inside) is built as usual below the
  // chain. The planes are auto-partition planes still and every side is decided exactly, so the
  // tree is the same kind of tree, found in about O(n log n) instead of O(n^2).
  // Replaces `item` by what is left below the chain (possibly nothing); cap-side subtrees are
  // appended to `children`.
  void peel(WorkItem& item, std::vector<WorkItem>& children, KernelStats& stats) {
    const std::size_t n = item.fragments.size();
    item.peel_below = n / 2;
    if (!looks_convex(item, stats)) return;
    // The set's distinct points, and for each the fragments whose triangle has it as a corner.
    std::unordered_map<glm::dvec3, std::uint32_t, PointKeyHash> point_of;
    std::vector<glm::dvec3> points;
    std::vector<std::uint32_t> incidence_start, incidence;
    std::vector<std::array<std::uint32_t, 3>> corner_points(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Triangle& tri = scene_.triangles[pools_.fragments[item.fragments[i]].triangle];
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3& p = scene_.vertices[tri[k]];
        const auto [it, fresh] = point_of.emplace(p, static_cast<std::uint32_t>(points.size()));
        if (fresh) points.push_back(p);
        corner_points[i][k] = it->second;
      }
    }
    incidence_start.assign(points.size() + 1, 0);
    for (const auto& c : corner_points)
      for (const std::uint32_t q : c) ++incidence_start[q + 1];
    for (std::size_t q = 0; q < points.size(); ++q) incidence_start[q + 1] += incidence_start[q];
    incidence.resize(incidence_start.back());
    {
      std::vector<std::uint32_t> fill(incidence_start.begin(), incidence_start.end() - 1);
      for (std::uint32_t i = 0; i < n; ++i)
        for (const std::uint32_t q : corner_points[i]) incidence[fill[q]++] = i;
    }
    const ConvexHull hull(points);
    if (!hull.three_dimensional()) return;
    std::vector<glm::dvec3> inside;
    for (const glm::dvec3& p : points)
      if (!hull.is_vertex(p)) inside.push_back(p);
    const bool caps = inside.size() <= kInsidePoints;

    const auto corners_of = [&](std::size_t i) {
      const Triangle& tri = scene_.triangles[pools_.fragments[item.fragments[i]].triangle];
      return PointTriangle{scene_.vertices[tri[0]], scene_.vertices[tri[1]], scene_.vertices[tri[2]]};
    };
    // Whole fragments on a hull face, by face, in list order.
    std::vector<HullSupport> support(n);
    std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> face_members;
    for (std::size_t i = 0; i < n; ++i) {
      if (pools_.fragments[item.fragments[i]].lineage != kNone) continue;
      support[i] = hull.support(corners_of(i));
      if (support[i].group != HullSupport::kNotOnHull) face_members[support[i].group].push_back(static_cast<std::uint32_t>(i));
    }

    std::vector<std::uint8_t> taken(n, 0);
    std::uint32_t parent = item.parent;
    int parent_side = item.side;
    std::uint32_t chained = 0;
    const auto add_node = [&](std::vector<std::uint32_t> members, int rest_side) {
      BuildNode node;
      node.splitter = pools_.fragments[item.fragments[members.front()]].triangle;
      node.depth = item.depth++;
      for (const std::uint32_t i : members) {
        node.coplanar.push_back(item.fragments[i]);
        taken[i] = 1;
      }
      if (options_.progress) options_.progress->placed += node.coplanar.size();
      const auto index = static_cast<std::uint32_t>(pools_.nodes.push_back(std::move(node)) - pools_.nodes.begin());
      if (parent == kNone)
        pools_.root = index;
      else
        pools_.nodes[parent].child[static_cast<std::size_t>(parent_side)] = index;
      parent = index;
      parent_side = rest_side > 0 ? 1 : 0;
      ++chained;
      return index;
    };
    std::vector<glm::dvec3> cap;
    std::vector<std::uint32_t> cap_members;
    boost::container::small_vector<int, 16> sides;
    // Hull faces first: once they are placed, a cap holds little besides its own triangles.
    for (std::size_t i = 0; i < n; ++i) {
      if (taken[i] || support[i].group == HullSupport::kNotOnHull) continue;
      std::vector<std::uint32_t> members;
      for (const std::uint32_t m : face_members[support[i].group])
        if (!taken[m]) members.push_back(m);
      add_node(std::move(members), support[i].rest_side);
    }
    // Then caps, pass after pass while they place something (each taken triangle leaves the caps
    // of its neighbours).
    for (int pass = 0; caps && pass < kCapPasses; ++pass) {
      const std::uint32_t before = chained;
      for (std::size_t i = 0; i < n; ++i) {
        if (taken[i] || pools_.fragments[item.fragments[i]].lineage != kNone) continue;
        // A small cap on one side of the plane: its fragments must lie wholly on that side.
        const PointTriangle t = corners_of(i);
        int cap_side = +1;
        if (!hull.vertices_beyond(t, cap_side, kCapVertices, cap)) {
          cap_side = -1;
          if (!hull.vertices_beyond(t, cap_side, kCapVertices, cap)) continue;
        }
        for (const glm::dvec3& p : inside)
          if (orient3d(t[0], t[1], t[2], p, &stats.predicates) == cap_side) cap.push_back(p);
        // In the order of the set's points, not the walk's (the hull's numbering is CGAL's affair),
        // so that the tests made and counted do not depend on it.
        std::sort(cap.begin(), cap.end(), [&](const glm::dvec3& a, const glm::dvec3& b) { return point_of.at(a) < point_of.at(b); });
        cap_members.clear();
        bool usable = true;
        for (const glm::dvec3& p : cap) {
          const std::uint32_t q = point_of.at(p);
          for (std::uint32_t k = incidence_start[q]; k < incidence_start[q + 1] && usable; ++k) {
            const std::uint32_t j = incidence[k];
            if (j == i || taken[j] || std::find(cap_members.begin(), cap_members.end(), j) != cap_members.end()) continue;
            cap_members.push_back(j);
            usable = cap_members.size() <= kCapFragments;
          }
        }
        std::sort(cap_members.begin(), cap_members.end());  // list order
        const SplitterPlane s = geometry_.splitter(pools_.fragments[item.fragments[i]].triangle);
        for (std::size_t k = 0; k < cap_members.size() && usable; ++k) {
          const BuildFragment& f = pools_.fragments[item.fragments[cap_members[k]]];
          sides.resize(f.corners.size());
          const Side side = classify(s, f, sides.data(), stats);
          usable = side == Side::Coplanar || side == (cap_side > 0 ? Side::Front : Side::Back);
        }
        if (!usable) continue;
        const std::uint32_t node = add_node({static_cast<std::uint32_t>(i)}, -cap_side);
        if (cap_members.empty()) continue;
        WorkItem child;
        for (const std::uint32_t j : cap_members) {
          child.fragments.push_back(item.fragments[j]);
          taken[j] = 1;
        }
        child.parent = node;
        child.side = cap_side > 0 ? 1 : 0;
        child.seed = child_seed(item.seed ^ chained, child.side);
        child.depth = item.depth;
        child.peel_below = 0;
        children.push_back(std::move(child));
      }
      if (chained == before) break;
    }
    if (chained == 0) return;
    std::vector<std::uint32_t> rest;
    for (std::size_t i = 0; i < n; ++i)
      if (!taken[i]) rest.push_back(item.fragments[i]);
    item.fragments = std::move(rest);
    item.parent = parent;
    item.side = parent_side;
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
      throw Error(ErrorKind::BudgetExceeded, scene_.source.string(),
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
