#include "app/stress/stress_cases.hpp"

#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>

#include "mesh/camera_fit.hpp"
#include "mesh/scene_builder.hpp"
#include "core/view_transform.hpp"

namespace sightline::stress {
namespace {

using V = glm::dvec3;

Camera look(V eye, V target, int size, double near = 0.05, double far = 100.0) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = std::abs(glm::normalize(target - eye).y) > 0.99 ? V(1, 0, 0) : V(0, 1, 0);
  c.fov_y_deg = 50;
  c.width = c.height = size;
  c.near = near;
  c.far = far;
  return c;
}

StressCase make_case(std::string family, std::string severity, std::string expectation) {
  StressCase c;
  c.family = std::move(family);
  c.severity = std::move(severity);
  c.expectation = std::move(expectation);
  c.scene.source = "stress/" + c.family + "/" + c.severity;
  return c;
}

void append_quad(Scene& s, V a, V b, V c, V d, const std::string& name) {
  append_mesh(s, {a, b, c, d}, {{0, 1, 2}, {0, 2, 3}}, name);
}

// Stacks of eight tilted parallel quads separated by `gap` of their size.
StressCase near_coplanar(double gap, int size) {
  StressCase c = make_case("near_coplanar", fmt::format("{:g}", gap),
                           "layers closer than float32 depth precision tie: disagreements are depth_tie or edge, never error");
  const V n = glm::normalize(V(0.2, 0.3, 1.0)), u = glm::normalize(glm::cross(n, V(0, 1, 0))), v = glm::cross(n, u);
  for (int k = 0; k < 8; ++k) {
    const V o = n * (gap * k);
    const double shift = 0.07 * k;  // offset layers so every layer is the front one somewhere
    append_quad(c.scene, o - u + v * shift - v, o + u + v * shift - v, o + u + v * shift + v, o - u + v * shift + v,
                fmt::format("layer{}", k));
  }
  c.cameras = {look(V(0.4, 0.5, 3.0), V(0, 0, 0), size), look(V(-2.5, 0.2, 1.0), V(0, 0, 0), size)};
  return c;
}

// A closed box, an exact duplicate of it, and back-to-back (reversed) copies of two faces.
StressCase duplicates(int size) {
  StressCase c = make_case("duplicates_back_to_back", "exact",
                           "exact duplicates and back-to-back faces tie: depth_tie or edge, never error");
  append_box(c.scene, V(-1, -1, -1), V(1, 1, 1), "box");
  append_box(c.scene, V(-1, -1, -1), V(1, 1, 1), "duplicate");
  append_mesh(c.scene, {V(-1, -1, 1), V(1, -1, 1), V(1, 1, 1)}, {{0, 2, 1}}, "reversed");
  c.cameras = {look(V(2.5, 1.8, 3.2), V(0, 0, 0), size), look(V(0, 0, 0.5), V(0, 0, 2), size, 0.01)};
  return c;
}

// Pairs of triangles crossing each other at a grazing angle.
StressCase grazing(double angle, int size) {
  StressCase c = make_case("grazing_interpenetration", fmt::format("{:g} rad", angle),
                           "along the intersection line pixels are depth_tie; elsewhere the nearer face wins");
  for (int k = 0; k < 4; ++k) {
    const double y = -0.9 + 0.6 * k, t = std::tan(angle);
    append_mesh(c.scene, {V(-1.5, y, -t * 1.5), V(1.5, y, t * 1.5), V(0, y + 0.5, 0)}, {{0, 1, 2}}, fmt::format("a{}", k));
    append_mesh(c.scene, {V(-1.5, y + 0.05, t * 1.5), V(1.5, y + 0.05, -t * 1.5), V(0.1, y + 0.45, 0)}, {{0, 1, 2}},
                fmt::format("b{}", k));
  }
  c.cameras = {look(V(0.2, 0.1, 4.0), V(0, 0, 0), size), look(V(1.5, 0.3, 3.0), V(0, 0, 0), size)};
  return c;
}

// Needles and slivers of a given aspect ratio, fanned around a point.
StressCase slivers(double aspect, int size) {
  StressCase c = make_case("needles_slivers", fmt::format("aspect {:g}", aspect),
                           "slivers cover exactly the pixel centres inside them: disagreements are edge, never error");
  std::vector<V> vertices;
  std::vector<Triangle> triangles;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * std::numbers::pi * k / 64;
    const V dir(std::cos(a), std::sin(a), 0.0), side(-std::sin(a), std::cos(a), 0.0);
    const double length = 1.5, width = length / aspect;
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.push_back(dir * 0.05);
    vertices.push_back(dir * length + side * width + V(0, 0, 0.01 * (k % 3)));
    vertices.push_back(dir * length - side * width);
    triangles.push_back({base, base + 1, base + 2});
  }
  append_mesh(c.scene, vertices, triangles, "needles");
  c.cameras = {look(V(0.1, 0.2, 3.5), V(0, 0, 0), size), look(V(2.0, -1.0, 2.5), V(0, 0, 0), size)};
  return c;
}

