// Every pair of boxes that meet, each once, among the boxes of a mesh's triangles: the broad phase
// of the self-intersection test (mesh/self_intersection.cpp).
//
// How: the boxes are put in Morton order of their centres and cut into leaves of up to 16
// neighbours; a hashed grid of the leaves' boxes finds the pairs of leaves that meet, and each
// such pair tests its boxes sixteen against sixteen. Most meeting pairs of a mesh are neighbours
// on it and land in one leaf or the next, so the grid holds a sixteenth of the entries that
// listing every triangle in every cell it reaches would.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <limits>
#include <span>

namespace sightline {

// A box of doubles held in floats rounded outward (half the memory; the broad phase only has to
// keep every pair whose boxes meet).
struct FloatBox {
  std::array<float, 3> lo, hi;
};

// The smallest float box holding [lo, hi] (beyond float's range: float's largest or an infinity).
FloatBox float_box_around(const glm::dvec3& lo, const glm::dvec3& hi);

// What an item that takes no part gets: it meets no box.
inline constexpr FloatBox kEmptyFloatBox{
    {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity()},
    {-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity()}};

inline bool is_empty(const FloatBox& b) { return !(b.lo[0] <= b.hi[0]); }

enum class PairSearch { Complete, Stopped, TooMuchWork };

// Boxes meeting box i (indices into the boxes given; never i).
using MeetingBoxes = std::function<bool(std::uint32_t i, std::span<const std::uint32_t> partners)>;

// Calls visit(i, partners) so that every unordered pair of non-empty boxes that meet (closed
// boxes: touching counts) appears exactly once, in one call about i or one about its partner.
// Calls run concurrently; one returning false stops the search (Stopped). `lo` and `hi` bound
// every non-empty box, each side below 1e30. Bounded work: when the boxes crowd into one place
// (a fan of needles through one point) the search gives up early (TooMuchWork), having made
// some calls or none.
PairSearch for_each_meeting_pair(std::span<const FloatBox> boxes, const glm::dvec3& lo, const glm::dvec3& hi,
                                 const MeetingBoxes& visit);

}  // namespace sightline
