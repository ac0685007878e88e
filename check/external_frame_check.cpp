#include "check/external_frame_check.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <tbb/parallel_for.h>

#include <sightline/error.hpp>

#include "check/pixel_classifier.hpp"
#include "check/stored_depth.hpp"
#include "core/view_transform.hpp"

namespace sightline::check {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Triangle `id` projected to pixel coordinates; false when a corner is not in front of the near plane.
bool project_triangle(const Scene& scene, const ViewTransform& view, std::uint32_t id, glm::dvec2 (&p)[3]) {
  for (int k = 0; k < 3; ++k) {
    const ClipPoint c = view.to_clip(scene.vertices[scene.triangles[id][k]]);
    if (!(c.depth >= view.near)) return false;
    p[k] = {(c.x / c.w + 1.0) * 0.5 * view.width, (1.0 - c.y / c.w) * 0.5 * view.height};
  }
  return true;
}

// From `centre` to the nearest point of the projected triangle's edges.
double distance_to_edges(const glm::dvec2 (&p)[3], const glm::dvec2& centre) {
  double best = kInf;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = p[k], ab = p[(k + 1) % 3] - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(centre - a, ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::length(centre - (a + t * ab)));
  }
  return best;
}

// From pixel (x, y)'s centre to the nearest point of the projected triangle: 0 inside it, +inf
// when the triangle is not wholly in front of the near plane.
double distance_outside_px(const Scene& scene, const ViewTransform& view, int x, int y, std::uint32_t id) {
  glm::dvec2 p[3];
  if (!project_triangle(scene, view, id, p)) return kInf;
  const glm::dvec2 centre = view.pixel_sample(x, y);
  const auto side = [&](int k) {
    const glm::dvec2 a = p[k], b = p[(k + 1) % 3];
    return (b.x - a.x) * (centre.y - a.y) - (b.y - a.y) * (centre.x - a.x);
  };
  const double s0 = side(0), s1 = side(1), s2 = side(2);
  if ((s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0)) return 0.0;
  return distance_to_edges(p, centre);
}

// How far a distorted view's lens stretches one pixel of its image on the pinhole plane, at most
// (1 without a lens): the largest spectral norm of the map's Jacobian, from the steps between
// neighbouring samples, with 1% to spare for its change within a pixel.
double lens_stretch(const ViewTransform& view) {
  if (!view.distortion || view.width < 2 || view.height < 2) return 1.0;
  std::vector<double> rows(static_cast<std::size_t>(view.height), 0.0);
  tbb::parallel_for(0, view.height, [&](int y) {
    const int y0 = std::min(y, view.height - 2);
    double widest = 0.0;
    for (int x = 0; x < view.width; ++x) {
      const int x0 = std::min(x, view.width - 2);
      const glm::dvec2 s = view.pixel_sample(x0, y0);
      const glm::dvec2 a = view.pixel_sample(x0 + 1, y0) - s, b = view.pixel_sample(x0, y0 + 1) - s;
      const double sum = glm::dot(a, a) + glm::dot(b, b), det = a.x * b.y - a.y * b.x;
      widest = std::max(widest, std::sqrt(0.5 * (sum + std::sqrt(std::max(0.0, sum * sum - 4.0 * det * det)))));
    }
    rows[static_cast<std::size_t>(y)] = widest;
  });
  return std::max(1.0, 1.01 * *std::max_element(rows.begin(), rows.end()));
}

std::string describe(std::uint32_t id) { return id == kNoHit ? "background" : fmt::format("triangle {}", id); }

struct Verdict {
  PixelClass cls = PixelClass::Agree;
  std::uint32_t frame_id = kNoHit;  // the frame's surface (for a depth-only frame, the candidate chosen)
  double frame_depth = kInf, tolerance = 0.0;
  std::string reason;
};

class PixelJudge {
 public:
  PixelJudge(const ExternalFrameInputs& in, const ExternalFrame& frame, const FrameConvention& convention,
             const std::string& subject, const raycast::AllHitsCaster* all_hits)
      : in_(in),
        all_hits_(all_hits),
        frame_(frame),
        convention_(convention),
        view_(with_lens(make_view_transform(in.camera), in.lens)),
        classifier_(in.scene, view_, convention.subpixel_bits, in.local_origin),
        depth_(convention, view_, subject) {
    // The frame's tolerance is in its own pixels; through a lens the classes measure on the
    // pinhole plane, where a pixel is up to lens_stretch plane pixels long.
    const double tolerance_px = convention.edge_tolerance_px > 0.0 ? convention.edge_tolerance_px
                                                                   : Checker::snap_tolerance_px(convention.subpixel_bits);
    classifier_.use_external_renderer(tolerance_px * lens_stretch(view_));
    if (convention.ids == FrameIds::Faces) classifier_.use_face_edges();
  }

