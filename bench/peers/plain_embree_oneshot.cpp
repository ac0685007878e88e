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

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <thread>
#include <vector>

#include "bench/peers/plain_embree_packets.hpp"

namespace {

using Mesh = OpenMesh::TriMesh_ArrayKernelT<>;
using sightline::bench::plain::PacketCamera;

glm::dvec3 vec(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

PacketCamera read_camera(const char* path) {
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  return sightline::bench::plain::packet_camera(vec(j.at("eye")), vec(j.at("target")), j.contains("up") ? vec(j.at("up")) : glm::dvec3(0, 1, 0),
                                                j.at("fov_y_deg").get<double>(), j.at("width").get<int>(), j.at("height").get<int>(),
                                                j.at("near").get<double>(), j.at("far").get<double>());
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
  const PacketCamera cam = read_camera(argv[2]);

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
  const std::uint32_t first_id = 0;  // one geometry: ids are its primitive ids
  sightline::bench::plain::trace_packets(scene, cam, &first_id, ids.data(), depths.data());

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
