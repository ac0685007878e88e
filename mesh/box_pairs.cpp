// for_each_meeting_pair: Morton order, leaves of up to 16 boxes, a hashed grid of the leaves, and
// 16 x 16 box tests between the leaves that meet.
#include "mesh/box_pairs_p.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <memory>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <vector>

#include "core/morton.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sightline {
namespace {

// Beyond float's range the conversion itself is undefined: the bounds are float's largest or an
// infinity there.
float float_below(double v) {
  constexpr double kLargest = std::numeric_limits<float>::max();
  if (v >= kLargest) return std::numeric_limits<float>::max();
  if (v < -kLargest) return -std::numeric_limits<float>::infinity();
  const float f = static_cast<float>(v);
  return static_cast<double>(f) <= v ? f : std::nextafter(f, -std::numeric_limits<float>::infinity());
}

float float_above(double v) { return -float_below(-v); }

bool boxes_meet(const FloatBox& a, const FloatBox& b) {
  for (int k = 0; k < 3; ++k)
    if (std::max(a.lo[k], b.lo[k]) > std::min(a.hi[k], b.hi[k])) return false;
  return true;
}

FloatBox merged(const FloatBox& a, const FloatBox& b) {
  FloatBox m;
  for (int k = 0; k < 3; ++k) m.lo[k] = std::min(a.lo[k], b.lo[k]), m.hi[k] = std::max(a.hi[k], b.hi[k]);
  return m;
}

double largest_side(const FloatBox& b) {
  return std::max({double(b.hi[0]) - b.lo[0], double(b.hi[1]) - b.lo[1], double(b.hi[2]) - b.lo[2]});
}

// The value below which `fraction` of a sample of the sides lies (0 for an empty sample).
double quantile(std::vector<double> sides, double fraction) {
  if (sides.empty()) return 0.0;
  const auto at = sides.begin() + static_cast<std::ptrdiff_t>(fraction * static_cast<double>(sides.size() - 1));
  std::nth_element(sides.begin(), at, sides.end());
  return *at;
}

// The non-empty boxes in Morton order of their centres on a 1024^3 lattice over [lo, hi]: each
// entry is its Morton code << 32 | its index (an LSD radix sort, 10 bits a pass).
std::vector<std::uint64_t> morton_order(std::span<const FloatBox> boxes, const glm::dvec3& lo, const glm::dvec3& hi) {
  const double side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double scale = side > 0.0 ? 1023.0 / side : 0.0;
  std::vector<std::uint64_t> order;
  order.reserve(boxes.size());
  for (std::uint32_t i = 0; i < boxes.size(); ++i) {
    const FloatBox& b = boxes[i];
    if (is_empty(b)) continue;
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double c = (0.5 * (double(b.lo[k]) + double(b.hi[k])) - lo[k]) * scale;
      code |= spread_10_bits(c <= 0.0 ? 0 : c >= 1023.0 ? 1023 : static_cast<std::uint64_t>(c)) << k;
    }
    order.push_back(code << 32 | i);
  }
  std::vector<std::uint64_t> other(order.size());
  for (int shift = 32; shift < 62; shift += 10) {
    std::vector<std::uint32_t> next(1025, 0);
    for (const std::uint64_t e : order) ++next[((e >> shift) & 1023) + 1];
    for (int d = 0; d < 1024; ++d) next[d + 1] += next[d];
    for (const std::uint64_t e : order) other[next[(e >> shift) & 1023]++] = e;
    order.swap(other);
  }
  return order;
}

// Leaves of up to 16 boxes, consecutive in Morton order, held coordinate by coordinate in blocks
// of 16 slots (unused slots empty), so that one box is tested against a leaf's 16 at once.
constexpr int kLeafSlots = 16;

struct Leaves {
  std::vector<std::uint32_t> id;            // slot -> box index (unused: kNone)
  std::array<std::vector<float>, 3> lo, hi;  // slot -> the box's bounds
  std::vector<FloatBox> box;                // leaf -> the box of its boxes
  std::vector<std::uint8_t> size;           // leaf -> slots used
  static constexpr std::uint32_t kNone = 0xFFFFFFFF;
};