  const ViewTransform& view() const { return view_; }
  const StoredDepth& depth() const { return depth_; }

  // The frame's id without its offset: a triangle, or a file face (kNoHit: none).
  std::uint32_t scene_id(std::uint32_t stored) const {
    return stored == convention_.no_hit_id ? kNoHit : stored - convention_.id_offset;
  }
  // Triangle `id` as the frame counts surfaces.
  std::uint32_t frame_key(std::uint32_t id) const {
    return id == kNoHit || convention_.ids == FrameIds::Triangles ? id : in_.scene.face_of(id);
  }
  // The frame's surface at (x, y) as a primitive id. A face id names the face; its triangle here
  // is the reference's when the reference shows that face, else the one under (or nearest to) the
  // pixel centre. Scans the face's triangles: linear in a polygon's degree, for such pixels only.
  std::uint32_t frame_triangle(int x, int y, std::uint32_t stored, std::uint32_t r) const {
    const std::uint32_t id = scene_id(stored);
    if (id == kNoHit || convention_.ids == FrameIds::Triangles) return id;
    if (r != kNoHit && in_.scene.face_of(r) == id) return r;
    const auto [first, end] = face_triangles(in_.scene, id);
    std::uint32_t best = first;
    double best_distance = kInf;
    for (std::uint32_t t = first; t < end; ++t)
      if (const double d = distance_outside_px(in_.scene, view_, x, y, t); d < best_distance) best = t, best_distance = d;
    return best;
  }

  // The common pixels, without a Verdict: background in both (float linear z's no hit), or the
  // frame's triangle id the reference's and its float linear z within its precision of the
  // reference's (as depth_excess's first test).
  bool plainly_agrees(std::size_t i) const {
    const std::uint32_t r = in_.reference.id[i];
    if (r == kNoHit)
      return (frame_.id.empty() || frame_.id[i] == convention_.no_hit_id) && (frame_.depth.empty() || depth_.plain_no_hit(frame_.depth[i]));
    if (frame_.id.empty() || convention_.ids != FrameIds::Triangles || frame_.id[i] != r + convention_.id_offset ||
        frame_.id[i] == convention_.no_hit_id)
      return false;
    if (frame_.depth.empty()) return true;
    const double stored = frame_.depth[i];
    if (!depth_.plain_float_z(stored)) return false;
    const DepthReading reading = depth_.read(stored, 0, 0);  // a plain float z: no pixel to name
    const double reference = in_.reference.depth[i];
    return std::abs(reading.depth - reference) + 0x1p-23 * reference <= reading.tolerance;
  }

  Verdict judge(int x, int y) const {
    const std::size_t i = in_.reference.index(x, y);
    const std::uint32_t r = in_.reference.id[i];
    const bool has_ids = !frame_.id.empty(), has_depth = !frame_.depth.empty();
    const DepthReading reading = has_depth ? depth_.read(frame_.depth[i], x, y) : DepthReading{};
    Verdict v;
    v.frame_depth = reading.hit ? reading.depth : kInf;
    v.tolerance = reading.tolerance;
    if (has_ids) {
      v.frame_id = frame_triangle(x, y, frame_.id[i], r);
      if (v.frame_id != r) classify(x, y, r, v);
      if (has_depth && v.cls != PixelClass::Error && v.cls != PixelClass::Coverage) check_depth(x, y, reading, v);
      return v;
    }
    if (!reading.hit) {
      if (r != kNoHit) classify(x, y, r, v);
      return v;
    }
    choose_candidate(x, y, r, reading, v);
    return v;
  }

 private:
  // The classes of a pixel whose surface differs from the reference's; a hit against background,
  // away from edges, is coverage.
  void classify(int x, int y, std::uint32_t r, Verdict& v) const {
    Classification c = classifier_.classify(x, y, v.frame_id, r, tie_slack(x, y, v.frame_id, r));
    if (c.cls == PixelClass::Error && (v.frame_id == kNoHit || r == kNoHit)) c.cls = PixelClass::Coverage;
    v.cls = c.cls;
    v.reason = std::move(c.reason);
  }

