// sightline::Checker: the one check pipeline (reference, render, classify, colour), used by the
// command, `stress`, the benchmarks and the tests alike.
#include <sightline/checker.hpp>

#include <cmath>
#include <fmt/format.h>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "bsp/render_painter.hpp"
#include "check/certified_reference.hpp"
#include "check/color_comparison.hpp"
#include "check/external_frame_check.hpp"
#include "check/frame_comparison.hpp"
#include "core/clock.hpp"
#include "core/memory_budget.hpp"
#include "core/view_transform.hpp"
#include "engine/renderer_p.hpp"

namespace sightline {

Checker::Checker(const Renderer& renderer) : renderer_(&renderer) {}

Frame Checker::reference(const Camera& camera, std::uint64_t memory_budget_bytes, ReferenceStats* stats, bool color) const {
  validate_camera(camera, "camera");
  MemoryLedger ledger(memory_budget_bytes);
  const engine::RendererState& impl = *renderer_->state_;
  const raycast::RayCaster& caster = impl.ray_caster(&ledger);
  const auto start = StageClock::now();
  Frame frame = caster.render(camera, nullptr, &ledger, color);
  const double trace_ms = elapsed_ms(start);
  const ViewTransform view = make_view_transform(camera);
  const std::shared_ptr<const LensPoints> lens = caster.lens_points(view);
  const std::shared_ptr<const raster::PlaneGroups> planes = impl.plane_groups();
  ReferenceStats certified = check::certify_reference(renderer_->scene(), camera, impl.all_hits_caster(&ledger),
                                                      caster.local_origin(), frame, lens,
                                                      lens ? impl.plane_samples(with_lens(view, lens)) : nullptr, planes.get());
  impl.note_depth_ties(certified.near_tie);  // many: the plane groups, for the next frame's ties
  certified.trace_ms = trace_ms;
  if (stats) *stats = certified;
  return frame;
}

FrameComparison Checker::compare(const Camera& camera, const Frame& frame, int subpixel_bits, const Frame* reference,
                                 std::size_t max_listed_errors) const {
  validate_camera(camera, "camera");
  if (subpixel_bits < 1 || subpixel_bits > kMaxSubpixelBits)
    throw Error(ErrorKind::InvalidArgument, "subpixel_bits",
                fmt::format("must be in 1..{}, got {}", kMaxSubpixelBits, subpixel_bits));
  if (frame.width != camera.width || frame.height != camera.height || frame.id.size() != frame.pixel_count() ||
      frame.depth.size() != frame.pixel_count())
    throw Error(ErrorKind::InvalidArgument, "frame",
                fmt::format("a {}x{} frame (with {} ids, {} depths) does not match the {}x{} camera", frame.width,
                            frame.height, frame.id.size(), frame.depth.size(), camera.width, camera.height));
  const raycast::RayCaster& caster = renderer_->state_->ray_caster();
  Frame own;
  if (!reference) {
    own = this->reference(camera, 0, nullptr, false);
    reference = &own;
  }
  return check::compare_frames(renderer_->scene(), camera, frame, *reference, subpixel_bits, caster.local_origin(),
                               max_listed_errors, caster.lens_points(make_view_transform(camera)));
}

FrameCheck Checker::check_frame(const Camera& camera, const ExternalFrame& frame, const FrameConvention& convention,
                                const std::string& subject, std::size_t max_listed, Frame* reference_out) const {
  validate_camera(camera, "camera");
  if (convention.subpixel_bits < 1 || convention.subpixel_bits > kMaxSubpixelBits)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("subpixel bits must be in 1..{}, got {}", kMaxSubpixelBits, convention.subpixel_bits));
  if (!(convention.edge_tolerance_px >= 0.0 && convention.edge_tolerance_px <= kMaxImageSide))
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("the edge tolerance must be a distance in pixels from 0 to {} (the largest image side), got {}",
                            kMaxImageSide, convention.edge_tolerance_px));
  const engine::RendererState& impl = *renderer_->state_;
  ReferenceStats reference_stats;
  Frame reference = this->reference(camera, 0, &reference_stats, reference_out != nullptr);
  const check::ExternalFrameInputs inputs{renderer_->scene(), camera, reference, impl.ray_caster().local_origin(),
                                          [&impl]() -> const raycast::AllHitsCaster& { return impl.all_hits_caster(); },
                                          impl.ray_caster().lens_points(make_view_transform(camera))};
  FrameCheck result = check::check_external_frame(inputs, frame, convention, subject, max_listed);
  result.reference = reference_stats;
  if (reference_out) *reference_out = std::move(reference);
  return result;
}