// A big triangle whose long edge is shared, T-junction style, by a fan of small ones.
StressCase t_junctions(int pieces, int size) {
  StressCase c = make_case("t_junctions", fmt::format("{} pieces", pieces),
                           "T-junction vertices lie exactly on the long edge (dyadic positions): no hit/miss errors, no cracks");
  append_mesh(c.scene, {V(-1, 0, 0), V(1, 0, 0), V(0, 1, 0)}, {{0, 1, 2}}, "big");
  std::vector<V> v{V(0, -1, 0)};
  std::vector<Triangle> t;
  for (int k = 0; k <= pieces; ++k) v.push_back(V(-1.0 + 2.0 * k / pieces, 0, 0));
  for (int k = 0; k < pieces; ++k) t.push_back({0, static_cast<std::uint32_t>(k + 2), static_cast<std::uint32_t>(k + 1)});
  append_mesh(c.scene, v, t, "fan");
  c.cameras = {look(V(0.1, 0.05, 2.5), V(0, 0, 0), size), look(V(-0.6, 0.4, 1.8), V(0, 0, 0), size)};
  return c;
}

// A fan whose centre and spokes project exactly onto pixel centres of the first camera.
StressCase pixel_centre_fan(int spokes, int size) {
  StressCase c = make_case("pixel_centre_fan", fmt::format("{} spokes", spokes),
                           "shared edges through pixel centres: every centre inside is covered exactly once (no hit/miss "
                           "errors); edge pixels only");
  const Camera camera = look(V(0, 0, 3), V(0, 0, 0), size, 0.5, 10);
  const ViewTransform view = make_view_transform(camera);
  // A point on the plane z = 0 seen through the centre of pixel (x, y).
  const auto on_pixel = [&](int x, int y) {
    const V d = view.pixel_ray_direction(x, y);
    return view.eye + d * (-view.eye.z / d.z);
  };
  const int mid = size / 2, r = size / 3;
  std::vector<V> v{on_pixel(mid, mid)};
  std::vector<Triangle> t;
  for (int k = 0; k < spokes; ++k) {
    const double a = 2 * std::numbers::pi * k / spokes;
    v.push_back(on_pixel(mid + static_cast<int>(std::lround(r * std::cos(a))), mid + static_cast<int>(std::lround(r * std::sin(a)))));
  }
  for (int k = 0; k < spokes; ++k)
    t.push_back({0, static_cast<std::uint32_t>(1 + (k + 1) % spokes), static_cast<std::uint32_t>(1 + k)});
  append_mesh(c.scene, v, t, "fan");
  c.cameras = {camera, look(V(0.3, -0.2, 2.0), V(0, 0, 0), size)};
  return c;
}

// The same small interpenetrating scene translated far from the origin.
StressCase far_from_origin(double offset, int size, bool beyond) {
  StressCase c = make_case("far_from_origin", fmt::format("{:g}", offset),
                           beyond ? "beyond the supported offset (2^30 times the scene size): refused with a clear error"
                                  : "translation changes nothing: zero error pixels, depths within float32 precision");
  c.expect_refusal = beyond;
  const V o(offset, offset * 0.5, -offset * 0.25);
  append_box(c.scene, o + V(-0.5, -0.5, -0.5), o + V(0.5, 0.5, 0.5), "box");
  append_mesh(c.scene, {o + V(-1, -0.2, -1), o + V(1, 0.3, -1), o + V(0, 0.1, 1.2)}, {{0, 1, 2}}, "cutter");
  c.cameras = {look(o + V(1.8, 1.2, 2.4), o, size, 0.1, 20), look(o + V(-2.2, 0.4, -1.5), o, size, 0.1, 20)};
  return c;
}