  // What a renderer's own float32 arithmetic adds to the depth it writes for triangle `id`:
  // - its vertex transform of world coordinates: 2^-23 (max_v |v| + |eye|) in clip z, grown by
  //   the depth kind's transform_gain;
  // - its plane set-up: the depth's gradient is a quotient of two differences of products
  //   (dz1 dy2 - dz2 dy1 over dx1 dy2 - dx2 dy1), each of terms up to L^2 (L the longest projected
  //   edge, in pixels) and carrying three float32 roundings of 2^-24 of them, so a relative error
  //   of up to 6 2^-24 L^2 / 2A (2A twice the projected area) each, 3 2^-22 L^2 / 2A together:
  //   large for slivers, times the triangle's depth range. (llvmpipe measured at 3.6 2^-23 on a
  //   skybox sliver of oa_sago2 a quarter pixel wide.)
  double renderer_float_slack(std::uint32_t id, double depth) const {
    const Triangle& t = in_.scene.triangles[id];
    const double eye = glm::length(view_.eye);
    double extent = 0.0, lo = kInf, hi = 0.0;
    glm::dvec2 p[3];
    bool projectable = true;
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3& v = in_.scene.vertices[t[k]];
      extent = std::max(extent, glm::length(v) + eye);
      const ClipPoint c = view_.to_clip(v);
      lo = std::min(lo, c.depth);
      hi = std::max(hi, c.depth);
      projectable = projectable && (view_.orthographic || c.w > 0.5 * view_.near);
      if (projectable) p[k] = {(c.x / c.w + 1.0) * 0.5 * view_.width, (1.0 - c.y / c.w) * 0.5 * view_.height};
    }
    double slack = depth_.transform_gain(depth) * 0x1p-23 * extent;
    if (projectable) {
      const glm::dvec2 e0 = p[1] - p[0], e1 = p[2] - p[0], e2 = p[2] - p[1];
      const double twice_area = std::abs(e0.x * e1.y - e0.y * e1.x);
      const double longest2 = std::max({glm::dot(e0, e0), glm::dot(e1, e1), glm::dot(e2, e2)});
      if (twice_area > 0.0) slack += 3.0 * 0x1p-22 * (longest2 / twice_area) * (hi - lo);
    }
    return slack;
  }

  // How far apart the frame's surface and the reference's can be at (x, y) and still tie in the
  // renderer's own depth test: the precision of its depth kind at the farther of the two (for a frame
  // of ids alone, the convention's depth buffer), and its float32 arithmetic for each.
  double tie_slack(int x, int y, std::uint32_t frame_id, std::uint32_t r) const {
    if (frame_id == kNoHit || r == kNoHit) return 0.0;
    const double dm = classifier_.plane_depth(x, y, frame_id, nullptr), dr = classifier_.plane_depth(x, y, r, nullptr);
    if (!std::isfinite(dm) || !std::isfinite(dr) || !(dm > 0.0) || !(dr > 0.0)) return 0.0;
    return depth_.precision_at(std::max(dm, dr), x, y) + renderer_float_slack(frame_id, dm) + renderer_float_slack(r, dr);
  }

  // How far the frame's depth is outside the precision of triangle `id`'s plane depth at the centre
  // (<= 0: within it): the stored depth's precision, the plane moved by its gradient times the
  // snapping tolerance, and the renderer's float32 arithmetic.
  double depth_excess(int x, int y, std::uint32_t id, const DepthReading& reading, double* plane) const {
    // The reference's own surface: its float32 depth is the plane's to 2^-24, so a frame depth that
    // close to it is within the precision without the plane's gradient.
    const std::size_t i = in_.reference.index(x, y);
    if (id == in_.reference.id[i]) {
      const double reference = in_.reference.depth[i];
      if (std::abs(reading.depth - reference) + 0x1p-23 * reference <= reading.tolerance) {
        *plane = reference;
        return -1.0;  // within (the exact excess is not needed)
      }
    }
    double gradient = 0.0;
    *plane = classifier_.plane_depth(x, y, id, &gradient);
    if (!std::isfinite(*plane)) return kInf;
    const double slack = reading.tolerance + (std::isfinite(gradient) ? gradient : 0.0) * classifier_.snap_tolerance_px() +
                         renderer_float_slack(id, *plane);
    return std::abs(reading.depth - *plane) - slack;
  }

  void check_depth(int x, int y, const DepthReading& reading, Verdict& v) const {
    if (v.frame_id == kNoHit) {
      if (reading.hit) {
        v.cls = PixelClass::Depth;
        v.reason = fmt::format("the id says background but the depth is {:.9g}", reading.depth);
      }
      return;
    }
    if (!reading.hit) {
      v.cls = PixelClass::Depth;
      v.reason = fmt::format("the id is {} but the depth says no hit", describe(v.frame_id));
      return;
    }
    double plane = 0.0;
    const double excess = depth_excess(x, y, v.frame_id, reading, &plane);
    if (excess > 0.0) {
      v.cls = PixelClass::Depth;
      v.reason = fmt::format("{} is at depth {:.9g} on the pixel-centre ray, the frame says {:.9g} (off by {:.3g}, precision {:.3g})",
                             describe(v.frame_id), plane, reading.depth, std::abs(reading.depth - plane), std::abs(reading.depth - plane) - excess);
    }
  }

  // A depth-only frame: the surface is the candidate whose plane depth is nearest the frame's.
  void choose_candidate(int x, int y, std::uint32_t r, const DepthReading& reading, Verdict& v) const {
    double plane = 0.0;
    if (r != kNoHit && depth_excess(x, y, r, reading, &plane) <= 0.0) {
      v.frame_id = r;
      return;
    }
    std::vector<std::uint32_t> candidates;
    if (r != kNoHit) candidates.push_back(r);
    // Every triangle on the pixel-centre ray and on eight rays around it, on a circle wider than
    // the edge tolerance (so a triangle whose edge passes within the tolerance of the centre
    // covers one of them, unless only a corner of it pokes in).
    // (Around a distorted pixel's sample, on the pinhole plane.)
    const double radius = 2.0 * classifier_.snap_tolerance_px() + 1e-3;
    const glm::dvec2 sample = view_.pixel_sample(x, y);
    for (int k = -1; k < 8; ++k) {
      const double a = k * std::numbers::pi / 4.0, dx = k < 0 ? 0.0 : radius * std::cos(a), dy = k < 0 ? 0.0 : radius * std::sin(a);
      const double ndc_x = 2.0 * (sample.x + dx) / view_.width - 1.0, ndc_y = 1.0 - 2.0 * (sample.y + dy) / view_.height;
      const glm::dvec3 direction = view_.orthographic ? view_.forward : view_.ndc_ray_direction(ndc_x, ndc_y);
      for (const raycast::LayerHit& hit : all_hits_->hits(view_, view_.ndc_ray_origin(ndc_x, ndc_y), direction, view_.near, view_.far))
        candidates.push_back(hit.id);
    }
    const Frame& ref = in_.reference;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= ref.width || ny >= ref.height) continue;
        const std::uint32_t id = ref.id[ref.index(nx, ny)];
        if (id != kNoHit) candidates.push_back(id);
      }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    double best = kInf, best_excess = kInf;
    for (std::uint32_t id : candidates) {
      const double excess = depth_excess(x, y, id, reading, &plane);
      if (excess < best_excess) {
        best_excess = excess;
        best = plane;
        v.frame_id = id;
      }
    }
    if (best_excess > 0.0) {
      // No surface is at that depth: at a pixel the reference hits, its surface with the depth off;
      // elsewhere a hit on background.
      v.cls = r != kNoHit ? PixelClass::Depth : PixelClass::Coverage;
      v.reason = v.frame_id == kNoHit
                     ? fmt::format("a hit at depth {:.9g} where no triangle is near the pixel centre", reading.depth)
                     : fmt::format("no surface is at depth {:.9g}: the nearest in depth is {} at {:.9g} (off by {:.3g})",
                                   reading.depth, describe(v.frame_id), best, std::abs(reading.depth - best));
      if (r != kNoHit) {
        (void)depth_excess(x, y, r, reading, &plane);
        v.reason += fmt::format("; the reference's {} is at {:.9g}", describe(r), plane);
        v.frame_id = r;
      }
      return;
    }
    if (v.frame_id != r) classify(x, y, r, v);
  }

  const ExternalFrameInputs& in_;
  const raycast::AllHitsCaster* all_hits_;  // depth-only frames
  const ExternalFrame& frame_;
  const FrameConvention& convention_;
  ViewTransform view_;
  PixelClassifier classifier_;
  StoredDepth depth_;
};

