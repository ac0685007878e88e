#include "raster/depth_sort.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <limits>
#include <list>

#include "core/invariant.hpp"
#include "core/clock.hpp"
#include "core/clip_half_space.hpp"
#include "raster/render_zbuffer.hpp"
#include "core/shading.hpp"

namespace sightline::raster {
namespace {

// The counter of proof `test` (proof_p_cannot_hide_q's 1..6, in the order the tests are tried).
std::uint64_t& proof_counter(DepthSortProofs& proofs, int test) {
  switch (test) {
    case 1: return proofs.depth;
    case 2: return proofs.bounds;
    case 3: return proofs.behind_plane;
    case 4: return proofs.in_front_of_plane;
    case 5: return proofs.projections_disjoint;
    default: return proofs.behind_over_overlap;
  }
}

using Clock = StageClock;

struct Item {
  std::size_t polygon = 0;
  double zmin = 0.0, zmax = 0.0;                 // view depth range
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;  // projected bounding box (NDC)
  int eye_side = 0;                              // side of the plane the viewer is on (viewer_side)
  bool moved = false;                            // moved in front once already
  // Its vertices were computed (split or near clipping): rounded, they lie a hair off the plane.
  bool rounded = false;
  glm::dvec3 normal{0.0};      // of the supporting plane, in double (a filter for same_plane)
  double normal_error = 0.0;   // a bound on the rounding error of `normal`
};

class DepthSorter {
 public:
  DepthSorter(std::vector<ViewPolygon>& polygons, const ViewTransform& view, DepthSortStats& stats,
              std::uint64_t max_pair_tests)
      : polygons_(polygons), view_(view), stats_(stats), max_pair_tests_(max_pair_tests) {}

  std::vector<std::size_t> run();

 private:
  Item make_item(std::size_t polygon);
  int side(const Item& plane_of, const glm::dvec3& p) {
    const auto& pl = polygons_[plane_of.polygon].plane;
    return orient3d(pl[0], pl[1], pl[2], p, &stats_.orient);
  }
  // The side of the item's plane the rays come from: the eye's, or for an orthographic view the
  // side -forward points to.
  int viewer_side(const Item& plane_of) {
    const auto& pl = polygons_[plane_of.polygon].plane;
    return view_.orthographic ? orient3d_direction(pl[0], pl[1], pl[2], -view_.forward, &stats_.orient)
                              : orient3d(pl[0], pl[1], pl[2], view_.eye, &stats_.orient);
  }
  // The side of q on the plane through edge ab and the viewer (the eye, or for an orthographic view
  // the direction of the rays): a plane of rays, so its two sides project to two half-planes.
  int ray_plane_side(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& q) {
    return view_.orthographic ? orient3d_direction(a, b, q, view_.forward, &stats_.orient)
                              : orient3d(view_.eye, a, b, q, &stats_.orient);
  }
  const std::vector<glm::dvec3>& vertices(const Item& item) const { return polygons_[item.polygon].vertices; }
  bool wholly_behind(const Item& p, const Item& q);    // p on the far side of q's plane (or on it)
  bool wholly_in_front(const Item& q, const Item& p);  // q on the eye's side of p's plane (or on it)
  bool separated_by_edge_of(const Item& owner, const Item& other);
  int proof_p_cannot_hide_q(const Item& p, const Item& q);
  bool behind_over_overlap(const Item& p, const Item& q);
  bool straddles(const Item& x, const Item& plane_of);
  // Whether the two polygons lie in one plane (exact). A polygon lies exactly in its supporting
  // plane, so it is on a coplanar polygon's plane whatever its rounded vertices say.
  bool same_plane(const Item& a, const Item& b);
  bool rounded_in_plane_of(const Item& x, const Item& plane_of) { return x.rounded && same_plane(x, plane_of); }
  // The side of plane_of's plane x was cut to, or 0 when x was not cut by it: a piece's crossing
  // vertices are rounded and may test a hair off the plane that cut it.
  int cut_side(const Item& x, const Item& plane_of) const {
    const std::uint32_t plane_id = polygons_[plane_of.polygon].id;
    for (const Cut& cut : polygons_[x.polygon].cuts)
      if (cut.plane_owner == plane_id) return cut.side;
    return 0;
  }
  // Splits x by the plane through pl (owned by triangle plane_owner); returns the new items, the
  // piece on the plane's positive side first.
  std::vector<std::size_t> split(const Item& x, std::array<glm::dvec3, 3> pl, std::uint32_t plane_owner);
  // Which polygon to split by which other's plane to break the conflict between P and Q
  // (SIZE_MAX when none straddles: the polygons only touch).
  std::pair<std::size_t, std::size_t> choose_split(std::size_t p, std::size_t q);
  void insert_sorted(std::size_t item);
  // Takes an item out of the pending stack or the sorted list. The stack is a chain (each entry
  // must be painted before the one below it), which is what makes a marked polygon's return a
  // cycle; so when a split takes an entry from the middle, the entries above it go back to the
  // sorted list unmarked, and the stack that stays is still a chain.
  void remove_unpainted(std::size_t item);

