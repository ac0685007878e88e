// The BSP tree of a static scene: an auto-partition (every splitting plane is the supporting plane
// of an input triangle, as in Fuchs, Kedem and Naylor 1980), stored flat.
//
// Geometry is kept exact by representing fragments by planes (in the spirit of Sugihara and Iri's
// and Bernstein and Fussell's plane-based polygons): a fragment of input triangle T is a convex
// polygon in T's supporting plane whose every edge lies on a bounding plane, and every plane is
// defined by three double points taken from the scene. A vertex is the common point of T's plane
// and the planes of its two edges, so splitting never constructs a rounded point that could drift
// off its planes; side-of-plane decisions on such vertices are exact predicates
// (bsp/exact_geometry.hpp). Each corner also carries a double approximation (with an error
// radius) for bounds and rasterization.
//
// Conventions: a plane's front is the side its normal (b - a) x (c - a) points to, a triangle's
// normal is (v1 - v0) x (v2 - v0) (counter-clockwise seen from the front), child[1] holds the
// front half-space, child[0] the back. Nodes are numbered in preorder (node, back subtree, front
// subtree), so the tree never depends on how a parallel build was scheduled.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <glm/vec3.hpp>
#include <vector>

#include "core/exact_predicates.hpp"
#include <sightline/bounds.hpp>
#include <sightline/scene.hpp>
#include <sightline/options.hpp>
#include <sightline/stats.hpp>

namespace sightline::bsp {

inline constexpr std::uint32_t kNone = 0xFFFFFFFFu;

// The plane an edge of a fragment of triangle T lies on:
// - Edge0..Edge2: T's own edge e (from vertex e to vertex e + 1), as the plane through those two
//   vertices and T's apex point (see apex_point); the fragment is on T's side of it.
// - SplitterFront / SplitterBack: the supporting plane of triangle U that cut the fragment; the
//   fragment lies in front of / behind it.
enum class PlaneKind : std::uint8_t { Edge0 = 0, Edge1 = 1, Edge2 = 2, SplitterFront = 3, SplitterBack = 4 };

struct PlaneRef {
  std::uint32_t bits = 0;  // triangle << 3 | kind; for the Edge kinds the triangle is T itself

