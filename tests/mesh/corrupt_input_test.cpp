// Property: corrupting a valid mesh file anywhere (random bytes, truncation) gives either a mesh
// that passes the shared checks or a sightline::Error, never a crash, a hang or another exception.
#include <gtest/gtest.h>
#include <random>

#include "mesh/mesh_file.hpp"
#include "mesh/mesh_readers_p.hpp"
#include "tests/mesh/mesh_test_util.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

using testing::Bytes;
using testing::TempDir;

std::string cube_obj() {
  return "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3/1 4/2 8/3 7/4\nf 2//1 3//1 7//1 6//1\nf -8 -4 -1 -5\n";
}

std::string cube_off() {
  return "OFF\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 2 3 7 6\n4 1 2 6 5\n4 0 4 7 3\n";
}

std::string cube_ply(const char* format) {
  const bool ascii = std::string(format) == "ascii";
  Bytes b(std::string(format) == "binary_big_endian");
  b.text(std::string("ply\nformat ") + format + " 1.0\nelement vertex 8\nproperty float x\nproperty float y\n")
      .text(
          "property float z\nproperty uchar red\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n");
  const int v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& p : v) {
    if (ascii)
      b.text(std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 255\n");
    else
      b.put(static_cast<float>(p[0]))
          .put(static_cast<float>(p[1]))
          .put(static_cast<float>(p[2]))
          .put<std::uint8_t>(255);
  }
  for (const auto& q : f) {
    if (ascii)
      b.text("4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " +
             std::to_string(q[3]) + "\n");
    else
      b.put<std::uint8_t>(4).put<std::int32_t>(q[0]).put<std::int32_t>(q[1]).put<std::int32_t>(q[2]).put<std::int32_t>(
          q[3]);
  }
  return b.str();
}

std::string cube_stl(bool binary) {
  const float v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int t[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                        {2, 3, 7}, {2, 7, 6}, {1, 2, 6}, {1, 6, 5}, {0, 4, 7}, {0, 7, 3}};
  Bytes b;
  if (binary) {
    b.text(std::string(80, ' ')).put<std::uint32_t>(12);
    for (const auto& tri : t) {
      b.put(0.0f).put(0.0f).put(0.0f);
      for (const int i : tri) b.put(v[i][0]).put(v[i][1]).put(v[i][2]);
      b.put<std::uint16_t>(0);
    }
    return b.str();
  }
  b.text("solid cube\n");
  for (const auto& tri : t) {
    b.text("facet normal 0 0 0\nouter loop\n");
    for (const int i : tri)
      b.text("vertex " + std::to_string(v[i][0]) + " " + std::to_string(v[i][1]) + " " + std::to_string(v[i][2]) +
             "\n");
    b.text("endloop\nendfacet\n");
  }
  b.text("endsolid cube\n");
  return b.str();
}

// What read_mesh_file does after reading the bytes (in memory here: thousands of files are slow).
MeshData read_bytes(const std::string& name, std::string bytes) {
  const std::string ext = std::filesystem::path(name).extension().string();
  MeshData mesh = ext == ".obj"   ? read_obj(bytes, name)
                  : ext == ".off" ? read_off(bytes, name)
                  : ext == ".ply" ? read_ply(bytes, name)
                                  : read_stl(bytes, name);
  check_mesh_data(mesh, name);
  return mesh;
}

// Reads `bytes` as `name`; returns false when anything but a FileFormat sightline::Error escapes
// (an InternalError is an Error too, and a bug).
bool fails_cleanly(const std::string& name, const std::string& bytes, std::string& what) {
  try {
    const MeshData mesh = read_bytes(name, bytes);
    triangulate_faces(mesh);
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::FileFormat) return true;
    what = std::string(error_kind_name(e.kind())) + " error: " + e.what();
    return false;
  } catch (const std::exception& e) {
    what = e.what();
    return false;
  }
  return true;
}

TEST(MeshFile, RandomlyCorruptedFilesFailCleanly) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> originals = {
      {"cube.obj", cube_obj()},
      {"cube.off", cube_off()},
      {"ascii.ply", cube_ply("ascii")},
      {"le.ply", cube_ply("binary_little_endian")},
      {"be.ply", cube_ply("binary_big_endian")},
      {"ascii.stl", cube_stl(false)},
      {"binary.stl", cube_stl(true)},
  };
  std::mt19937 rng(20240601);
  const int rounds = 1000 * sightline::testing::test_scale();
  for (const auto& [name, original] : originals) {
    ASSERT_NO_THROW(read_mesh_file(dir.write(name, original))) << name;
    ASSERT_EQ(read_bytes(name, original).face_count(), name.ends_with(".stl") ? 12u : 6u);
    for (int round = 0; round < rounds; ++round) {
      std::string bytes = original;
      std::uniform_int_distribution<std::size_t> position(0, bytes.size() - 1);
      switch (round % 3) {
        case 0:  // truncate
          bytes.resize(position(rng));
          break;
        case 1:  // overwrite a few bytes with random ones
          for (int k = 0; k < 1 + round % 4; ++k) bytes[position(rng)] = static_cast<char>(rng());
          break;
        default:  // overwrite with characters that matter to the text formats
          for (int k = 0; k < 1 + round % 4; ++k) bytes[position(rng)] = "0123456789-+.e /#\n\\\xff"[rng() % 20];
          break;
      }
      std::string what;
      EXPECT_TRUE(fails_cleanly(name, bytes, what)) << name << " round " << round << ": " << what;
    }
  }
}

}  // namespace
}  // namespace sightline