// Many triangles smaller than a pixel.
StressCase subpixel(double pixels, int size, unsigned seed) {
  StressCase c = make_case("subpixel", fmt::format("{:g} px", pixels),
                           "sub-pixel triangles win only the centres they contain: edge pixels, never error");
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double scale = pixels * 2.0 / size;  // world units per pixel at the target distance ~ 2/size
  std::vector<V> v;
  std::vector<Triangle> t;
  for (int k = 0; k < 20000; ++k) {
    const V centre(u(rng), u(rng), 0.3 * u(rng));
    const auto base = static_cast<std::uint32_t>(v.size());
    for (int j = 0; j < 3; ++j) v.push_back(centre + scale * V(u(rng), u(rng), u(rng)));
    t.push_back({base, base + 1, base + 2});
  }
  append_mesh(c.scene, v, t, "dust");
  c.cameras = {look(V(0, 0, 2.4), V(0, 0, 0), size), look(V(1.5, 0.5, 1.9), V(0, 0, 0), size)};
  return c;
}

// Huge triangles crossing the near plane and leaving the guard band.
StressCase huge(double extent, int size) {
  StressCase c = make_case("huge_near_plane", fmt::format("{:g}", extent),
                           "clipped only where needed, without holes or spikes: zero error pixels");
  append_mesh(c.scene, {V(-extent, -1, extent), V(extent, -1, extent), V(0, -1, -extent)}, {{0, 1, 2}}, "floor");
  append_mesh(c.scene, {V(-extent, -extent, -5), V(extent, -extent, -5), V(0, extent, -5)}, {{0, 1, 2}}, "wall");
  append_box(c.scene, V(-0.5, -1, -3), V(0.5, 0, -2), "block");
  c.cameras = {look(V(0, 0, 0), V(0, -0.3, -1), size, 0.01, 1e9), look(V(0.3, -0.999, 0.5), V(0, -0.9, -4), size, 0.001, 1e9)};
  return c;
}

// Degenerate faces mixed with ordinary ones: repeated vertices, collinear vertices.
StressCase degenerate(int size) {
  StressCase c = make_case("degenerate_faces", "zero area",
                           "degenerate faces keep their ids and never win a pixel; the rest renders normally");
  append_mesh(c.scene,
              {V(-1, -1, 0), V(1, -1, 0), V(1, 1, 0), V(-1, 1, 0), V(0, 0, 0.5), V(0.5, 0.5, 0.5), V(0.25, 0.25, 0.5)},
              {{0, 1, 2}, {0, 0, 1}, {4, 5, 6}, {2, 2, 2}, {0, 2, 3}, {4, 6, 5}}, "mixed");
  c.cameras = {look(V(0.2, 0.3, 2.5), V(0, 0, 0), size), look(V(2, 0.1, 0.5), V(0, 0, 0.2), size)};
  return c;
}

// Eye exactly on a triangle's plane (a BSP splitting plane), and eye inside a closed box.
StressCase eye_on_plane(int size) {
  StressCase c = make_case("eye_on_plane_or_inside", "exact",
                           "edge-on faces are invisible; from inside a closed box its faces are seen (no culling)");
  append_box(c.scene, V(-2, -2, -2), V(2, 2, 2), "room");
  append_mesh(c.scene, {V(-1, -1, 0), V(1, -1, 0), V(0, 1, 0)}, {{0, 1, 2}}, "pane");  // the plane z = 0
  append_box(c.scene, V(0.3, -0.5, -1.2), V(0.9, 0.2, -0.4), "crate");
  c.cameras = {look(V(0.2, 0.1, 0.0), V(-1, 0.2, 0.0), size, 0.01),  // eye in the pane's plane, inside the room
               look(V(1.5, 1.2, 1.7), V(0, 0, 0), size, 0.01)};
  return c;
}

}  // namespace

std::vector<StressCase> make_stress_cases(unsigned seed, int image_size) {
  std::vector<StressCase> cases;
  for (double gap : {1e-3, 1e-6, 1e-9, 1e-12}) cases.push_back(near_coplanar(gap, image_size));
  cases.push_back(duplicates(image_size));
  for (double angle : {1e-1, 1e-3, 1e-5}) cases.push_back(grazing(angle, image_size));
  for (double aspect : {1e2, 1e4, 1e6}) cases.push_back(slivers(aspect, image_size));
  for (int pieces : {3, 64}) cases.push_back(t_junctions(pieces, image_size));
  for (int spokes : {8, 24}) cases.push_back(pixel_centre_fan(spokes, image_size));
  for (double offset : {1e3, 1e6, 1e8}) cases.push_back(far_from_origin(offset, image_size, false));
  cases.push_back(far_from_origin(1e12, image_size, true));
  for (double px : {0.5, 0.05}) cases.push_back(subpixel(px, image_size, seed));
  for (double extent : {1e3, 1e6}) cases.push_back(huge(extent, image_size));
  cases.push_back(degenerate(image_size));
  cases.push_back(eye_on_plane(image_size));
  return cases;
}

}  // namespace sightline::stress
