// Helpers for mesh input tests: a temporary directory, files written into it, byte builders for
// binary formats, and faces as nested vectors for easy comparison.
#pragma once

#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>
#include <unistd.h>

#include <sightline/error.hpp>
#include "mesh/mesh_file.hpp"

namespace sightline::testing {

// A fresh directory under the system temp dir, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
    path_ = std::filesystem::temp_directory_path() /
            ("sightline-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  // Writes `bytes` to a file in this directory (creating subdirectories) and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& bytes) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

// Appends binary scalars in a chosen byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian = false) : big_endian_(big_endian) {}

  template <typename T>
  Bytes& put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    const bool swap = big_endian_ == (std::endian::native == std::endian::little);
    for (std::size_t i = 0; i < sizeof(T); ++i) data_.push_back(static_cast<char>(raw[swap ? sizeof(T) - 1 - i : i]));
    return *this;
  }
  Bytes& text(const std::string& s) {
    data_ += s;
    return *this;
  }
  const std::string& str() const { return data_; }

 private:
  bool big_endian_;
  std::string data_;
};

using Faces = std::vector<std::vector<std::uint32_t>>;

inline Faces faces_of(const MeshData& mesh) {
  Faces faces;
  for (std::size_t f = 0; f < mesh.face_count(); ++f)
    faces.emplace_back(mesh.face_indices.begin() + mesh.face_starts[f],
                       mesh.face_indices.begin() + mesh.face_starts[f + 1]);
  return faces;
}

// The message of the Error that `f` throws ("" with a test failure when it throws none); its kind
// goes to *kind when given.
template <typename F>
std::string error_message(F&& f, ErrorKind* kind = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (kind) *kind = e.kind();
    return e.what();
  }
  ADD_FAILURE() << "expected a sightline::Error";
  return {};
}

}  // namespace sightline::testing

// Expects `statement` to throw sightline::Error whose message contains `fragment`.
#define SL_EXPECT_ERROR(statement, fragment)                                                         \
  do {                                                                                               \
    const std::string sl_message_ = ::sightline::testing::error_message([&] { (void)(statement); }); \
    EXPECT_NE(sl_message_.find(fragment), std::string::npos) << "message: " << sl_message_;          \
  } while (false)

// As SL_EXPECT_ERROR, and the Error's kind must be `expected_kind` (e.g. ErrorKind::FileFormat).
#define SL_EXPECT_ERROR_KIND(statement, expected_kind, fragment)                                                \
  do {                                                                                                          \
    ::sightline::ErrorKind sl_kind_ = ::sightline::ErrorKind::Internal;                                         \
    const std::string sl_message_ = ::sightline::testing::error_message([&] { (void)(statement); }, &sl_kind_); \
    EXPECT_NE(sl_message_.find(fragment), std::string::npos) << "message: " << sl_message_;                     \
    if (!sl_message_.empty()) {                                                                                 \
      EXPECT_EQ(sl_kind_, expected_kind) << "kind: " << ::sightline::error_kind_name(sl_kind_)                  \
                                         << ", message: " << sl_message_;                                       \
    }                                                                                                           \
  } while (false)