// A leaf ends at 16 boxes, or before a box that would stretch it past `longest_side`: a leaf of
// small boxes stays small where a long one passes by, and a long box is a leaf of its own.
Leaves make_leaves(std::span<const FloatBox> boxes, std::span<const std::uint64_t> order, double longest_side) {
  Leaves leaves;
  leaves.id.reserve(order.size() / 8 * kLeafSlots + kLeafSlots);  // leaves are mostly full
  for (int k = 0; k < 3; ++k) leaves.lo[k].reserve(leaves.id.capacity()), leaves.hi[k].reserve(leaves.id.capacity());
  leaves.box.reserve(order.size() / 8 + 1);
  leaves.size.reserve(order.size() / 8 + 1);
  FloatBox current = kEmptyFloatBox;
  int used = 0;
  const auto close_leaf = [&] {
    if (leaves.size.empty()) return;
    leaves.size.back() = static_cast<std::uint8_t>(used);
    leaves.box.back() = current;
  };
  for (const std::uint64_t e : order) {
    const std::uint32_t i = static_cast<std::uint32_t>(e);
    const FloatBox& b = boxes[i];
    const FloatBox grown = merged(current, b);
    if (leaves.size.empty() || used == kLeafSlots || largest_side(grown) > longest_side) {
      close_leaf();
      leaves.id.resize(leaves.id.size() + kLeafSlots, Leaves::kNone);
      for (int k = 0; k < 3; ++k) {
        leaves.lo[k].resize(leaves.id.size(), std::numeric_limits<float>::infinity());
        leaves.hi[k].resize(leaves.id.size(), -std::numeric_limits<float>::infinity());
      }
      leaves.box.push_back(b);
      leaves.size.push_back(0);
      current = b;
      used = 0;
    } else {
      current = grown;
    }
    const std::size_t slot = leaves.id.size() - kLeafSlots + static_cast<std::size_t>(used++);
    leaves.id[slot] = i;
    for (int k = 0; k < 3; ++k) leaves.lo[k][slot] = b.lo[k], leaves.hi[k][slot] = b.hi[k];
  }
  close_leaf();
  return leaves;
}

// Bit s set when the box in slot `first + s` meets b (closed boxes).
std::uint32_t meeting_slots(const Leaves& leaves, std::size_t first, const FloatBox& b) {
#if defined(__SSE2__)
  std::uint32_t mask = 0;
  for (int q = 0; q < kLeafSlots; q += 4) {
    __m128 meet = _mm_castsi128_ps(_mm_set1_epi32(-1));
    for (int k = 0; k < 3; ++k) {
      const __m128 lo = _mm_loadu_ps(leaves.lo[k].data() + first + q), hi = _mm_loadu_ps(leaves.hi[k].data() + first + q);
      meet = _mm_and_ps(meet, _mm_and_ps(_mm_cmple_ps(lo, _mm_set1_ps(b.hi[k])), _mm_cmpge_ps(hi, _mm_set1_ps(b.lo[k]))));
    }
    mask |= static_cast<std::uint32_t>(_mm_movemask_ps(meet)) << q;
  }
  return mask;
#else
  std::uint32_t mask = 0;
  for (int s = 0; s < kLeafSlots; ++s) {
    bool meet = true;
    for (int k = 0; k < 3; ++k) meet = meet && leaves.lo[k][first + s] <= b.hi[k] && leaves.hi[k][first + s] >= b.lo[k];
    mask |= std::uint32_t{meet} << s;
  }
  return mask;
#endif
}

// The grid of the leaves: cells of side 1 / per_cell from `origin`, at most 2^21 an axis, keyed
// x | y << 21 | z << 42.
struct Grid {
  glm::dvec3 origin{0.0};
  double per_cell = 1.0;  // 1 / the cells' side

