// read_frame_file: frames other renderers write, read as stored (PFM bottom-up, .npy in either byte
// order, EXR with Z and/or id), and broken files refused naming the file and what is wrong.
#include <sightline/frame_check.hpp>

#include <bit>
#include <cstring>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <initializer_list>

#include <sightline/error.hpp>

#include "raster/image_io.hpp"
#include "tests/support/test_paths.hpp"

namespace sightline {
namespace {

namespace fs = std::filesystem;

class FrameFile : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  fs::path dir_ = testing::process_temp_path("frame-file-test");
};

template <typename T>
std::string raw(T v, bool big_endian) {
  std::string b(sizeof(T), '\0');
  std::memcpy(b.data(), &v, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big)) std::reverse(b.begin(), b.end());
  return b;
}

std::string npy(const std::string& descr, const std::string& shape, const std::string& data, bool fortran = false) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() & 0xFF);
  out += static_cast<char>(header.size() >> 8);
  return out + header + data;
}

TEST_F(FrameFile, PfmRowsAreStoredBottomUpInEitherByteOrder) {
  for (const bool big : {false, true}) {
    std::string data;
    // Stored rows: bottom row (y = 1) first: 3, 4; then the top row: 1, 2.
    for (float v : {3.0f, 4.0f, 1.0f, 2.0f}) data += raw(v, big);
    const ExternalFrame f = read_frame_file(write("d.pfm", std::string("Pf\n2 2\n") + (big ? "1.0" : "-1.0") + "\n" + data));
    ASSERT_EQ(f.width, 2);
    ASSERT_EQ(f.height, 2);
    EXPECT_EQ(f.depth, (std::vector<double>{1, 2, 3, 4})) << "big endian " << big;
    EXPECT_TRUE(f.id.empty());
  }
}

TEST_F(FrameFile, NpyTakesFloatAndUnsignedDepthInEitherByteOrder) {
  std::string f4, f8, u2;
  for (float v : {0.5f, 1.5f, 2.5f, 3.5f, 4.5f, 5.5f}) f4 += raw(v, false);
  for (double v : {0.25, 1.25, 2.25, 3.25, 4.25, 5.25}) f8 += raw(v, true);
  for (const std::uint16_t v : std::initializer_list<std::uint16_t>{1000, 2000, 0, 65535, 7, 8}) u2 += raw(v, false);
  bool integer = true;
  const ExternalFrame a = read_frame_file(write("a.npy", npy("<f4", "(2, 3)", f4)), &integer);
  EXPECT_FALSE(integer);
  EXPECT_EQ(a.width, 3);
  EXPECT_EQ(a.height, 2);
  EXPECT_EQ(a.depth[4], 4.5);
  EXPECT_EQ(read_frame_file(write("b.npy", npy(">f8", "(2, 3)", f8))).depth[5], 5.25);
  const ExternalFrame c = read_frame_file(write("c.npy", npy("<u2", "(3, 2)", u2)), &integer);
  EXPECT_TRUE(integer);
  EXPECT_EQ(c.width, 2);
  EXPECT_EQ(c.depth, (std::vector<double>{1000, 2000, 0, 65535, 7, 8}));
}

TEST_F(FrameFile, ExrHoldsDepthIdsOrBoth) {
  Frame frame;
  frame.width = 3;
  frame.height = 2;
  frame.depth = {1, 2, kNoDepth, 4, 5, 6};
  frame.id = {7, 8, kNoHit, 10, 11, 12};
  for (const auto& [depth, ids] : {std::pair{true, true}, std::pair{true, false}, std::pair{false, true}}) {
    const fs::path p = dir_ / "f.exr";
    raster::write_aov_exr(frame, p, raster::AovColorFormat::Half, {.color = false, .depth = depth, .id = ids});
    const ExternalFrame f = read_frame_file(p);
    EXPECT_EQ(f.width, 3);
    EXPECT_EQ(f.depth.empty(), !depth);
    EXPECT_EQ(f.id.empty(), !ids);
    if (depth) {
      EXPECT_EQ(f.depth, (std::vector<double>{1, 2, kNoDepth, 4, 5, 6}));
    }
    if (ids) {
      EXPECT_EQ(f.id, frame.id);
    }
  }
}

