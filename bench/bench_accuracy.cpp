#include "bench/bench_accuracy.hpp"

#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <sys/resource.h>

#include <sightline/checker.hpp>
#include <sightline/renderer.hpp>

#include "raster/render_zbuffer.hpp"

namespace sightline::bench {
namespace {

struct Cached {
  std::unique_ptr<Renderer> renderer;  // the scene's ray-cast reference, for the checker
  Frame fast, cast;
  bool has_fast = false, has_cast = false;
};

std::mutex cache_mutex;
std::map<const BenchScene*, Cached> cache;

Cached& entry(const BenchScene& b) { return cache[&b]; }

const Renderer& renderer_of(const BenchScene& b) {
  Cached& c = entry(b);
  if (!c.renderer) c.renderer = std::make_unique<Renderer>(b.scene);
  return *c.renderer;
}

}  // namespace

std::uint64_t id_depth_mismatches(const Frame& a, const Frame& b) {
  if (a.pixel_count() != b.pixel_count()) return std::max(a.pixel_count(), b.pixel_count());
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    n += a.id[i] != b.id[i] || std::memcmp(&a.depth[i], &b.depth[i], sizeof(float)) != 0;
  return n;
}

std::uint64_t id_mismatches(const Frame& a, const Frame& b) {
  if (a.pixel_count() != b.pixel_count()) return std::max(a.pixel_count(), b.pixel_count());
  std::uint64_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) n += a.id[i] != b.id[i];
  return n;
}

const Frame& fast_frame(const BenchScene& b) {
  const std::lock_guard lock(cache_mutex);
  Cached& c = entry(b);
  if (!c.has_fast) {
    c.fast = raster::render_zbuffer(b.scene, b.camera);
    c.has_fast = true;
  }
  return c.fast;
}

const Frame& raycast_frame(const BenchScene& b) {
  const std::lock_guard lock(cache_mutex);
  Cached& c = entry(b);
  if (!c.has_cast) {
    c.cast = Checker(renderer_of(b)).reference(b.camera);
    c.has_cast = true;
  }
  return c.cast;
}

std::uint64_t errors_vs_raycast(const BenchScene& b, const Frame& frame) { return errors_vs_raycast(b, b.camera, frame); }

std::uint64_t errors_vs_raycast(const BenchScene& b, const Camera& camera, const Frame& frame) {
  if (camera == b.camera) {
    const Frame& cast = raycast_frame(b);
    const std::lock_guard lock(cache_mutex);
    return Checker(renderer_of(b)).compare(camera, frame, kDefaultSubpixelBits, &cast, 0).stats.all().error;
  }
  const std::lock_guard lock(cache_mutex);
  const Checker checker(renderer_of(b));
  const Frame cast = checker.reference(camera);
  return checker.compare(camera, frame, kDefaultSubpixelBits, &cast, 0).stats.all().error;
}

double peak_rss_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace sightline::bench
