// Scenes and cameras for the z-buffer benchmarks: generated workloads (a tessellated sphere, a
// soup of large overlapping triangles, sub-pixel grids, small and large triangles, an occluder
// city) and the real meshes of ../shared/meshes with their manifest cameras.
#pragma once

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <glm/geometric.hpp>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "mesh/camera_fit.hpp"
#include <sightline/scene.hpp>
#include "tests/support/scene_builder.hpp"
#include "mesh/generated_scenes.hpp"
#include "tests/support/shared_manifest.hpp"
#include "tests/support/shared_meshes.hpp"
#include "tests/support/shared_paths.hpp"

namespace sightline::bench {

struct BenchScene {
  std::string name;
  Scene scene;
  Camera camera;  // at 1920 x 1080 unless said otherwise
};

inline Camera look_at(glm::dvec3 eye, glm::dvec3 target, int width, int height, double near, double far,
                      double fov_y_deg = 45.0) {
  Camera c;
  c.eye = eye;
  c.target = target;
  c.up = {0, 1, 0};
  c.fov_y_deg = fov_y_deg;
  c.width = width;
  c.height = height;
  c.near = near;
  c.far = far;
  return c;
}

// A sphere of about `triangles` triangles filling most of a 1920 x 1080 view.
inline BenchScene sphere_scene(std::size_t triangles, int width = 1920, int height = 1080) {
  const int stacks = std::max(3, static_cast<int>(std::sqrt(static_cast<double>(triangles) / 4.0)));
  BenchScene b{"", make_uv_sphere(stacks, 2 * stacks), {}};
  b.name = "sphere_" + std::to_string(b.scene.triangles.size());
  b.camera = look_at({0.4, 0.9, 2.6}, {0, 0, 0}, width, height, 0.5, 10);
  return b;
}

// `count` large triangles at random depths facing the camera roughly, each covering ~1/400 to
// 1/40 of the screen: depth complexity ~100, the case where coarse depth and order matter.
inline BenchScene overlapping_soup(int count, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int i = 0; i < count; ++i) {
    const double z = -2.0 - 8.0 * u01(rng);
    const glm::dvec3 centre{unit(rng) * 0.42 * -z, unit(rng) * 0.25 * -z, z};
    const double size = (0.05 + 0.25 * u01(rng)) * -z * 0.42;
    const auto base = static_cast<std::uint32_t>(v.size());
    for (int k = 0; k < 3; ++k) v.push_back(centre + size * glm::dvec3{unit(rng), unit(rng), 0.5 * unit(rng)});
    t.push_back({base, base + 1, base + 2});
  }
  BenchScene b{"soup_" + std::to_string(count), {}, {}};
  b.scene.source = b.name;
  testing::append_mesh(b.scene, v, t, "soup");
  b.camera = look_at({0, 0, 0}, {0, 0, -1}, 1920, 1080, 0.5, 20, 45.0);
  return b;
}

// A grid of n x n quads (2 n^2 triangles) covering `pixels` x `pixels` of the screen centre:
// with n > pixels every triangle is smaller than a pixel.
inline BenchScene subpixel_grid(int n, int pixels) {
  std::vector<glm::dvec3> v;
  // Camera at z = 1 with 90 degree fov: the plane z = 0 spans [-aspect, aspect] x [-1, 1].
  const double half = static_cast<double>(pixels) / 1080.0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back({-half + 2.0 * half * i / n, -half + 2.0 * half * j / n, 0.0});
  std::vector<Triangle> t;
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  BenchScene b{"subpixel_grid_" + std::to_string(2 * n * n), {}, {}};
  b.scene.source = b.name;
  testing::append_mesh(b.scene, v, t, "grid");
  b.camera = look_at({0, 0, 1}, {0, 0, 0}, 1920, 1080, 0.5, 2, 90.0);
  return b;
}