  std::vector<ViewPolygon>& polygons_;
  const ViewTransform& view_;
  DepthSortStats& stats_;
  std::uint64_t max_pair_tests_;
  std::vector<Item> items_;
  std::list<std::size_t> sorted_;    // not yet painted, farthest zmax first
  std::vector<std::size_t> pending_;  // moved in front: the top is painted next
};

Item DepthSorter::make_item(std::size_t polygon) {
  Item item;
  item.polygon = polygon;
  item.zmin = std::numeric_limits<double>::infinity();
  item.zmax = -item.zmin;
  item.x0 = item.y0 = item.zmin;
  item.x1 = item.y1 = item.zmax;
  for (const glm::dvec3& v : polygons_[polygon].vertices) {
    const ClipPoint c = view_.to_clip(v);
    item.zmin = std::min(item.zmin, c.depth);
    item.zmax = std::max(item.zmax, c.depth);
    item.x0 = std::min(item.x0, c.x / c.w);
    item.x1 = std::max(item.x1, c.x / c.w);
    item.y0 = std::min(item.y0, c.y / c.w);
    item.y1 = std::max(item.y1, c.y / c.w);
  }
  item.eye_side = viewer_side(item);
  const ViewPolygon& source = polygons_[polygon];
  item.rounded = !source.cuts.empty() ||
                 !std::equal(source.vertices.begin(), source.vertices.end(), source.plane.begin(), source.plane.end());
  const glm::dvec3 e1 = source.plane[1] - source.plane[0], e2 = source.plane[2] - source.plane[0];
  item.normal = glm::cross(e1, e2);
  // Each component of the cross product is off by a few ulps of |e1| |e2| (the edges themselves
  // are rounded differences); 16 machine epsilons of it is a generous bound.
  item.normal_error = 16.0 * std::numeric_limits<double>::epsilon() * glm::length(e1) * glm::length(e2);
  return item;
}

bool DepthSorter::wholly_behind(const Item& p, const Item& q) {
  if (const int known = cut_side(p, q)) return known != q.eye_side;
  for (const glm::dvec3& v : vertices(p))
    if (side(q, v) == q.eye_side) return rounded_in_plane_of(p, q);
  return true;
}

bool DepthSorter::wholly_in_front(const Item& q, const Item& p) {
  if (const int known = cut_side(q, p)) return known != -p.eye_side;
  for (const glm::dvec3& v : vertices(q))
    if (side(p, v) == -p.eye_side) return rounded_in_plane_of(q, p);
  return true;
}

bool DepthSorter::same_plane(const Item& a, const Item& b) {
  const ViewPolygon& pa = polygons_[a.polygon];
  const ViewPolygon& pb = polygons_[b.polygon];
  if (pa.id == pb.id) return true;
  // Exactly parallel planes have computed normals whose cross product is within the normals'
  // rounding errors; anything clearly larger is not coplanar, and skips the exact test.
  const glm::dvec3 c = glm::cross(a.normal, b.normal);
  const double bound = 2.0 * (a.normal_error * (glm::length(b.normal) + b.normal_error) + b.normal_error * glm::length(a.normal));
  if (glm::length(c) > bound + 4.0 * std::numeric_limits<double>::epsilon() * glm::length(a.normal) * glm::length(b.normal))
    return false;
  for (const glm::dvec3& v : pb.plane)
    if (orient3d(pa.plane[0], pa.plane[1], pa.plane[2], v, &stats_.orient) != 0) return false;
  return true;
}

bool DepthSorter::separated_by_edge_of(const Item& owner, const Item& other) {
  // A plane of rays through an edge of `owner` with all of `other` on the outer side (or on it)
  // separates the two projections: they overlap in no interior point.
  const auto& v = vertices(owner);
  const std::size_t n = v.size();
  for (std::size_t k = 0; k < n; ++k) {
    const glm::dvec3& a = v[k];
    const glm::dvec3& b = v[(k + 1) % n];
    int inner = 0;
    for (std::size_t j = 0; j < n && inner == 0; ++j)
      if (j != k && j != (k + 1) % n) inner = ray_plane_side(a, b, v[j]);
    if (inner == 0) continue;
    bool separated = true;
    for (const glm::dvec3& q : vertices(other))
      if (ray_plane_side(a, b, q) == inner) {
        separated = false;
        break;
      }
    if (separated) return true;
  }
  return false;
}

int DepthSorter::proof_p_cannot_hide_q(const Item& p, const Item& q) {
  // Only "Q wholly nearer": P may come from the pending stack and be the nearer one itself.
  if (q.zmax <= p.zmin) return 1;
  // Bounding boxes: a margin keeps rounding from calling touching boxes disjoint.
  const double margin = 1e-12;
  if (p.x1 + margin < q.x0 || q.x1 + margin < p.x0 || p.y1 + margin < q.y0 || q.y1 + margin < p.y0) return 2;
  if (wholly_behind(p, q)) return 3;
  if (wholly_in_front(q, p)) return 4;
  if (separated_by_edge_of(p, q) || separated_by_edge_of(q, p)) return 5;
  // Beyond Newell's five: compare the planes over the overlap of the projections, which settles
  // every pair whose faces do not actually cross there (the infinite-plane tests 3 and 4 fail
  // for a tilted floor triangle behind a wall, and splitting on them explodes).
  if (behind_over_overlap(p, q)) return 6;
  return 0;
}

bool DepthSorter::behind_over_overlap(const Item& p, const Item& q) {
  // The projections of P and Q (NDC) intersect in a convex polygon; over it, each plane's 1/w is
  // an affine function of the screen position, so P is behind Q all over the overlap exactly when
  // it is behind at the overlap's vertices. Empty overlap: nothing to hide.
  using Point = std::array<double, 2>;
  const auto project = [&](const Item& item) {
    std::vector<Point> out;
    for (const glm::dvec3& v : vertices(item)) {
      const ClipPoint c = view_.to_clip(v);
      out.push_back({c.x / c.w, c.y / c.w});
    }
    // Counter-clockwise on screen, whatever the polygon's facing.
    double area = 0.0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      const Point& a = out[i];
      const Point& b = out[(i + 1) % out.size()];
      area += a[0] * b[1] - a[1] * b[0];
    }
    if (area < 0.0) std::reverse(out.begin(), out.end());
    return out;
  };
  std::vector<Point> overlap = project(p);
  const std::vector<Point> window = project(q);
  std::vector<Point> scratch;
  const auto lerp = [](const Point& a, const Point& b, double t) { return Point{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])}; };
  for (std::size_t k = 0; k < window.size() && overlap.size() >= 3; ++k) {
    const Point& a = window[k];
    const Point& b = window[(k + 1) % window.size()];
    scratch.resize(2 * overlap.size());  // Sutherland-Hodgman emits up to 2n vertices (rounded pieces may be non-convex)
    const std::size_t n = clip_to_half_space(overlap.data(), overlap.size(), scratch.data(), [&](const Point& v) {
      return (b[0] - a[0]) * (v[1] - a[1]) - (b[1] - a[1]) * (v[0] - a[0]);
    }, lerp);
    scratch.resize(n);
    overlap.swap(scratch);
  }
  if (overlap.size() < 3) return true;
  if (view_.orthographic) {
    // Parallel rays from o(ndc) on the eye's plane: plane n through a is at depth n . (a - o) / n . f.
    const auto depth = [&](const Item& item, const Point& ndc) {
      const auto& pl = polygons_[item.polygon].plane;
      const glm::dvec3 n = glm::cross(pl[1] - pl[0], pl[2] - pl[0]);
      return glm::dot(n, pl[0] - view_.ndc_ray_origin(ndc[0], ndc[1])) / glm::dot(n, view_.forward);
    };
    for (const Point& v : overlap) {
      const double dp = depth(p, v), dq = depth(q, v);
      if (dp < dq - 1e-12 * std::max(std::abs(dp), std::abs(dq))) return false;
    }
    return true;
  }
  const auto inv_w = [&](const Item& item, const Point& ndc) {
    const auto& pl = polygons_[item.polygon].plane;
    const glm::dvec3 n = glm::cross(pl[1] - pl[0], pl[2] - pl[0]);
    const glm::dvec3 d = view_.ndc_ray_direction(ndc[0], ndc[1]);
    return glm::dot(n, d) / glm::dot(n, pl[0] - view_.eye);
  };
  // Touching (equal 1/w, to rounding) counts as behind: either order paints the same there.
  for (const Point& v : overlap)
    if (inv_w(p, v) > inv_w(q, v) * (1.0 + 1e-12)) return false;
  return true;
}