void validate(const ExternalFrameInputs& in, const ExternalFrame& frame, const FrameConvention& convention,
              const std::string& subject) {
  const Camera& camera = in.camera;
  if (frame.width != camera.width || frame.height != camera.height)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("the frame is {}x{}, the camera {}x{}", frame.width, frame.height, camera.width, camera.height));
  const std::size_t pixels = static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
  if (frame.depth.empty() && frame.id.empty()) throw Error(ErrorKind::InvalidArgument, subject, "the frame has neither depth nor ids");
  if (!frame.depth.empty() && frame.depth.size() != pixels)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("{} depth values for {} pixels", frame.depth.size(), pixels));
  if (!frame.id.empty() && frame.id.size() != pixels)
    throw Error(ErrorKind::InvalidArgument, subject, fmt::format("{} ids for {} pixels", frame.id.size(), pixels));
  const bool faces = convention.ids == FrameIds::Faces;
  const std::uint64_t surfaces = faces ? in.scene.face_count() : in.scene.triangles.size();
  if (!frame.id.empty() && std::uint64_t{convention.id_offset} + surfaces - 1 > UINT32_MAX)
    throw Error(ErrorKind::InvalidArgument, subject,
                fmt::format("id offset {}: the scene's {} {} do not fit in 32-bit ids after it", convention.id_offset, surfaces,
                            faces ? "faces" : "triangles"));
  // Linear depth with bits is an integer image (one stored unit of precision): a value between
  // integers means the bits were given for float depth, whose precision they would loosen to a unit.
  if (convention.depth_bits > 0 && (convention.depth_kind == DepthKind::Z || convention.depth_kind == DepthKind::Distance))
    for (std::size_t i = 0; i < frame.depth.size(); ++i) {
      const double d = frame.depth[i];
      if (std::isfinite(d) && d != std::floor(d))
        throw Error(ErrorKind::InvalidArgument, subject,
                    fmt::format("depth bits {} say the {} depth holds integers (one stored unit each), but pixel ({}, {}) "
                                "holds {}: depth bits go with integer images (and window depth); float depth takes none",
                                convention.depth_bits, depth_kind_name(convention.depth_kind), i % frame.width, i / frame.width, d));
    }
  for (std::size_t i = 0; i < frame.id.size(); ++i) {
    const std::uint32_t id = frame.id[i];
    if (id == convention.no_hit_id) continue;
    if (id < convention.id_offset || id - convention.id_offset >= surfaces)
      throw Error(ErrorKind::InvalidArgument, subject,
                  fmt::format("pixel ({}, {}) holds id {}: the scene's {} are ids {}..{} (id offset {})",
                              i % frame.width, i / frame.width, id, faces ? "faces" : "triangles", convention.id_offset,
                              convention.id_offset + surfaces - 1, convention.id_offset));
  }
}