// `count` triangles of about `area_px` pixels each, scattered over the screen at random depths,
// facing the camera: the small-triangle throughput case.
inline BenchScene small_triangles(int count, double area_px, unsigned seed = 11) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  // At depth d with a 90 degree fov, one pixel is 2 d / 1080 world units.
  for (int i = 0; i < count; ++i) {
    const double d = 2.0 + 2.0 * u01(rng);
    const double px = 2.0 * d / 1080.0, side = std::sqrt(2.0 * area_px) * px;
    const glm::dvec3 c{unit(rng) * d * 16.0 / 9.0, unit(rng) * d, -d};
    const double angle = 2.0 * std::numbers::pi * u01(rng);
    const glm::dvec3 e1{std::cos(angle) * side, std::sin(angle) * side, 0}, e2{-std::sin(angle) * side, std::cos(angle) * side, 0};
    const auto base = static_cast<std::uint32_t>(v.size());
    v.push_back(c);
    v.push_back(c + e1);
    v.push_back(c + e2);
    t.push_back({base, base + 1, base + 2});
  }
  BenchScene b{"small_" + std::to_string(static_cast<int>(area_px)) + "px_" + std::to_string(count), {}, {}};
  b.scene.source = b.name;
  testing::append_mesh(b.scene, v, t, "small");
  b.camera = look_at({0, 0, 0}, {0, 0, -1}, 1920, 1080, 0.5, 10, 90.0);
  return b;
}

// `count` screen-filling triangles at increasing (back_to_front) or decreasing depth: every
// covered sample is depth-tested; back to front every one is also written.
inline BenchScene large_triangles(int count, bool back_to_front) {
  std::vector<glm::dvec3> v;
  std::vector<Triangle> t;
  for (int i = 0; i < count; ++i) {
    const double z = back_to_front ? -9.0 + 7.0 * i / count : -2.0 - 7.0 * i / count;
    const double s = -z * 1.2;
    const auto base = static_cast<std::uint32_t>(v.size());
    // Alternate between two halves of the screen, split along a diagonal, tilted a little.
    if (i % 2 == 0) {
      v.push_back({-2 * s, -s, z});
      v.push_back({2 * s, -s, z - 0.1});
      v.push_back({-2 * s, s, z + 0.1});
    } else {
      v.push_back({2 * s, -s, z});
      v.push_back({2 * s, s, z - 0.1});
      v.push_back({-2 * s, s, z + 0.1});
    }
    t.push_back({base, base + 1, base + 2});
  }
  BenchScene b{std::string(back_to_front ? "large_back_to_front_" : "large_front_to_back_") + std::to_string(count), {}, {}};
  b.scene.source = b.name;
  testing::append_mesh(b.scene, v, t, "large");
  b.camera = look_at({0, 0, 0}, {0, 0, -1}, 1920, 1080, 0.5, 20, 60.0);
  return b;
}

// An occluder scene of the size software occlusion culling uses (~50k triangles): a city of
// closed boxes on a ground plane, seen from street level, mostly hidden behind each other. As an
// occlusion culler would, it draws the occluders roughly near to far (rows of blocks from the
// camera's side), so the coarse depth test can skip what is behind.
inline BenchScene occluder_city(int blocks_per_side = 64) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  BenchScene b{"", {}, {}};
  b.scene.source = "city";
  const double spacing = 10.0, extent = spacing * blocks_per_side / 2;
  testing::append_mesh(b.scene, {{-extent, 0, -extent}, {extent, 0, -extent}, {extent, 0, extent}, {-extent, 0, extent}},
                       {{0, 2, 1}, {0, 3, 2}}, "ground");
  for (int j = blocks_per_side - 1; j >= 0; --j)  // the camera is at +z
    for (int i = 0; i < blocks_per_side; ++i) {
      const double x = -extent + spacing * (i + 0.5), z = -extent + spacing * (j + 0.5);
      const double w = 2.0 + 3.0 * u01(rng), d = 2.0 + 3.0 * u01(rng), h = 4.0 + 40.0 * u01(rng) * u01(rng);
      testing::append_box(b.scene, {x - w, 0, z - d}, {x + w, h, z + d}, "building");
    }
  b.name = "city_" + std::to_string(b.scene.triangles.size());
  b.camera = look_at({1.0, 1.8, extent * 0.9}, {0.0, 6.0, 0.0}, 1920, 1080, 0.1, 2.0 * extent * 1.5, 60.0);
  return b;
}