bool DepthSorter::straddles(const Item& x, const Item& plane_of) {
  if (cut_side(x, plane_of) != 0) return false;
  bool front = false, back = false;
  for (const glm::dvec3& v : vertices(x)) {
    const int s = side(plane_of, v);
    front = front || s > 0;
    back = back || s < 0;
  }
  // A piece in plane_of's plane has no line to be cut along there: its rounded vertices straddle
  // only by rounding, and the paint's cut test would be the sign of rounding noise.
  return front && back && !rounded_in_plane_of(x, plane_of);
}

std::pair<std::size_t, std::size_t> DepthSorter::choose_split(std::size_t p, std::size_t q) {
  if (straddles(items_[p], items_[q])) return {p, q};
  if (straddles(items_[q], items_[p])) return {q, p};
  const auto at = std::find(pending_.begin(), pending_.end(), q);
  if (at == pending_.end()) return {SIZE_MAX, SIZE_MAX};
  const std::vector<std::size_t> cycle(at, pending_.end());
  for (const std::size_t a : cycle)
    for (const std::size_t b : cycle)
      if (a != b && straddles(items_[a], items_[b])) return {a, b};
  return {SIZE_MAX, SIZE_MAX};
}

std::vector<std::size_t> DepthSorter::split(const Item& x, std::array<glm::dvec3, 3> pl, std::uint32_t plane_owner) {  // pl by value: polygons_ grows below
  // Sides come from the exact predicate; the crossing point is interpolated in double from the
  // plane distances, once per edge, so both pieces share it bit for bit.
  const glm::dvec3 normal = glm::cross(pl[1] - pl[0], pl[2] - pl[0]);
  SL_CHECK(plane_owner != polygons_[x.polygon].id);  // straddles() never offers a polygon its own plane
  const std::vector<glm::dvec3> v = vertices(x);  // copy: polygons_ grows below
  const std::size_t n = v.size();
  std::vector<int> sides(n);
  for (std::size_t i = 0; i < n; ++i) sides[i] = orient3d(pl[0], pl[1], pl[2], v[i], &stats_.orient);
  std::vector<glm::dvec3> front, back;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = v[i];
    const glm::dvec3& b = v[(i + 1) % n];
    const int sa = sides[i], sb = sides[(i + 1) % n];
    if (sa >= 0) front.push_back(a);
    if (sa <= 0) back.push_back(a);
    if (sa * sb < 0) {
      const double da = glm::dot(normal, a - pl[0]), db = glm::dot(normal, b - pl[0]);
      // The exact sides differ, but the double distances can be equal (both rounding to zero).
      const double t = da != db ? std::clamp(da / (da - db), 0.0, 1.0) : 0.5;
      const glm::dvec3 crossing = a + t * (b - a);
      front.push_back(crossing);
      back.push_back(crossing);
    }
  }
  std::vector<std::size_t> pieces;
  const ViewPolygon parent = polygons_[x.polygon];  // copy: polygons_ grows below
  for (const auto& [piece, side] : {std::pair{&front, 1}, std::pair{&back, -1}}) {
    if (piece->size() < 3) continue;
    ViewPolygon child{parent.id, parent.plane, std::move(*piece), parent.cuts};
    child.cuts.push_back({plane_owner, pl, side});
    polygons_.push_back(std::move(child));
    items_.push_back(make_item(polygons_.size() - 1));
    pieces.push_back(items_.size() - 1);
  }
  ++stats_.splits;
  return pieces;
}