  // Every cell decision goes through here, so they all agree however the product rounds.
  std::int64_t coordinate(float value, int k) const {
    const double c = (static_cast<double>(value) - origin[k]) * per_cell;  // truncation is floor for c >= 0
    if (c <= 0.0) return 0;
    if (!(c < double((1 << 21) - 1))) return (1 << 21) - 1;
    return static_cast<std::int64_t>(c);
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) | static_cast<std::uint64_t>(y) << 21 | static_cast<std::uint64_t>(z) << 42;
  }
  template <class Visit>
  void for_each_cell(const FloatBox& b, Visit&& visit) const {
    const std::int64_t x0 = coordinate(b.lo[0], 0), x1 = coordinate(b.hi[0], 0), y0 = coordinate(b.lo[1], 1),
                       y1 = coordinate(b.hi[1], 1), z0 = coordinate(b.lo[2], 2), z1 = coordinate(b.hi[2], 2);
    for (std::int64_t z = z0; z <= z1; ++z)
      for (std::int64_t y = y0; y <= y1; ++y)
        for (std::int64_t x = x0; x <= x1; ++x) visit(key(x, y, z));
  }
  std::uint64_t cells_of(const FloatBox& b) const {
    std::uint64_t count = 1;
    for (int k = 0; k < 3; ++k) count *= static_cast<std::uint64_t>(coordinate(b.hi[k], k) - coordinate(b.lo[k], k) + 1);
    return count;
  }
  // The cell holding the low corner of where two meeting boxes overlap: the one cell in which
  // their pair is tested.
  std::uint64_t home_of(const FloatBox& a, const FloatBox& b) const {
    return key(coordinate(std::max(a.lo[0], b.lo[0]), 0), coordinate(std::max(a.lo[1], b.lo[1]), 1),
               coordinate(std::max(a.lo[2], b.lo[2]), 2));
  }
};

// A cell's bucket among 2^bits: the low bits of its Morton code, so that cells near each other
// share cache lines of the bucket arrays, with the high bits hashed into all but the lowest four,
// so that far blocks of cells with the same low bits (a floor crossing many) spread over the
// buckets in groups of 16 that stay together.
std::uint64_t local_bucket(std::uint64_t cell_key, int bits, std::uint64_t mask) {
  const std::uint64_t morton =
      spread_21_bits(cell_key) | spread_21_bits(cell_key >> 21) << 1 | spread_21_bits(cell_key >> 42) << 2;
  const std::uint64_t high = bits < 64 ? morton >> bits : 0;
  return (morton ^ ((high * 0x9E3779B97F4A7C15ull) >> 20 & ~std::uint64_t{15})) & mask;
}

}  // namespace

FloatBox float_box_around(const glm::dvec3& lo, const glm::dvec3& hi) {
  return {{float_below(lo.x), float_below(lo.y), float_below(lo.z)}, {float_above(hi.x), float_above(hi.y), float_above(hi.z)}};
}