// Which of two wrong pixels the report lists first: error, then coverage, then depth; among errors
// and coverage the one farther from every edge, among depth pixels the larger relative depth
// error; then row-major.
bool worse(const FramePixel& a, const FramePixel& b) {
  const auto rank = [](PixelClass c) { return c == PixelClass::Error ? 0 : c == PixelClass::Coverage ? 1 : 2; };
  if (rank(a.cls) != rank(b.cls)) return rank(a.cls) < rank(b.cls);
  const auto badness = [](const FramePixel& p) {
    if (p.cls != PixelClass::Depth) return p.edge_distance_px;
    return std::abs(p.frame_depth - p.reference_depth) / std::max(p.reference_depth, 1e-300);
  };
  const double ba = badness(a), bb = badness(b);
  if (ba != bb) return ba > bb;
  return a.y != b.y ? a.y < b.y : a.x < b.x;
}

// The `most` worst of `pixels`, worst first.
void keep_worst(std::vector<FramePixel>& pixels, std::size_t most) {
  if (pixels.size() > most) {
    std::nth_element(pixels.begin(), pixels.begin() + static_cast<std::ptrdiff_t>(most), pixels.end(), worse);
    pixels.resize(most);
  }
  std::sort(pixels.begin(), pixels.end(), worse);
}