void DepthSorter::remove_unpainted(std::size_t item) {
  const auto at = std::find(pending_.begin(), pending_.end(), item);
  if (at == pending_.end()) {
    sorted_.remove(item);
    return;
  }
  for (auto above = std::next(at); above != pending_.end(); ++above) {
    items_[*above].moved = false;
    insert_sorted(*above);
  }
  pending_.erase(at, pending_.end());
}

void DepthSorter::insert_sorted(std::size_t item) {
  auto it = sorted_.begin();
  while (it != sorted_.end() && items_[*it].zmax >= items_[item].zmax) ++it;
  sorted_.insert(it, item);
}

std::vector<std::size_t> DepthSorter::run() {
  // Sort by farthest depth (ties by id, then by polygon order, so the order is deterministic).
  for (std::size_t i = 0; i < polygons_.size(); ++i) items_.push_back(make_item(i));
  std::vector<std::size_t> initial(items_.size());
  for (std::size_t i = 0; i < initial.size(); ++i) initial[i] = i;
  std::stable_sort(initial.begin(), initial.end(), [&](std::size_t a, std::size_t b) {
    if (items_[a].zmax != items_[b].zmax) return items_[a].zmax > items_[b].zmax;
    return polygons_[items_[a].polygon].id < polygons_[items_[b].polygon].id;
  });
  sorted_.assign(initial.begin(), initial.end());
  const std::size_t split_budget = 16 * polygons_.size() + 4096;

  std::vector<std::size_t> order;
  // Every pass paints a polygon, moves one or splits one; moves are bounded by the marks and
  // splits by the budget, so this bound is only a last defence against a hang.
  const std::uint64_t pass_budget = 64 * (split_budget + polygons_.size()) + 1'000'000;
  std::uint64_t passes = 0;
  while (!pending_.empty() || !sorted_.empty()) {
    if (++passes > pass_budget)
      throw InternalError(fmt::format("depth sort: no progress after {} passes ({} painted, {} moves, {} splits)",
                                      passes, order.size(), stats_.reordered, stats_.splits));
    const bool from_pending = !pending_.empty();
    const std::size_t p = from_pending ? pending_.back() : sorted_.front();
    // The polygons P may have to wait for: the rest of the pending stack, then the sorted list
    // up to the first one wholly nearer than P (the list is sorted, so no later one overlaps).
    std::vector<std::size_t> candidates(pending_.rbegin() + (from_pending ? 1 : 0), pending_.rend());
    for (auto it = std::next(sorted_.begin(), from_pending ? 0 : 1); it != sorted_.end(); ++it) {
      if (items_[*it].zmax <= items_[p].zmin) break;
      candidates.push_back(*it);
    }
    bool painted_now = true;
    for (const std::size_t q : candidates) {
      if (++stats_.pairs_examined > max_pair_tests_)
        throw Error(ErrorKind::BudgetExceeded, "depth sort",
                    fmt::format("more than {} overlap tests for {} polygons: depth sort tests every pair whose depth "
                                "ranges overlap, which here grows with the square of the polygons; render this scene "
                                "with zbuffer or bsp",
                                max_pair_tests_, initial.size()));
      if (const int test = proof_p_cannot_hide_q(items_[p], items_[q])) {
        ++proof_counter(stats_.proved_by, test);
        continue;
      }
      // P may hide Q. Q goes first if it cannot hide P, unless it was moved before (a cycle).
      const bool q_may_go_first = wholly_behind(items_[q], items_[p]) || wholly_in_front(items_[p], items_[q]) ||
                                  behind_over_overlap(items_[q], items_[p]);
      if (q_may_go_first && !items_[q].moved) {
        remove_unpainted(q);
        items_[q].moved = true;
        pending_.push_back(q);
        ++stats_.reordered;
        painted_now = false;
        break;
      }
      // A cycle or interpenetration: split one polygon by another's plane. P and Q first; when
      // neither straddles the other's plane the cycle runs through the pending stack (each entry
      // must be painted before the one below it, and Q before P), and some pair in it must
      // straddle: polygons none of which straddles another's plane always have a valid order
      // (the BSP argument), so a cycle without a straddling pair cannot exist.
      const auto [victim, cutter] = choose_split(p, q);
      if (victim == SIZE_MAX) continue;  // touching only (coplanar or sharing an edge): any order is right
      if (stats_.splits >= split_budget)
        throw Error(ErrorKind::BudgetExceeded, "depth sort",
                    fmt::format("more than {} splits for {} polygons; the scene is pathological for depth sort",
                                split_budget, initial.size()));
      const std::vector<std::size_t> pieces =
          split(items_[victim], polygons_[items_[cutter].polygon].plane, polygons_[items_[cutter].polygon].id);
      remove_unpainted(victim);
      for (const std::size_t piece : pieces) insert_sorted(piece);
      painted_now = false;
      break;
    }
    if (!painted_now) continue;
    if (from_pending)
      pending_.pop_back();
    else
      sorted_.pop_front();
    order.push_back(items_[p].polygon);
  }
  return order;
}

}  // namespace