PairSearch for_each_meeting_pair(std::span<const FloatBox> boxes, const glm::dvec3& lo, const glm::dvec3& hi,
                                 const MeetingBoxes& visit) {
  // Leaves in Morton order, each side at most four times what four boxes in five of a sample
  // stay under (a leaf of 16 neighbours on a surface spans about four of them).
  const std::vector<std::uint64_t> order = morton_order(boxes, lo, hi);
  if (order.size() < 2) return PairSearch::Complete;
  const std::size_t stride = std::max<std::size_t>(1, order.size() / 4096);
  std::vector<double> sides;
  for (std::size_t s = 0; s < order.size(); s += stride) sides.push_back(largest_side(boxes[static_cast<std::uint32_t>(order[s])]));
  const Leaves leaves = make_leaves(boxes, order, 4.0 * quantile(sides, 0.8));
  const std::uint32_t leaf_count = static_cast<std::uint32_t>(leaves.box.size());

  // The leaves' grid: cells as wide as three leaves in four (from a sample), grown until a leaf
  // reaches at most 8 on average (leaves of very unequal boxes: CAD's long strips beside fillets).
  const std::size_t leaf_stride = std::max<std::size_t>(1, leaf_count / 4096);
  sides.clear();
  for (std::size_t l = 0; l < leaf_count; l += leaf_stride) sides.push_back(largest_side(leaves.box[l]));
  Grid grid;
  grid.origin = lo;
  grid.per_cell = 1.0 / std::max({quantile(sides, 0.75), std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) * 0x1p-20, 1e-300});
  const auto mean_cells = [&] {
    std::uint64_t cells = 0, count = 0;
    for (std::size_t l = 0; l < leaf_count; l += leaf_stride, ++count) cells += grid.cells_of(leaves.box[l]);
    return static_cast<double>(cells) / static_cast<double>(count);
  };
  for (int grow = 0; grow < 16 && mean_cells() > 8.0; ++grow) grid.per_cell /= 1.5;
  std::uint64_t entry_count = 0;
  for (const FloatBox& b : leaves.box) {
    entry_count += grid.cells_of(b);
    if (entry_count > 64 * std::uint64_t{leaf_count}) return PairSearch::TooMuchWork;
  }

  // Each leaf listed under the bucket of every cell its box reaches (a counting sort, as many
  // buckets as entries), in order. Cells sharing a bucket only cost box tests below.
  int bucket_bits = 1;
  while ((std::uint64_t{1} << bucket_bits) < entry_count) ++bucket_bits;
  const std::uint64_t bucket_mask = (std::uint64_t{1} << bucket_bits) - 1;
  const auto bucket_of = [&](std::uint64_t cell_key) { return static_cast<std::size_t>(local_bucket(cell_key, bucket_bits, bucket_mask)); };
  const std::size_t bucket_count = std::size_t{1} << bucket_bits;
  std::vector<std::uint32_t> start(bucket_count + 1, 0);
  for (const FloatBox& b : leaves.box) grid.for_each_cell(b, [&](std::uint64_t c) { ++start[bucket_of(c)]; });
  std::uint64_t pair_work = 0;  // leaf pairs scanned below, each up to 16 x 16 box tests
  for (std::size_t b = 0; b < bucket_count; ++b) pair_work += std::uint64_t{start[b]} * start[b] / 2;
  if (pair_work > 256 * std::uint64_t{leaf_count} + 1000000) return PairSearch::TooMuchWork;
  for (std::size_t b = 1; b <= bucket_count; ++b) start[b] += start[b - 1];  // start[b]: the end of bucket b
  std::vector<std::uint32_t> entries(entry_count);
  for (std::uint32_t l = leaf_count; l-- > 0;)
    grid.for_each_cell(leaves.box[l], [&](std::uint64_t c) { entries[--start[bucket_of(c)]] = l; });  // now its beginning

  // Each leaf against itself and against the leaves after it that meet it in their home cell;
  // each of its boxes against the other leaf's sixteen at once.
  std::atomic<bool> stopped{false};
  tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, leaf_count, 64), [&](const tbb::blocked_range<std::uint32_t>& block) {
    std::vector<std::uint32_t> meeting_leaves, partners;
    const auto box_at = [&](std::size_t slot) {
      return FloatBox{{leaves.lo[0][slot], leaves.lo[1][slot], leaves.lo[2][slot]},
                      {leaves.hi[0][slot], leaves.hi[1][slot], leaves.hi[2][slot]}};
    };
    // Partners from the slots `first + bit` of mask.
    const auto add = [&](std::size_t first, std::uint32_t mask) {
      for (; mask; mask &= mask - 1) partners.push_back(leaves.id[first + static_cast<std::size_t>(std::countr_zero(mask))]);
    };
    for (std::uint32_t a = block.begin(); a != block.end() && !stopped.load(std::memory_order_relaxed); ++a) {
      const FloatBox& leaf_a = leaves.box[a];
      meeting_leaves.clear();
      grid.for_each_cell(leaf_a, [&](std::uint64_t c) {
        const std::size_t bucket = bucket_of(c);
        const std::uint32_t* end = entries.data() + start[bucket + 1];
        for (const std::uint32_t* pb = std::upper_bound(static_cast<const std::uint32_t*>(entries.data() + start[bucket]), end, a);
             pb != end; ++pb)
          if (boxes_meet(leaf_a, leaves.box[*pb]) && grid.home_of(leaf_a, leaves.box[*pb]) == c) meeting_leaves.push_back(*pb);
      });
      // Each box's partners from every leaf at once: one call a box.
      const std::size_t first_a = std::size_t{a} * kLeafSlots, end_a = first_a + leaves.size[a];
      for (std::size_t s = first_a; s < end_a; ++s) {
        const FloatBox box = box_at(s);
        partners.clear();
        add(first_a, meeting_slots(leaves, first_a, box) & ~((std::uint32_t{2} << (s - first_a)) - 1));  // the leaf's later slots
        for (const std::uint32_t b : meeting_leaves) add(std::size_t{b} * kLeafSlots, meeting_slots(leaves, std::size_t{b} * kLeafSlots, box));
        if (!partners.empty() && !visit(leaves.id[s], partners)) stopped.store(true, std::memory_order_relaxed);
      }
    }
  });
  return stopped.load() ? PairSearch::Stopped : PairSearch::Complete;
}

}  // namespace sightline