void expect_error(ErrorKind kind, const fs::path& path, const std::function<void()>& call, const std::string& needle) {
  try {
    call();
    ADD_FAILURE() << path << ": no error; expected one mentioning " << needle;
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_EQ(e.subject(), path.string());
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST_F(FrameFile, BrokenFramesAreRefusedNamingTheFileAndTheProblem) {
  const auto refused = [&](const std::string& name, const std::string& bytes, const std::string& needle) {
    const fs::path p = write(name, bytes);
    expect_error(ErrorKind::FileFormat, p, [&] { read_frame_file(p); }, needle);
  };
  refused("colour.pfm", "PF\n1 1\n-1.0\n" + std::string(12, '\0'), "colour PFM");
  refused("short.pfm", "Pf\n4 4\n-1.0\n" + std::string(20, '\0'), "truncated");
  refused("header.pfm", "Pf\nfour four\n-1.0\n", "three numbers");
  refused("long.pfm", "Pf\n2 2\n-1.0\n" + std::string(20, '\0'), "4 bytes after the samples of a 2x2 PFM");
  refused("huge.pfm", "Pf\n100000 2\n-1.0\n", "each side must be");
  refused("text.npy", "not numpy at all", "no NUMPY magic");
  refused("short.npy", npy("<f4", "(4, 4)", std::string(12, '\0')), "truncated");
  refused("long.npy", npy("<f4", "(2, 2)", std::string(24, '\0')), "8 bytes after the samples of a (2, 2) array");
  refused("cube.npy", npy("<f4", "(2, 2, 3)", std::string(48, '\0')), "shape (height, width)");
  refused("fortran.npy", npy("<f4", "(2, 2)", std::string(16, '\0'), true), "Fortran-ordered");
  refused("complex.npy", npy("<c8", "(1, 1)", std::string(8, '\0')), "dtype c8");
  refused("itemsize.npy", npy("<f4777777777777777777777", "(1, 1)", std::string(8, '\0')),
          "dtype '<f4777777777777777777777': a depth map .npy is float32, float64, uint16 or uint32");
  refused("object.npy", npy("|O", "(1, 1)", std::string(8, '\0')), "dtype '|O': a depth map .npy is float32");
  std::string record = npy("<f4", "(1, 1)", std::string(4, '\0'));
  record.replace(record.find("'<f4'"), 5, "[('z','<f4')]");
  refused("record.npy", record, "dtype a record of fields: a depth map .npy is float32");
  refused("nodtype.npy", npy("<f4", "(1, 1)", std::string(4, '\0')).replace(11, 7, "'kind':"), "no dtype ('descr')");
  refused("bigshape.npy", npy("<f4", "(99999999999999999999999, 2)", std::string(8, '\0')), "shape (height, width)");
  refused("frame.jpg", "x", "unknown frame format");
  const fs::path missing = dir_ / "missing.pfm";
  expect_error(ErrorKind::FileIo, missing, [&] { read_frame_file(missing); }, "file not found");
  expect_error(ErrorKind::FileIo, dir_, [&] { read_frame_file(dir_); }, "is a directory");
  // A device reads forever: refused before any reader opens it, whatever the format.
  for (const char* name : {"zero.npy", "zero.pfm", "zero.png", "zero.exr", "zero.tif"}) {
    const fs::path device = dir_ / name;
    fs::create_symlink("/dev/zero", device);
    expect_error(ErrorKind::FileIo, device, [&] { read_frame_file(device); }, "not a regular file");
  }
}

}  // namespace
}  // namespace sightline