// How many pixels disagree with the reference in the crudest sense (another id, or hit against
// background, or a depth 1% off), with the frame as given or flipped upside down.
std::uint64_t crude_mismatches(const PixelJudge& judge, const ExternalFrame& frame, const Frame& reference, bool flipped) {
  std::uint64_t mismatches = 0;
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const int fy = flipped ? frame.height - 1 - y : y;
      const std::size_t at = static_cast<std::size_t>(fy) * frame.width + x, i = reference.index(x, y);
      const std::uint32_t r = reference.id[i];
      if (!frame.id.empty()) {
        mismatches += judge.scene_id(frame.id[at]) != judge.frame_key(r);
        continue;
      }
      const DepthReading d = judge.depth().read(frame.depth[at], x, fy);
      if (d.hit != (r != kNoHit)) ++mismatches;
      else if (d.hit && std::abs(d.depth - reference.depth[i]) > 0.01 * reference.depth[i]) ++mismatches;
    }
  return mismatches;
}

}  // namespace

double edge_distance_px(const Scene& scene, const ViewTransform& view, int x, int y, std::uint32_t id) {
  glm::dvec2 p[3];
  if (id == kNoHit || !project_triangle(scene, view, id, p)) return kInf;
  return distance_to_edges(p, view.pixel_sample(x, y));
}

FrameCheck check_external_frame(const ExternalFrameInputs& in, const ExternalFrame& frame, const FrameConvention& convention,
                                const std::string& subject, std::size_t max_listed) {
  validate(in, frame, convention, subject);
  // Built before the rows run: a lazy build inside them could deadlock (a worker waiting in the
  // build's own parallel tasks on the lock its row holds).
  const raycast::AllHitsCaster* all_hits = frame.id.empty() ? &in.all_hits() : nullptr;
  const PixelJudge judge(in, frame, convention, subject, all_hits);
  FrameCheck result;
  result.width = frame.width;
  result.height = frame.height;
  result.classes.assign(in.reference.pixel_count(), PixelClass::Agree);
  struct Row {
    std::array<std::uint64_t, kPixelClassCount> counts{};
    std::vector<FramePixel> listed;
  };
  std::vector<Row> rows(static_cast<std::size_t>(frame.height));
  try {
    tbb::parallel_for(0, frame.height, [&](int y) {
      Row& row = rows[static_cast<std::size_t>(y)];
      for (int x = 0; x < frame.width; ++x) {
        const std::size_t i = in.reference.index(x, y);
        if (judge.plainly_agrees(i)) {  // result.classes[i] is Agree already
          ++row.counts[static_cast<std::size_t>(PixelClass::Agree)];
          continue;
        }
        Verdict v = judge.judge(x, y);
        result.classes[i] = v.cls;
        ++row.counts[static_cast<std::size_t>(v.cls)];
        const bool wrong = v.cls == PixelClass::Depth || v.cls == PixelClass::Coverage || v.cls == PixelClass::Error;
        if (!wrong || max_listed == 0) continue;
        const std::uint32_t r = in.reference.id[i];
        const double edge = std::min(edge_distance_px(in.scene, judge.view(), x, y, v.frame_id),
                                     edge_distance_px(in.scene, judge.view(), x, y, r));
        row.listed.push_back({x, y, v.cls, v.frame_id, r, v.frame_depth, double(in.reference.depth[i]), v.tolerance, edge,
                              std::move(v.reason)});
        if (row.listed.size() >= 2 * max_listed) keep_worst(row.listed, max_listed);
      }
    });
  } catch (const Error&) {
    // Unreadable depth: refused at the first such pixel in row order, whichever row threw first.
    for (int y = 0; y < frame.height; ++y)
      for (int x = 0; x < frame.width && !frame.depth.empty(); ++x) judge.depth().read(frame.depth[in.reference.index(x, y)], x, y);
    throw;
  }
  for (Row& row : rows) {
    for (std::size_t c = 0; c < kPixelClassCount; ++c) result.counts[c] += row.counts[c];
    for (FramePixel& p : row.listed) result.listed.push_back(std::move(p));
  }
  keep_worst(result.listed, max_listed);

  if (result.wrong_pixels() * 100 >= result.classes.size() && frame.height > 1) {
    const std::uint64_t as_given = crude_mismatches(judge, frame, in.reference, false);
    const std::uint64_t flipped = crude_mismatches(judge, frame, in.reference, true);
    if (flipped * 4 < as_given)
      result.diagnosis = fmt::format(
          "the frame looks flipped vertically: {} pixels disagree with the reference as given, {} with its rows reversed "
          "(row 0 is the top row here; glReadPixels returns the bottom row first)",
          as_given, flipped);
  }
  return result;
}

}  // namespace sightline::check