MethodCheck Checker::check(const Camera& camera, Method method, const CheckOptions& options, const Frame* reference) const {
  const Scene& scene = renderer_->scene();
  const engine::RendererState& impl = *renderer_->state_;
  Frame own;
  if (!reference) {
    own = this->reference(camera, options.render.memory_budget_bytes);
    reference = &own;
  }
  const bool colors = options.compare_colors && bsp::has_translucency(scene);
  RenderOptions render = options.render;
  render.record_layers = render.record_layers || colors;
  const auto start = StageClock::now();
  RenderResult rendered = renderer_->render(camera, method, render);
  MethodCheck result;
  result.method = method;
  result.frame_ms = elapsed_ms(start);
  result.render_stats = rendered.stats;
  result.comparison = compare(camera, rendered.frame, render.subpixel_bits, reference, options.max_listed_errors);
  if (colors && rendered.composited) {
    MemoryLedger ledger(options.render.memory_budget_bytes);
    const raycast::AllHitsCaster& all_hits = impl.all_hits_caster(&ledger);
    result.color = check::compare_colors(scene, camera, rendered.frame, rendered.layers, all_hits.render(camera, nullptr, &ledger), all_hits,
                                         render.subpixel_bits, impl.ray_caster().local_origin());
  }
  return result;
}

ViewCheck Checker::check_view(const std::string& name, const Camera& camera, std::span<const Method> methods,
                              const CheckOptions& options) const {
  validate_camera(camera, name);
  ViewCheck view;
  view.name = name;
  view.camera = camera;
  const auto start = StageClock::now();
  Frame reference = this->reference(camera, options.render.memory_budget_bytes, &view.reference_stats, options.keep_reference);
  view.reference_ms = elapsed_ms(start);
  for (const Method method : methods) view.methods.push_back(check(camera, method, options, &reference));
  if (options.keep_reference) view.reference = std::move(reference);
  return view;
}

std::vector<ViewCheck> Checker::check_views(std::span<const std::pair<std::string, Camera>> views,
                                            std::span<const Method> methods, const CheckOptions& options,
                                            const Progress& progress) const {
  std::vector<ViewCheck> results;
  results.reserve(views.size());
  // What is kept of every view until the end: each method's class per pixel (and the reference).
  MemoryLedger kept(options.render.memory_budget_bytes);
  for (const auto& [name, camera] : views) {
    const std::uint64_t pixels = static_cast<std::uint64_t>(camera.width) * static_cast<std::uint64_t>(camera.height);
    kept.reserve(pixels * (methods.size() * sizeof(PixelClass) + (options.keep_reference ? frame_bytes(1, 1) : 0)),
                 fmt::format("the results of view {} of {} (kept until the end)", results.size() + 1, views.size()));
    results.push_back(check_view(name, camera, methods, options));
    if (progress && !progress(results.size(), views.size())) throw Cancelled("check");
  }
  return results;
}

double Checker::snap_tolerance_px(int subpixel_bits) {
  return std::sqrt(2.0) * std::ldexp(1.0, -(subpixel_bits + 1)) * (1.0 + 0x1p-10);
}

}  // namespace sightline
