#include "survey/run_view.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <span>

#include <sightline/checker.hpp>
#include <sightline/error.hpp>
#include <sightline/visibility.hpp>

#include "core/clock.hpp"

namespace sightline::survey {
namespace {

std::uint64_t count_not_in(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  std::uint64_t n = 0;
  auto j = b.begin();
  for (const std::uint32_t id : a) {
    j = std::lower_bound(j, b.end(), id);
    if (j == b.end() || *j != id) ++n;
  }
  return n;
}

CheckCounts check_counts(const ComparisonStats& s) {
  const ClassCounts all = s.all();
  return {s.agree, all.edge, all.depth_tie, all.error, s.depth_rel_max};
}

ViewRecord record_head(const ViewSpec& view) {
  ViewRecord r;
  r.index = view.index;
  r.kind = view.kind;
  r.name = view.name;
  r.line = view.line;
  r.cell = view.cell;
  r.point = view.point;
  r.face = view.face;
  r.camera = view.camera;
  return r;
}

ExactResult exact_set(const Renderer& renderer, const Camera& camera, const RenderOptions& options) {
  const auto start = StageClock::now();
  FaceVisibilityOptions exact;
  exact.mode = FaceMode::Exact;
  exact.render = options;
  exact.per_view = true;
  const FaceVisibility seen = visible_faces(renderer, std::span<const Camera>(&camera, 1), exact);
  ExactResult e;
  e.ids = seen.per_view.front();
  e.visible_triangles = e.ids.size();
  e.error_bound_px2 = seen.error_bound_px2.front();
  e.areas_px2.reserve(e.ids.size());
  for (const double a : seen.per_view_area.front()) {
    e.visible_px2 += a;
    // float32 in the record; a positive area stays positive (no area comes near float's range).
    e.areas_px2.push_back(std::max(static_cast<float>(a), std::numeric_limits<float>::denorm_min()));
  }
  e.ms = elapsed_ms(start);
  return e;
}

}  // namespace

ViewRecord run_view(const Renderer& renderer, const SurveyPlan& plan, const ViewSpec& view, int threads) {
  const auto start = StageClock::now();
  ViewRecord r = record_head(view);
  if (!view.error.empty()) {
    r.error = view.error;
    r.ms = elapsed_ms(start);
    return r;
  }
  RenderOptions options = plan.render;
  options.color = false;
  options.threads = threads;
  try {
    // One reference frame per view, shared by every method's check.
    const Checker checker(renderer);
    Frame reference;
    if (plan.check) {
      const auto t = StageClock::now();
      reference = checker.reference(view.camera);
      r.reference_ms = elapsed_ms(t);
    }
    // The ids every other set is compared with: the exact set, or the first method's.
    std::vector<std::uint32_t> first_ids;
    if (plan.exact) {
      r.exact = exact_set(renderer, view.camera, options);
      first_ids = r.exact->ids;
    }
    for (std::size_t i = 0; i < plan.methods.size(); ++i) {
      const auto t = StageClock::now();
      MethodResult m;
      m.method = plan.methods[i];
      // Each worker thread renders into its own result, kept from view to view: its buffers are
      // faulted in once, not once per view.
      thread_local RenderResult rendered;
      renderer.render(view.camera, m.method, options, rendered);
      std::vector<std::uint32_t> ids = visible_triangles(rendered.frame);
      m.covered_pixels = covered_pixels(rendered.frame);
      m.visible_triangles = ids.size();
      if (plan.check)
        m.check = check_counts(
            checker.compare(view.camera, rendered.frame, options.subpixel_bits, &reference, 0).stats);
      if (i == 0 && !plan.exact) {
        first_ids = ids;
        m.ids = std::move(ids);
      } else {
        m.only_here = count_not_in(ids, first_ids);
        m.only_first = count_not_in(first_ids, ids);
      }
      m.ms = elapsed_ms(t);
      r.methods.push_back(std::move(m));
    }
  } catch (const Cancelled&) {
    throw;
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::Internal) throw;  // a bug propagates; only the view's own errors become records
    r.methods.clear();
    r.error = e.what();
  }
  r.ms = elapsed_ms(start);
  return r;
}

}  // namespace sightline::survey
