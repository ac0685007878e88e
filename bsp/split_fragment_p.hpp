// Private to bsp/: cutting a convex plane-based fragment in two along a splitter plane
// (Sutherland-Hodgman on the cyclic list of bounding planes: no point is rounded, a new vertex is
// the meeting point of the fragment's plane, the cut edge's plane and the splitter).
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <span>

#include "bsp/build_fragment_p.hpp"

namespace sightline::bsp::detail {

// The direction of the line where splitter s meets t's plane, front of s on its left seen from
// t's front: n_s x n_t, or the difference of the cut's ends when that has the smaller relative
// error (nearly parallel planes make the cross product all rounding).
inline glm::dvec3 chord_direction(const BuildCorner& from, const BuildCorner& to, const FilteredPlane& s,
                                  const FilteredPlane& t) {
  constexpr double kEps = 0x1p-53;
  const glm::dvec3 by_planes = glm::cross(s.normal, t.normal);
  const glm::dvec3 by_points = to.point - from.point;
  const double planes_error = 32.0 * kEps * glm::length(s.permanent) * glm::length(t.permanent) / glm::length(by_planes);
  const auto extent = [](const glm::dvec3& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); };
  const double points_error =
      (4.0 * kEps * (extent(from.point) + extent(to.point)) + 2.0 * (double(from.radius) + double(to.radius))) /
      glm::length(by_points);
  // NaN (a zero length) compares false: the other one is taken.
  return points_error < planes_error || !(planes_error < HUGE_VAL) ? by_points : by_planes;
}

// Keeps the corners of f on side sigma (+1 front, -1 back) of the splitter, given each corner's
// side; `crossing[k]` is the new vertex on edge k where the sides of its ends are opposite.
inline void keep_side(const BuildFragment& f, std::span<const int> sides, std::span<const BuildCorner> crossing,
                      int sigma, PlaneRef cut, BuildFragment& out) {
  const std::size_t n = f.corners.size();
  out.triangle = f.triangle;
  out.corners.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const int a = sigma * sides[k], b = sigma * sides[(k + 1) % n];
    const BuildCorner& c = f.corners[k];
    if (a >= 0) {
      out.corners.push_back(c);
      if (b < 0) {
        // Leaving the kept side: the boundary turns along the splitter, at c itself when c is on
        // it, else at the crossing point of edge k.
        if (a == 0) {
          out.corners.back().edge = cut;
        } else {
          out.corners.push_back(crossing[k]);
          out.corners.back().edge = cut;
        }
      }
    } else if (b > 0) {
      // Entering through the inside of edge k: the crossing point continues along edge k.
      out.corners.push_back(crossing[k]);
      out.corners.back().edge = c.edge;
    }
  }
}

// Splits f, whose corners lie strictly on both sides (sides[k] in {-1, 0, +1}), into its front
// and back pieces and returns the chord (the front piece's edge on the splitter, front on its
// left). Both pieces share the new vertices bit for bit. Returns false when a piece came out with
// fewer than three corners, which only the double kernel's inconsistent decisions can cause.
template <class Kernel>
bool split_fragment(const BuildGeometry& g, const SplitterPlane& s, const BuildFragment& f, std::span<const int> sides,
                    BuildFragment& front, BuildFragment& back, Chord& chord, KernelStats& stats) {
  const std::size_t n = f.corners.size();
  boost::container::small_vector<BuildCorner, 8> crossing(n);
  for (std::size_t k = 0; k < n; ++k)
    if (sides[k] * sides[(k + 1) % n] < 0) crossing[k] = Kernel::crossing(g, s, f, k, stats);
  const PlaneRef front_cut = PlaneRef::make(s.triangle, PlaneKind::SplitterFront);
  const std::span<const BuildCorner> crossings(crossing.data(), crossing.size());
  keep_side(f, sides, crossings, +1, front_cut, front);
  keep_side(f, sides, crossings, -1, PlaneRef::make(s.triangle, PlaneKind::SplitterBack), back);
  if (front.corners.size() < 3 || back.corners.size() < 3) return false;
  // The chord runs from the corner where the front piece turns onto the splitter to the next one.
  chord.splitter = s.triangle;
  for (std::size_t k = 0; k < front.corners.size(); ++k)
    if (front.corners[k].edge == front_cut) {
      const BuildCorner& from = front.corners[k];
      const BuildCorner& to = front.corners[(k + 1) % front.corners.size()];
      chord.point = from.point;
      chord.direction = chord_direction(from, to, s.plane, g.splitter(f.triangle).plane);
      return true;
    }
  return false;
}

}  // namespace sightline::bsp::detail
