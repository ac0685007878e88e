// Auditing a built BSP tree with exact constructions (CGAL's Epeck), independent of the filtered
// predicates the builder used: every fragment's vertices are rebuilt exactly from its planes and
// tested against its node's plane (must lie in it) and every ancestor's plane (must lie on the
// side the tree claims, or on the plane). Used by `sightline stress` to report "BSP sides are
// exact" per case; costs about a millisecond per hundred fragment-ancestor pairs.
#pragma once

#include <cstdint>
#include <string>

#include "bsp/bsp_tree.hpp"
#include <sightline/scene.hpp>

namespace sightline::bsp {

struct TreeAudit {
  std::uint64_t fragments = 0;       // fragments checked
  std::uint64_t side_tests = 0;      // exact vertex-vs-plane tests made
  std::uint64_t wrong_side = 0;      // vertices strictly on the other side of an ancestor plane
  std::uint64_t off_plane = 0;       // vertices not in their node's plane
  std::uint64_t unconstructible = 0; // fragments whose corner planes do not meet in points
  std::uint64_t unplaced = 0;        // fragments in no node, or children out of preorder
  std::string first_violation;       // the first one found, described

  bool exact() const { return wrong_side == 0 && off_plane == 0 && unconstructible == 0 && unplaced == 0; }
};

// Precondition: the tree was built from (or loaded against) this scene.
TreeAudit audit_tree(const Scene& scene, const Tree& tree);

}  // namespace sightline::bsp
