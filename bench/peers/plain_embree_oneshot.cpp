// Peer: a one-shot depth and id render as a user's own program would write it with Embree, for
// the whole-process comparison with `sightline render MESH --camera C --aov F --aov-channels Z,id`
// (bench/startup_bench.sh). Nothing from Sightline: OpenMesh reads the mesh (what a C++ user on
// Debian has at hand, and what Sightline's own reader uses inside), Embree 3 builds the BVH
// (robust scene, default build quality), one frame of rtcIntersect16 4x4 packets through the pixel
// centres with the coherent flag, rows of packets over TBB tasks, and OpenEXR writes the Z (float
// linear depth, +inf for a miss) and id (uint32, 0xFFFFFFFF for a miss) channels with ZIP at
// zlib's level 1 on all cores: the same channels and compression as the command's file.
//
//   plain_embree_oneshot MESH CAMERA.json OUT.exr
//
// CAMERA.json: {"eye": [..], "target": [..], "up": [..], "fov_y_deg": f, "width": w, "height": h,
// "near": n, "far": f}, Sightline's camera JSON for a look-at camera (pixel centres at x + 0.5).
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <embree3/rtcore.h>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <numbers>
#include <thread>
#include <vector>

namespace {

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
constexpr std::uint32_t kMiss = 0xFFFFFFFFu;

struct Camera {
  glm::vec3 eye, forward, corner, du, dv;
  float near = 0.0f, far = 0.0f;
  int width = 0, height = 0;
};

glm::dvec3 vec(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

Camera read_camera(const char* path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  const glm::dvec3 eye = vec(j.at("eye")), target = vec(j.at("target")), up = j.contains("up") ? vec(j.at("up")) : glm::dvec3(0, 1, 0);
  Camera c;
  c.width = j.at("width").get<int>();
  c.height = j.at("height").get<int>();
  const glm::dvec3 f = glm::normalize(target - eye), r = glm::normalize(glm::cross(f, up)), u = glm::cross(r, f);
  const double half_h = std::tan(0.5 * j.at("fov_y_deg").get<double>() * std::numbers::pi / 180.0);
  const double half_w = half_h * c.width / c.height;
  c.eye = glm::vec3(eye);
  c.forward = glm::vec3(f);
  c.corner = glm::vec3(f - half_w * r + half_h * u);
  c.du = glm::vec3(r * (2.0 * half_w / c.width));
  c.dv = glm::vec3(u * (-2.0 * half_h / c.height));
  c.near = j.at("near").get<float>();
  c.far = j.at("far").get<float>();
  return c;
}

void trace(RTCScene scene, const Camera& cam, std::vector<std::uint32_t>& ids, std::vector<float>& depths) {
  const int packets_x = (cam.width + 3) / 4, packets_y = (cam.height + 3) / 4;
  tbb::parallel_for(tbb::blocked_range<int>(0, packets_y), [&](const tbb::blocked_range<int>& rows) {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    alignas(64) RTCRayHit16 rh;
    alignas(64) int valid[16];
    for (int py = rows.begin(); py != rows.end(); ++py)
      for (int px = 0; px < packets_x; ++px) {
        for (int k = 0; k < 16; ++k) {
          const int x = 4 * px + (k & 3), y = 4 * py + (k >> 2);
          valid[k] = x < cam.width && y < cam.height ? -1 : 0;
          const glm::vec3 d = cam.corner + (static_cast<float>(x) + 0.5f) * cam.du + (static_cast<float>(y) + 0.5f) * cam.dv;
          rh.ray.org_x[k] = cam.eye.x, rh.ray.org_y[k] = cam.eye.y, rh.ray.org_z[k] = cam.eye.z;
          rh.ray.dir_x[k] = d.x, rh.ray.dir_y[k] = d.y, rh.ray.dir_z[k] = d.z;
          rh.ray.tnear[k] = cam.near;
          rh.ray.tfar[k] = cam.far;
          rh.ray.time[k] = 0.0f;
          rh.ray.mask[k] = 0xFFFFFFFFu;
          rh.ray.id[k] = static_cast<unsigned>(k);
          rh.ray.flags[k] = 0;
          rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
          rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, scene, &context, &rh);
        for (int k = 0; k < 16; ++k) {
          if (!valid[k]) continue;
          const int x = 4 * px + (k & 3), y = 4 * py + (k >> 2);
          const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(cam.width) + static_cast<std::size_t>(x);
          const bool hit = rh.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID;
          ids[i] = hit ? rh.hit.primID[k] : kMiss;
          const float along = rh.ray.dir_x[k] * cam.forward.x + rh.ray.dir_y[k] * cam.forward.y + rh.ray.dir_z[k] * cam.forward.z;
          depths[i] = hit ? rh.ray.tfar[k] * along : std::numeric_limits<float>::infinity();
        }
      }
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: plain_embree_oneshot MESH CAMERA.json OUT.exr\n");
    return 2;
  }
  Mesh mesh;
  if (!OpenMesh::IO::read_mesh(mesh, argv[1])) {
    std::fprintf(stderr, "cannot read %s\n", argv[1]);
    return 1;
  }
  const Camera cam = read_camera(argv[2]);

  RTCDevice device = rtcNewDevice(nullptr);
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.n_vertices()));
  auto* t = static_cast<std::uint32_t*>(
      rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), mesh.n_faces()));
  for (const auto vh : mesh.vertices()) {
    const Mesh::Point& p = mesh.point(vh);
    for (int k = 0; k < 3; ++k) v[3 * vh.idx() + k] = p[k];
  }
  for (const auto fh : mesh.faces()) {
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) t[3 * fh.idx() + k++] = static_cast<std::uint32_t>(vh.idx());
  }
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);

  const std::size_t pixels = static_cast<std::size_t>(cam.width) * static_cast<std::size_t>(cam.height);
  std::vector<std::uint32_t> ids(pixels);
  std::vector<float> depths(pixels);
  trace(scene, cam, ids, depths);

  Imf::setGlobalThreadCount(static_cast<int>(std::thread::hardware_concurrency()));
  Imf::Header header(cam.width, cam.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.zipCompressionLevel() = 1;
  header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
  header.channels().insert("id", Imf::Channel(Imf::UINT));
  Imf::FrameBuffer buffer;
  const std::size_t row = static_cast<std::size_t>(cam.width) * 4;
  buffer.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depths.data()), 4, row));
  buffer.insert("id", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(ids.data()), 4, row));
  Imf::OutputFile file(argv[3], header);
  file.setFrameBuffer(buffer);
  file.writePixels(cam.height);

  rtcReleaseScene(scene);
  rtcReleaseDevice(device);
  return 0;
}