// The same city with every building's faces cut into n x n quads (12 n^2 triangles a building):
// n = 9 on 64 x 64 blocks is ~4M triangles, of which the street-level camera sees a few percent.
inline BenchScene dense_city(int blocks_per_side, int n) {
  BenchScene b = occluder_city(blocks_per_side);
  Scene dense;
  dense.source = "dense-city";
  testing::append_mesh(dense, std::vector<glm::dvec3>(b.scene.vertices.begin(), b.scene.vertices.begin() + 4),
                       {b.scene.triangles[0], b.scene.triangles[1]}, "ground");
  for (std::size_t m = 1; m < b.scene.meshes.size(); ++m) {
    const glm::dvec3 lo = b.scene.meshes[m].bounds.min, hi = b.scene.meshes[m].bounds.max;
    std::vector<glm::dvec3> v;
    std::vector<Triangle> t;
    // Each face: an (n + 1)^2 grid from corner o along u and w, wound so that u x w points out.
    const auto face = [&](glm::dvec3 o, glm::dvec3 u, glm::dvec3 w) {
      const auto base = static_cast<std::uint32_t>(v.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) v.push_back(o + u * (double(i) / n) + w * (double(j) / n));
      const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
          t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    };
    const glm::dvec3 d = hi - lo, x{d.x, 0, 0}, y{0, d.y, 0}, z{0, 0, d.z};
    face(lo, y, x);                 // -z
    face(lo + z, x, y);             // +z
    face(lo, z, y);                 // -x
    face(lo + x, y, z);             // +x
    face(lo, x, z);                 // -y
    face(lo + y, z, x);             // +y
    testing::append_mesh(dense, v, t, "building");
  }
  b.scene = std::move(dense);
  b.name = "dense_city_" + std::to_string(b.scene.triangles.size());
  return b;
}

// A real mesh with its manifest camera at width x height; throws Error(FileIo, ...) when the meshes
// are absent, Error(InvalidArgument, ...) when the manifest has no such camera.
inline BenchScene shared_mesh(const std::string& file, const std::string& camera_name, int width = 1920, int height = 1080) {
  const std::filesystem::path dir = testing::shared_meshes_dir();
  if (dir.empty()) throw Error(ErrorKind::FileIo, "../shared/meshes", "not found (set SIGHTLINE_SHARED_MESHES)");
  for (const testing::SharedMeshView& view : testing::shared_mesh_views(dir))
    if (view.file == file && view.camera_name == camera_name) {
      BenchScene b{std::filesystem::path(file).stem().string() + "/" + camera_name, load_scene(dir / file), {}};
      b.camera = resolve_camera(view.spec, b.scene.bounds, file, width, height);
      return b;
    }
  throw Error(ErrorKind::InvalidArgument, file, "no camera '" + camera_name + "' in the manifest");
}

// A shared mesh by manifest id with its preferred camera completed at width x height, loaded once
// per process. nullptr when the shared meshes are absent.
inline const BenchScene* shared_bench_scene(const std::string& id, int width, int height) {
  static std::map<std::string, std::unique_ptr<BenchScene>> cache;
  const std::string key = id + "@" + std::to_string(width) + "x" + std::to_string(height);
  if (auto it = cache.find(key); it != cache.end()) return it->second.get();
  static const std::vector<testing::SharedMesh> meshes = testing::shared_meshes();
  const testing::SharedMesh* mesh = testing::find_shared_mesh(meshes, id);
  if (!mesh) return nullptr;
  auto s = std::make_unique<BenchScene>();
  s->name = id;
  s->scene = load_scene(mesh->file);
  s->camera = resolve_camera(testing::preferred_camera(*mesh), s->scene.bounds, id, width, height);
  return cache.emplace(key, std::move(s)).first->second.get();
}

// The default scene ("default", its first camera) or a shared mesh by manifest id, at width x
// height, loaded once per process; nullptr when the shared meshes are absent.
inline const BenchScene* default_or_shared_bench_scene(const std::string& id, int width, int height) {
  if (id != "default") return shared_bench_scene(id, width, height);
  static std::map<std::string, std::unique_ptr<BenchScene>> cache;
  const std::string key = std::to_string(width) + "x" + std::to_string(height);
  if (auto it = cache.find(key); it != cache.end()) return it->second.get();
  auto b = std::make_unique<BenchScene>();
  b->name = "default";
  b->scene = load_scene(std::filesystem::path(SIGHTLINE_SOURCE_DIR) / "data/default/scene.json");
  b->camera = resolve_camera(b->scene.cameras.front().spec, b->scene.bounds, "default", width, height);
  return cache.emplace(key, std::move(b)).first->second.get();
}

}  // namespace sightline::bench
