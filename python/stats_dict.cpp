// RenderStats and BspInfo -> dict (python/stats_dict.hpp): one entry per field, nested structs as
// nested dicts.
#include "stats_dict.hpp"

#include <string>
#include <variant>

#include <sightline/method.hpp>

namespace sightline::python {
namespace {

// d["field"] = s.field, so a key can never differ from the field it reports.
#define SL_FIELD(d, s, field) (d)[#field] = (s).field

py::dict dict_of(const PredicateStats& s) {
  py::dict d;
  SL_FIELD(d, s, calls);
  SL_FIELD(d, s, exact);
  SL_FIELD(d, s, multiprecision);
  return d;
}

py::dict dict_of(const PrimitiveStats& s) {
  py::dict d;
  SL_FIELD(d, s, triangles_in);
  SL_FIELD(d, s, culled_backface);
  SL_FIELD(d, s, rejected_outcode);
  SL_FIELD(d, s, culled_frustum);
  SL_FIELD(d, s, clipped);
  SL_FIELD(d, s, clipped_away);
  SL_FIELD(d, s, degenerate);
  SL_FIELD(d, s, rasterized);
  return d;
}

py::dict dict_of(const BinningStats& s) {
  py::dict d;
  SL_FIELD(d, s, tiles);
  SL_FIELD(d, s, tiles_untouched);
  SL_FIELD(d, s, bin_entries);
  SL_FIELD(d, s, setup_triangles);
  d["kernel_tier"] = py::dict(py::arg("int32") = s.kernel_tier[0], py::arg("double") = s.kernel_tier[1],
                              py::arg("int64") = s.kernel_tier[2]);
  SL_FIELD(d, s, point_triangles);
  SL_FIELD(d, s, point_samples);
  SL_FIELD(d, s, no_sample_triangles);
  SL_FIELD(d, s, tile_edge_rejected);
  SL_FIELD(d, s, tile_depth_rejected);
  SL_FIELD(d, s, blocks_visited);
  SL_FIELD(d, s, blocks_edge_rejected);
  SL_FIELD(d, s, blocks_depth_rejected);
  SL_FIELD(d, s, blocks_rasterized);
  SL_FIELD(d, s, thin_rows);
  SL_FIELD(d, s, triangles_depth_rejected);
  SL_FIELD(d, s, binning_bytes);
  SL_FIELD(d, s, isa);
  return d;
}

py::dict dict_of(const TraversalStats& s) {
  py::dict d;
  SL_FIELD(d, s, nodes_visited);
  SL_FIELD(d, s, subtrees_culled);
  SL_FIELD(d, s, fragments_visited);
  SL_FIELD(d, s, eye_on_plane);
  d["predicates"] = dict_of(s.predicates);
  return d;
}

// One overload per alternative of RenderStats::detail, for std::visit.
struct DetailDict {
  py::dict& d;
  void operator()(const ZBufferStats& s) const {
    d["primitives"] = dict_of(s.primitives);
    SL_FIELD(d, s, pixels_tested);
    SL_FIELD(d, s, pixels_written);
    SL_FIELD(d, s, exact_depth_ties);
    SL_FIELD(d, s, exact_tie_multiprecision);
    SL_FIELD(d, s, fast_path);
    if (s.fast_path) {
      d["binning"] = dict_of(s.binning);
      d["clusters"] = py::dict(py::arg("clusters") = s.clusters.clusters, py::arg("frustum_culled") = s.clusters.frustum_culled,
                               py::arg("backface_culled") = s.clusters.backface_culled, py::arg("facing") = s.clusters.facing,
                               py::arg("test_ms") = s.clusters.test_ms, py::arg("occluders") = s.clusters.occluders,
                               py::arg("occlusion_culled") = s.clusters.occlusion_culled,
                               py::arg("occluded_triangles") = s.clusters.occluded_triangles,
                               py::arg("occlusion_ms") = s.clusters.occlusion_ms,
                               py::arg("hidden_estimate") = s.clusters.hidden_estimate);
    }
    SL_FIELD(d, s, transform_ms);
    SL_FIELD(d, s, setup_ms);
    SL_FIELD(d, s, raster_ms);
    SL_FIELD(d, s, resolve_ms);
  }
  void operator()(const RayCastStats& s) const {
    SL_FIELD(d, s, build_ms);
    SL_FIELD(d, s, trace_ms);
    SL_FIELD(d, s, resolve_ms);
    SL_FIELD(d, s, rays);
    SL_FIELD(d, s, hits);
  }
  void operator()(const PainterStats& s) const {
    d["traversal"] = dict_of(s.traversal);
    d["primitives"] = dict_of(s.primitives);
    SL_FIELD(d, s, pixels_tested);
    SL_FIELD(d, s, pixels_written);
    SL_FIELD(d, s, pixels_blended);
    SL_FIELD(d, s, transform_ms);
    SL_FIELD(d, s, draw_ms);
    SL_FIELD(d, s, resolve_ms);
  }
  void operator()(const DepthSortStats& s) const {
    py::dict polygons;
    SL_FIELD(polygons, s.polygons, triangles_in);
    SL_FIELD(polygons, s.polygons, culled_backface);
    SL_FIELD(polygons, s.polygons, rejected_outcode);
    SL_FIELD(polygons, s.polygons, edge_on);
    SL_FIELD(polygons, s.polygons, clipped_near);
    d["polygons"] = polygons;
    d["paint"] = dict_of(s.paint);
    SL_FIELD(d, s, pairs_examined);
    py::dict proved_by;
    SL_FIELD(proved_by, s.proved_by, depth);
    SL_FIELD(proved_by, s.proved_by, bounds);
    SL_FIELD(proved_by, s.proved_by, behind_plane);
    SL_FIELD(proved_by, s.proved_by, in_front_of_plane);
    SL_FIELD(proved_by, s.proved_by, projections_disjoint);
    SL_FIELD(proved_by, s.proved_by, behind_over_overlap);
    d["proved_by"] = proved_by;
    SL_FIELD(d, s, reordered);
    SL_FIELD(d, s, splits);
    SL_FIELD(d, s, painted);
    d["orient"] = dict_of(s.orient);
    SL_FIELD(d, s, sort_ms);
    SL_FIELD(d, s, paint_ms);
    SL_FIELD(d, s, resolve_ms);
  }
  void operator()(const ScanlineStats& s) const {
    d["primitives"] = dict_of(s.primitives);
    SL_FIELD(d, s, runs);
    SL_FIELD(d, s, segments);
    SL_FIELD(d, s, overlap_segments);
    SL_FIELD(d, s, coherent_segments);
    SL_FIELD(d, s, pixel_compares);
    SL_FIELD(d, s, setup_ms);
    SL_FIELD(d, s, scan_ms);
    SL_FIELD(d, s, resolve_ms);
  }
  void operator()(const WarnockStats& s) const {
    d["primitives"] = dict_of(s.primitives);
    SL_FIELD(d, s, areas);
    SL_FIELD(d, s, empty);
    SL_FIELD(d, s, single);
    SL_FIELD(d, s, surrounder);
    SL_FIELD(d, s, pixels);
    SL_FIELD(d, s, classified);
    SL_FIELD(d, s, max_level);
    SL_FIELD(d, s, setup_ms);
    SL_FIELD(d, s, subdivide_ms);
    SL_FIELD(d, s, resolve_ms);
  }
};

}  // namespace

py::dict stats_dict(const RenderStats& stats) {
  py::dict d;
  d["method"] = std::string(method_name(stats.method));
  SL_FIELD(d, stats, ms);
  std::visit(DetailDict{d}, stats.detail);
  return d;
}

py::dict bsp_info_dict(const BspInfo& info) {
  py::dict d;
  SL_FIELD(d, info, format_version);
  SL_FIELD(d, info, scene_hash);
  SL_FIELD(d, info, scene_triangles);
  SL_FIELD(d, info, scene_vertices);
  SL_FIELD(d, info, nodes);
  SL_FIELD(d, info, fragments);
  SL_FIELD(d, info, corners);
  SL_FIELD(d, info, lineage_steps);
  SL_FIELD(d, info, chords);
  SL_FIELD(d, info, bytes);
  py::dict options;
  SL_FIELD(options, info.options, candidates);
  SL_FIELD(options, info.options, seed);
  SL_FIELD(options, info.options, max_fragment_ratio);
  d["options"] = options;
  const BspBuildStats& s = info.stats;
  py::dict stats;
  SL_FIELD(stats, s, input_triangles);
  SL_FIELD(stats, s, degenerate_triangles);
  SL_FIELD(stats, s, nodes);
  SL_FIELD(stats, s, fragments);
  SL_FIELD(stats, s, splits);
  SL_FIELD(stats, s, max_depth);
  SL_FIELD(stats, s, mean_depth);
  stats["predicates"] = dict_of(s.predicates);
  SL_FIELD(stats, s, score_estimates);
  stats["constructions"] = dict_of(s.constructions);
  SL_FIELD(stats, s, build_ms);
  SL_FIELD(stats, s, threads);
  stats["fragment_ratio"] = s.fragment_ratio();
  d["stats"] = stats;
  return d;
}

#undef SL_FIELD

}  // namespace sightline::python
