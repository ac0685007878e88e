#include <sightline/stats.hpp>

namespace sightline {

PrimitiveStats& PrimitiveStats::operator+=(const PrimitiveStats& o) {
  triangles_in += o.triangles_in;
  culled_backface += o.culled_backface;
  rejected_outcode += o.rejected_outcode;
  culled_frustum += o.culled_frustum;
  clipped += o.clipped;
  clipped_away += o.clipped_away;
  degenerate += o.degenerate;
  rasterized += o.rasterized;
  return *this;
}

TraversalStats& TraversalStats::operator+=(const TraversalStats& o) {
  nodes_visited += o.nodes_visited;
  subtrees_culled += o.subtrees_culled;
  fragments_visited += o.fragments_visited;
  eye_on_plane += o.eye_on_plane;
  predicates += o.predicates;
  return *this;
}

}  // namespace sightline