  static PlaneRef make(std::uint32_t triangle, PlaneKind kind) { return {(triangle << 3) | static_cast<std::uint32_t>(kind)}; }
  std::uint32_t triangle() const { return bits >> 3; }
  PlaneKind kind() const { return static_cast<PlaneKind>(bits & 7u); }
  bool is_edge() const { return (bits & 7u) <= 2u; }
  friend bool operator==(const PlaneRef&, const PlaneRef&) = default;
};

// Largest primitive id a PlaneRef can name.
inline constexpr std::uint32_t kMaxTriangles = 1u << 29;

// Corner k of a fragment: its vertex k and the plane of the edge from vertex k to vertex k + 1.
// The exact vertex is the common point of T's plane and the planes of edges k - 1 and k; `point`
// lies within `radius` (max norm) of it. Input vertices are exact (radius 0).
struct FragmentCorner {
  glm::dvec3 point{0.0};
  float radius = 0.0f;
  PlaneRef edge;
};

// Where a splitter cut a fragment of triangle T: the line where the two planes meet, as a point
// on it (an end of the cut, within ulps) and a direction with the front piece on its left seen
// from T's front. The direction is the better conditioned of the cut's two ends' difference and
// the cross product of the two planes' normals (a cut that grazes a vertex can be far shorter
// than the fragments on either side of it).
struct Chord {
  std::uint32_t splitter = kNone;
  glm::dvec3 point{0.0}, direction{0.0};
};

// One step of a fragment's lineage: a chord cut an ancestor and the fragment lies on one side.
// The steps of one lineage, followed through `parent`, list every cut its triangle went through
// on the way to this fragment (including planes that no longer bound it).
struct LineageStep {
  std::uint32_t parent = kNone;  // the previous step (index below this one), kNone at the first cut
  std::uint32_t chord = 0;
  bool front = false;
};

struct Fragment {
  std::uint32_t triangle = 0;  // original primitive id
  std::uint32_t first_corner = 0, corner_count = 0;
  std::uint32_t lineage = kNone;  // last lineage step; kNone when the triangle was never cut
};

struct Node {
  std::uint32_t splitter = 0;                          // primitive id of the splitting plane
  std::array<std::uint32_t, 2> child{kNone, kNone};    // [0] back, [1] front; kNone when empty
  std::uint32_t first_fragment = 0, fragment_count = 0;  // the coplanar fragments (at least one)
  std::array<float, 3> lo{}, hi{};                     // bounds of the subtree's geometry, rounded outward
};

// A float eye test for one plane: with u the exact unit normal of the plane and a its first
// point, normal . eye - offset is within slack * |eye|_1 + slack_offset of u . (eye - a) (see
// attach_scene_planes); an infinite slack leaves every eye to the exact test.
struct EyeFilter {
  std::array<float, 3> normal{};
  float slack = std::numeric_limits<float>::infinity();
  float slack_offset = std::numeric_limits<float>::infinity();
  double offset = 0.0;
};

// What the traversal reads per node, packed in a 48-byte record in preorder (derived from the
// tree and the scene by attach_scene_planes; the bounds, read only while a subtree straddles the
// frustum, stay in Node). In preorder a subtree is the range [node, subtree_end) and the back
// child, when there is one, is the next node. The eye test is a float filter: with u the exact
// unit normal of the splitter and a its first vertex, the computed normal . eye - offset is
// within slack * |eye|_1 + slack_offset of u . (eye - a) (see attach_scene_planes); when that
// cannot decide, the exact orient3d runs on the splitter's points.
struct TraversalNode {
  std::uint32_t front = kNone;          // front child
  std::uint32_t subtree_end = 0;        // one past the subtree's last node
  std::uint32_t subtree_fragments = 0;  // fragments in the subtree
  std::uint32_t first_fragment = 0;
  std::uint32_t fragment_count : 31 = 0;
  std::uint32_t has_back : 1 = 0;       // the back child is this node + 1
  std::array<float, 3> normal{};        // unit normal, rounded to float
  float slack = 0.0f;                   // error per unit of |eye|_1 (+inf: always exact)
  float slack_offset = 0.0f;            // error from the reference point's size
  double offset = 0.0;                  // normal . a
};
static_assert(sizeof(TraversalNode) == 48);

struct Tree {
  std::vector<Node> nodes;  // nodes[0] is the root; empty when the scene has no usable triangle
  std::vector<Fragment> fragments;
  std::vector<FragmentCorner> corners;
  std::vector<LineageStep> lineage;
  std::vector<Chord> chords;
  std::uint64_t scene_hash = 0;  // scene_content_hash of the scene it was built from
  BspBuildOptions parameters;
  BspBuildStats stats;

  // Derived from the scene, not stored in files (attach_scene_planes): the splitter of each node
  // (for exact eye tests) and the traversal's packed copy of the nodes.
  std::vector<FilteredPlane> node_planes;
  std::vector<TraversalNode> traversal;
  std::vector<EyeFilter> triangle_filters;  // per scene triangle, for those that are splitters or own fragments
};

// The point that, with the two vertices of each edge of triangle T, defines T's edge planes: off
// T's plane (decided exactly), about one edge length along T's normal. A pure function of T's
// vertices. Precondition: T is not degenerate.
glm::dvec3 apex_point(const glm::dvec3& v0, const glm::dvec3& v1, const glm::dvec3& v2);

// Three double points defining plane `ref` of a fragment of triangle `own`. `apex` is
// apex_point of `own` (only read for the Edge kinds).
PlanePoints plane_points(const Scene& scene, std::uint32_t own, PlaneRef ref, const glm::dvec3& apex);

// The supporting plane of triangle t.
PlanePoints triangle_plane(const Scene& scene, std::uint32_t t);

// Fills tree.node_planes, tree.traversal and tree.triangle_filters from the scene.
// Precondition: the tree was built from this scene.
void attach_scene_planes(Tree& tree, const Scene& scene);

}  // namespace sightline::bsp
