#include "raster/view_polygons.hpp"

#include <glm/geometric.hpp>

#include "core/clip_half_space.hpp"
#include "raster/rasterize_triangle.hpp"

namespace sightline::raster {

std::vector<ViewPolygon> make_view_polygons(const Scene& scene, const PreparedView& prepared, ViewPolygonStats& stats) {
  std::vector<ViewPolygon> polygons;
  const ViewTransform& view = prepared.view;
  const auto lerp = [](const glm::dvec3& a, const glm::dvec3& b, double t) { return a + t * (b - a); };
  // Same depth as ViewTransform::to_clip's w, so clipped vertices land on w = near.
  const auto near_distance = [&](const glm::dvec3& p) { return glm::dot(p - view.eye, view.forward) - view.near; };
  for (std::uint32_t id = 0; id < scene.triangles.size(); ++id) {
    ++stats.triangles_in;
    const Triangle& t = scene.triangles[id];
    const std::array<glm::dvec3, 3> p{scene.vertices[t[0]], scene.vertices[t[1]], scene.vertices[t[2]]};
    const double f = facing(p[0], p[1], p[2], view);
    const CulledFaces culling = prepared.culling[scene.triangle_mesh[id]];
    if (culling != CulledFaces::None && is_culled(culling, f)) {
      ++stats.culled_backface;
      continue;
    }
    if ((prepared.outcodes[t[0]] & prepared.outcodes[t[1]] & prepared.outcodes[t[2]]) != 0) {
      ++stats.rejected_outcode;
      continue;
    }
    if (f == 0.0) {
      ++stats.edge_on;
      continue;
    }
    ViewPolygon polygon{id, p, {}, {}};
    if ((prepared.outcodes[t[0]] | prepared.outcodes[t[1]] | prepared.outcodes[t[2]]) & kClipNear) {
      ++stats.clipped_near;
      std::array<glm::dvec3, 4> clipped;
      const std::size_t n = clip_to_half_space(p.data(), 3, clipped.data(), near_distance, lerp);
      if (n < 3) continue;
      polygon.vertices.assign(clipped.begin(), clipped.begin() + static_cast<std::ptrdiff_t>(n));
    } else {
      polygon.vertices.assign(p.begin(), p.end());
    }
    polygons.push_back(std::move(polygon));
  }
  return polygons;
}

namespace {

// The side of a cut for the pixel ray at (x, y), as an affine function of the pixel position.
// The ray eye + t d meets the triangle's plane (normal n through a) at t = k / (n . d), k = n . (a - eye);
// its side of the cut plane (normal m through c) is the sign of m . (eye - c) + t (m . d), that is of
// g = [(m . (eye - c)) (n . d) + k (m . d)] * k, with n . d and m . d affine in (x, y).
struct CutTest {
  double g0 = 0.0, gx = 0.0, gy = 0.0;
  int side = 0;
  bool keeps(int x, int y) const {
    const double g = g0 + gx * x + gy * y;
    return side > 0 ? g >= 0.0 : g < 0.0;  // a pixel exactly on the cut goes to the front piece
  }
};

CutTest make_cut_test(const ViewPolygon& polygon, const Cut& cut, const ViewTransform& view) {
  const glm::dvec3 n = glm::cross(polygon.plane[1] - polygon.plane[0], polygon.plane[2] - polygon.plane[0]);
  const glm::dvec3 m = glm::cross(cut.plane[1] - cut.plane[0], cut.plane[2] - cut.plane[0]);
  if (view.orthographic) {
    // The ray o + t f (o(x, y) affine, f = forward) meets the triangle's plane at
    // t = n . (a - o) / (n . f), on the cut's side sign(m . (o - c) + t (m . f)), that is of
    // g = [(m . (o - c)) (n . f) + (n . (a - o)) (m . f)] (n . f): affine in (x, y).
    const double nf = glm::dot(n, view.forward), mf = glm::dot(m, view.forward);
    const glm::dvec3 o0 = view.pixel_ray_origin(0, 0);
    const glm::dvec3 ox = view.pixel_ray_origin(1, 0) - o0, oy = view.pixel_ray_origin(0, 1) - o0;
    const auto slope = [&](const glm::dvec3& step) { return (glm::dot(m, step) * nf - glm::dot(n, step) * mf) * nf; };
    const double g0 = (glm::dot(m, o0 - cut.plane[0]) * nf + glm::dot(n, polygon.plane[0] - o0) * mf) * nf;
    return {g0, slope(ox), slope(oy), cut.side};
  }
  const double k = glm::dot(n, polygon.plane[0] - view.eye);
  const double h = glm::dot(m, view.eye - cut.plane[0]);
  // d(x, y) = d0 + x dx + y dy for pixel centres.
  const glm::dvec3 d0 = view.pixel_ray_direction(0, 0);
  const glm::dvec3 dx = view.pixel_ray_direction(1, 0) - d0, dy = view.pixel_ray_direction(0, 1) - d0;
  const auto coefficient = [&](const glm::dvec3& d) { return (h * glm::dot(n, d) + k * glm::dot(m, d)) * k; };
  return {coefficient(d0), coefficient(dx), coefficient(dy), cut.side};
}

}  // namespace

void paint_view_polygon(const Scene& scene, const ViewPolygon& polygon, const PreparedView& prepared,
                        std::vector<float>& inv_w, std::vector<std::uint32_t>& ids, PrimitiveStats& stats) {
  std::vector<CutTest> tests;
  for (const Cut& cut : polygon.cuts) tests.push_back(make_cut_test(polygon, cut, prepared.view));
  SetupBatch batch;
  const std::size_t n = setup_primitive(scene, prepared, polygon.id, batch, stats);
  const std::size_t width = static_cast<std::size_t>(prepared.mapping.width);
  for (std::size_t s = 0; s < n; ++s) {
    const TriangleSetup& setup = batch[s];
    for_each_covered_pixel(setup, prepared.mapping, [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
      for (const CutTest& test : tests)
        if (!test.keeps(x, y)) return;
      const std::size_t i = static_cast<std::size_t>(y) * width + static_cast<std::size_t>(x);
      inv_w[i] = setup.inv_w_at(e0, e1, e2);
      ids[i] = polygon.id;
    });
  }
}

}  // namespace sightline::raster
