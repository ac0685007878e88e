// Sutherland-Hodgman clipping of a polygon against one half-space: the shared core of the 3D
// homogeneous clipper (near/far/guard-band planes) and of the 2D polygon clipper.
//
// Crack-free by construction: the point where an edge crosses the plane is always interpolated
// from the edge's inside vertex towards its outside vertex, so two polygons sharing an edge (which
// they traverse in opposite directions) compute bit-identical crossing points.
#pragma once

#include <cstddef>

namespace sightline {

// Clips polygon `in[0..count)` to the half-space signed_distance(v) >= 0 and writes the result to
// `out`, which must have room for count + 1 vertices when the polygon is convex (it crosses the
// plane at most twice) and 2 * count in general (a concave one can cross it on every edge).
// Returns the output vertex count (0 when the polygon is wholly outside).
// lerp(a, b, t) returns a + t * (b - a) for t in [0, 1].
// Vertices on the plane (distance 0) are kept; a degenerate output (< 3 vertices) is possible
// and left to the caller.
template <class Vertex, class SignedDistance, class Lerp>
std::size_t clip_to_half_space(const Vertex* in, std::size_t count, Vertex* out, SignedDistance&& signed_distance,
                               Lerp&& lerp) {
  if (count == 0) return 0;
  std::size_t written = 0;
  const Vertex* previous = &in[count - 1];
  double previous_distance = signed_distance(*previous);
  for (std::size_t i = 0; i < count; ++i) {
    const Vertex& current = in[i];
    const double current_distance = signed_distance(current);
    const bool previous_inside = previous_distance >= 0.0;
    const bool current_inside = current_distance >= 0.0;
    if (previous_inside != current_inside) {
      // Interpolate inside -> outside so shared edges split identically (see file comment).
      if (previous_inside)
        out[written++] = lerp(*previous, current, previous_distance / (previous_distance - current_distance));
      else
        out[written++] = lerp(current, *previous, current_distance / (current_distance - previous_distance));
    }
    if (current_inside) out[written++] = current;
    previous = &current;
    previous_distance = current_distance;
  }
  return written;
}

}  // namespace sightline