std::vector<std::size_t> depth_sort_order(std::vector<ViewPolygon>& polygons, const ViewTransform& view,
                                          DepthSortStats& stats, std::uint64_t max_pair_tests) {
  return DepthSorter(polygons, view, stats, max_pair_tests).run();
}

Frame render_depth_sort(const Scene& scene, const Camera& camera, const SurfaceOptions& options, DepthSortStats* stats) {
  DepthSortStats local;
  DepthSortStats& s = stats ? *stats : local;
  s = {};
  MemoryLedger own(0);
  MemoryLedger& ledger = options.ledger ? *options.ledger : own;
  Frame frame = make_frame(camera.width, camera.height, ledger);
  ledger.reserve(frame.pixel_count() * sizeof(float), "depth sort's 1/w buffer");
  auto start = Clock::now();
  const PreparedView prepared = prepare_view(scene, camera, options.subpixel_bits, options.cull, &ledger);
  ledger.reserve(scene.triangles.size() * sizeof(ViewPolygon), fmt::format("depth sort's {} polygons", scene.triangles.size()));
  std::vector<ViewPolygon> polygons = make_view_polygons(scene, prepared, s.polygons);
  const std::vector<std::size_t> order = depth_sort_order(polygons, prepared.view, s);
  s.sort_ms = elapsed_ms(start);

  // Paint back to front: later polygons overwrite earlier ones, no depth test.
  start = Clock::now();
  std::vector<float> inv_w(frame.pixel_count(), 0.0f);
  for (const std::size_t index : order) paint_view_polygon(scene, polygons[index], prepared, inv_w, frame.id, s.paint);
  s.painted = order.size();
  s.paint_ms = elapsed_ms(start);

  start = Clock::now();
  inverse_depth_to_linear(inv_w, frame.depth, depth_readout(prepared.mapping));
  resolve_colors(scene, camera, frame);
  s.resolve_ms = elapsed_ms(start);
  return frame;
}

}  // namespace sightline::raster
