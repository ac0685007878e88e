// read_gltf on bad input: every message names the file and the problem, and nothing crashes,
// hangs or allocates what a lying header asks for. Static fixtures of the same kind are in
// data/bad/gltf_* (bad_input_test.cpp).
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

#include "mesh/read_gltf.hpp"
#include "tests/support/gltf_builder.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using nlohmann::json;
using testing::GltfBuilder;
using testing::TempDir;

const std::vector<glm::vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

// accessors[0] and bufferViews[0]: the positions; accessors[1] and bufferViews[1]: the indices.
GltfBuilder triangle_builder() {
  GltfBuilder b;
  const int positions = b.add_positions(kTriangle);
  b.single_node_scene({GltfBuilder::primitive(positions, b.add_indices(std::vector<std::uint16_t>{0, 1, 2}))});
  return b;
}

// The message of the Error `f` throws, which must be of `kind` ("" with a test failure when none).
template <typename F>
std::string error_of_kind(ErrorKind kind, F&& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected a sightline::Error";
  return {};
}

// The message read_gltf gives for .gltf text (written to m.gltf), prefixed by the file's path;
// the error must be of `kind` (a problem in the file's content unless told otherwise).
std::string gltf_error(const TempDir& dir, const std::string& text, ErrorKind kind = ErrorKind::FileFormat) {
  return error_of_kind(kind, [&] { read_gltf(dir.write("m.gltf", text)); });
}
std::string glb_error(const TempDir& dir, const std::string& bytes) {
  return error_of_kind(ErrorKind::FileFormat, [&] { read_gltf(dir.write("m.glb", bytes)); });
}

#define SL_EXPECT_FILE_AND_PROBLEM(message, file, problem)                                                 \
  do {                                                                                                     \
    const std::string sl_m_ = (message);                                                                   \
    EXPECT_EQ(sl_m_.rfind((dir.path() / (file)).string() + ": ", 0), 0u) << sl_m_;                         \
    EXPECT_NE(sl_m_.find(problem), std::string::npos) << "expected: " << (problem) << "\n got: " << sl_m_; \
  } while (false)

TEST(ReadGltfBadInput, MissingOrShortBufferFilesAreNamed) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf_external("gone.bin"), ErrorKind::FileIo), "m.gltf",
      "buffer file 'gone.bin' not found (looked for " + (dir.path() / "gone.bin").string() + ")");
  dir.write("short.bin", b.bin.substr(0, 10));
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf_external("short.bin")), "m.gltf",
      "short.bin' has 10 bytes but its buffer declares byteLength " + std::to_string(b.bin.size()));
  // A buffer file is looked for next to the glTF file only, never in the working directory.
  std::filesystem::create_directories(dir.path() / "sub");
  dir.write("beside.bin", b.bin);
  EXPECT_NE(error_of_kind(ErrorKind::FileIo, [&] {
              read_gltf(dir.write("sub/m.gltf", b.gltf_external("beside.bin")));
            }).find("buffer file 'beside.bin' not found"),
            std::string::npos);
}

TEST(ReadGltfBadInput, MegabyteUrisGiveShortMessages) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  json text = json::parse(b.gltf());
  text["buffers"][0]["uri"] = std::string(1 << 20, 'x') + ".bin";  // no such file, and no such name
  const std::string missing = gltf_error(dir, text.dump(), ErrorKind::FileIo);  // too long a name to open
  EXPECT_NE(missing.find("buffer file 'xxxx"), std::string::npos) << missing.substr(0, 300);
  EXPECT_LT(missing.size(), 1000u);
  text["buffers"][0]["uri"] = "data:application/octet-stream;base64," + std::string(2 << 20, 'A');  // wrong length
  const std::string bad_uri = gltf_error(dir, text.dump());
  EXPECT_NE(bad_uri.find("a buffer's data URI is not base64 of exactly its byteLength bytes"), std::string::npos);
  EXPECT_LT(bad_uri.size(), 1000u);
}

// Data URIs that are not base64 of a buffer type are named as such, not looked for as files.
TEST(ReadGltfBadInput, DataUrisThatAreNotBase64AreNamedAsSuch) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  json text = json::parse(b.gltf());
  for (const char* uri : {"data:application/octet-stream,AAAA", "data:application/x-foo;base64,AAAA", "data:,AAAA"}) {
    text["buffers"][0]["uri"] = uri;
    SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, text.dump()), "m.gltf",
                               "buffer 0's uri '" + std::string(uri) + "' is a data URI that is not read");
  }
}

// A glTF in dir/scene naming buffer files elsewhere: dir/outside.bin exists, beside the folder.
TEST(ReadGltfBadInput, BufferUrisLeavingTheGltfsFolderAreRefusedNamingBufferAndUri) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  dir.write("outside.bin", b.bin);
  dir.write("inner/x.bin", b.bin);
  const std::filesystem::path folder = std::filesystem::weakly_canonical(dir.path() / "scene");
  const auto refusal = [&](const std::string& text) {
    const std::filesystem::path gltf = dir.write("scene/m.gltf", text);
    const std::string message = error_of_kind(ErrorKind::FileFormat, [&] { read_gltf(gltf); });
    EXPECT_EQ(message.rfind(gltf.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("GltfReadOptions::allow_outside_uris"), std::string::npos) << message;
    return message;
  };
  const std::string leaves = "' leaves the glTF's folder " + folder.string() + " (it resolves to ";
  EXPECT_NE(refusal(b.gltf_external("../outside.bin")).find("buffer 0's uri '../outside.bin" + leaves),
            std::string::npos);
  const std::string absolute = (dir.path() / "outside.bin").string();
  EXPECT_NE(refusal(b.gltf_external(absolute)).find("buffer 0's uri '" + absolute + leaves), std::string::npos);
  // Refused whether or not the file exists (nothing outside is even looked at), percent-encoded
  // or not, and by path components: dir/inner is not inside dir/in although its name starts so.
  EXPECT_NE(refusal(b.gltf_external("../nothing.bin")).find("'../nothing.bin' leaves"), std::string::npos);
  EXPECT_NE(refusal(b.gltf_external("%2E%2E/outside.bin")).find("'../outside.bin' leaves"), std::string::npos);
  const std::filesystem::path in = dir.write("in/m.gltf", b.gltf_external("../inner/x.bin"));
  EXPECT_NE(error_of_kind(ErrorKind::FileFormat, [&] { read_gltf(in); }).find("'../inner/x.bin' leaves"),
            std::string::npos);
  // A symlink in the folder that points out is followed before the check.
  std::filesystem::create_symlink(dir.path() / "outside.bin", dir.path() / "scene" / "link.bin");
  EXPECT_NE(refusal(b.gltf_external("link.bin")).find("buffer 0's uri 'link.bin" + leaves), std::string::npos);
  // The index is the buffer's: here buffer 0 is a data URI and buffer 1 leaves.
  json two = json::parse(b.gltf());
  two["buffers"].push_back({{"uri", "../outside.bin"}, {"byteLength", b.bin.size()}});
  EXPECT_NE(refusal(two.dump()).find("buffer 1's uri '../outside.bin' leaves"), std::string::npos);
}

TEST(ReadGltfBadInput, BuffersShorterThanTheirByteLengthAreRefused) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  json text = json::parse(b.gltf());
  text["buffers"][0]["byteLength"] = b.bin.size() + 4;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, text.dump()), "m.gltf",
                             "a buffer's data URI is not base64 of exactly its byteLength bytes");
  b.doc["buffers"] = {{{"byteLength", b.bin.size() + 100}}};
  SL_EXPECT_FILE_AND_PROBLEM(
      glb_error(dir, b.glb()), "m.glb",
      "a buffer declares byteLength " + std::to_string(b.bin.size() + 100) + " but the .glb's BIN chunk has");
}

TEST(ReadGltfBadInput, AccessorsAndBufferViewsOutOfRangeAreRefusedBeforeReading) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  b.doc["accessors"][0]["count"] = 4;  // one vertex more than the view holds
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf()), "m.gltf",
      "accessors[0] (meshes[0].primitives[0].attributes.POSITION): 4 elements of 12 bytes, 12 apart, "
      "from byte 0 run past the end of bufferViews[0] (36 bytes)");
  b.doc["accessors"][0]["count"] = std::uint64_t{1} << 62;  // a lying count: no allocation, no overflow
  EXPECT_NE(gltf_error(dir, b.gltf()).find("run past the end of bufferViews[0]"), std::string::npos);
  b = triangle_builder();
  b.doc["bufferViews"][0]["byteLength"] = 1000;
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf()), "m.gltf",
      "bufferViews[0]: bytes 0 + 1000 run past the end of buffer 0 (" + std::to_string(b.bin.size()) + " bytes)");
  b = triangle_builder();
  b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "meshes[0].primitives[0].attributes.POSITION: accessor 7 does not exist (the file has 2)");
  b = triangle_builder();
  b.doc["accessors"][0]["bufferView"] = 5;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "bufferView 5 does not exist (the file has 2)");
  b = triangle_builder();
  b.doc["bufferViews"][0]["byteStride"] = 8;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "bufferViews[0] byteStride 8 is smaller than one element (12 bytes)");
  b = triangle_builder();
  b.doc["accessors"][0].erase("bufferView");
  b.doc["accessors"][0]["count"] = 1'000'000'000;  // zeros "without a bufferView": bounded by the input
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "1000000000 elements without a bufferView, more than the");
}

TEST(ReadGltfBadInput, IndicesBeyondTheVerticesAndNonFinitePositionsAreRefused) {
  TempDir dir;
  GltfBuilder b;
  b.single_node_scene(
      {GltfBuilder::primitive(b.add_positions(kTriangle), b.add_indices(std::vector<std::uint32_t>{0, 1, 9}))});
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf()), "m.gltf",
      "meshes[0].primitives[0].indices: index 9 (entry 2) is beyond the 3 vertices of its POSITION");
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    GltfBuilder n;
    n.single_node_scene({GltfBuilder::primitive(n.add_positions({{0, 0, 0}, {1, bad, 0}, {0, 1, 0}}))});
    SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, n.gltf()), "m.gltf",
                               std::string("meshes[0].primitives[0]: vertex 1 has a non-finite coordinate (") +
                                   (std::isnan(bad) ? "nan" : "inf") + ")");
  }
}

TEST(ReadGltfBadInput, UnsupportedRequiredExtensionsAreNamedAllTogether) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  b.doc["extensionsRequired"] = {"KHR_mesh_quantization", "KHR_draco_mesh_compression", "EXT_meshopt_compression"};
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf()), "m.gltf",
      "requires the extensions KHR_draco_mesh_compression, EXT_meshopt_compression, which Sightline "
      "does not support (compressed geometry: export the file without compression)");
  b.doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "requires the extension EXT_mesh_gpu_instancing, which Sightline does not support");
}

TEST(ReadGltfBadInput, TruncatedAndMalformedGlbContainersAreRefused) {
  TempDir dir;
  const std::string glb = triangle_builder().glb();
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, glb.substr(0, glb.size() - 7)), "m.glb",
                             "truncated .glb: the header declares " + std::to_string(glb.size()) +
                                 " bytes but the file has " + std::to_string(glb.size() - 7));
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, glb.substr(0, 9)), "m.glb",
                             "truncated .glb: 9 bytes, shorter than the 12-byte header");
  std::string v1 = glb;
  v1[4] = 1;
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, v1), "m.glb", "malformed .glb: container version 1 (only glTF 2 is read)");
  std::string long_json = glb;
  long_json[12] = static_cast<char>(0xF0);  // the JSON chunk claims more bytes than follow
  long_json[13] = static_cast<char>(0xFF);
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, long_json), "m.glb",
                             "truncated .glb: chunk 0 declares 65520 bytes at byte 20");
  std::string not_json = glb;
  not_json[16] = 'X';
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, not_json), "m.glb", "malformed .glb: the first chunk is not JSON");
  std::string trailing = glb + "xxxx";
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, trailing), "m.glb", "(data after the end)");
  std::string garbage_json = glb;
  garbage_json[20] = '#';
  SL_EXPECT_FILE_AND_PROBLEM(glb_error(dir, garbage_json), "m.glb", "line 1, column 1: JSON syntax error");
}

TEST(ReadGltfBadInput, JsonThatIsNotGltfIsRefusedWithItsPlace) {
  TempDir dir;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, "{\"asset\": {\"version\": \"2.0\"},\n \"nodes\": [}"), "m.gltf",
                             "line 2, column 12: JSON syntax error");
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, ""), "m.gltf", "the file is empty");
  // Valid JSON, and no glTF: tinygltf's "JSON string too short" said otherwise.
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, "{}"), "m.gltf", "\"asset\" object not found");
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, R"({"asset": {"version": "1.0"}})"), "m.gltf",
                             "asset.version is '1.0' (only glTF 2.x is read)");
  // Deep nesting would overflow tinygltf's recursive copy of "extras": refused before parsing.
  std::string deep =
      R"({"asset": {"version": "2.0"}, "extras": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, deep), "m.gltf", "JSON nests arrays and objects deeper than 512 levels");
}

TEST(ReadGltfBadInput, NodeTreesMustBeTreesOfExistingNodesWithAffineFiniteTransforms) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  b.doc["nodes"][0]["children"] = {1};
  b.doc["nodes"][1] = {{"children", {0}}};
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, b.gltf()), "m.gltf",
      "nodes[1].children: node 0 is reached twice (glTF nodes form trees: one parent each, no cycles)");
  b = triangle_builder();
  b.doc["nodes"][0]["children"] = {4};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "nodes[0].children: node 4 does not exist (the file has 1)");
  b = triangle_builder();
  b.doc["nodes"][0]["mesh"] = 3;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "nodes[0].mesh: mesh 3 does not exist (the file has 1)");
  b = triangle_builder();
  b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "nodes[0].matrix has 15 numbers (expected 16)");
  b.doc["nodes"][0]["matrix"] = {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "nodes[0].matrix: the last row must be [0, 0, 0, 1]");
  b.doc["nodes"][0].erase("matrix");
  b.doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "nodes[0].rotation is the zero quaternion");
  b.doc["nodes"][0]["rotation"] = {0, 0, 0, 1};
  b.doc["nodes"][0]["scale"] = {1e300, 1, 1};
  b.doc["nodes"][0]["children"] = {1};
  b.doc["nodes"][1] = {{"mesh", 0}, {"scale", {1e300, 1, 1}}};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "nodes[1]: the world transform is not finite");
}

TEST(ReadGltfBadInput, SparseEntriesMustIncreaseAndStayInTheAccessor) {
  TempDir dir;
  for (const auto& [which, problem] : std::vector<std::pair<std::vector<std::uint8_t>, std::string>>{
           {{2, 1}, "sparse indices must increase, but entry 1 is 1 after 2"},
           {{0, 3}, "sparse index 3 (entry 1) is beyond the accessor's 3 elements"}}) {
    GltfBuilder b = triangle_builder();
    b.doc["accessors"][0]["sparse"] = {
        {"count", 2},
        {"indices",
         {{"bufferView", b.add_view(testing::bytes_of(which))}, {"componentType", testing::kGlUnsignedByte}}},
        {"values", {{"bufferView", b.add_view(testing::bytes_of(std::vector<glm::vec3>{{1, 1, 1}, {2, 2, 2}}))}}}};
    SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", problem);
  }
}

TEST(ReadGltfBadInput, ASceneWithoutATriangleIsAnError) {
  TempDir dir;
  GltfBuilder lines;
  lines.single_node_scene({GltfBuilder::primitive(lines.add_positions(kTriangle), -1, testing::kModeLines)});
  SL_EXPECT_FILE_AND_PROBLEM(
      gltf_error(dir, lines.gltf()), "m.gltf",
      "no triangles: the 1 primitive placed in the scene was skipped (meshes[0].primitives[0]: mode LINES "
      "skipped (only triangles are drawn))");
  GltfBuilder empty;
  empty.set_scene({empty.add_node({{"name", "empty"}})});
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, empty.gltf()), "m.gltf", "no triangles: the scene places no mesh");
  GltfBuilder bad_mode = triangle_builder();
  bad_mode.doc["meshes"][0]["primitives"][0]["mode"] = 9;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, bad_mode.gltf()), "m.gltf",
                             "meshes[0].primitives[0]: mode 9 is not a glTF primitive mode");
}

TEST(ReadGltfBadInput, MaterialAndCameraValuesOutsideTheirRangesAreRefused) {
  TempDir dir;
  GltfBuilder b = triangle_builder();
  b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 1.5, 0.5, 1}}}}}};
  b.doc["meshes"][0]["primitives"][0]["material"] = 0;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf",
                             "materials[0].pbrMetallicRoughness.baseColorFactor[1]: 1.5 is outside [0, 1]");
  b = triangle_builder();
  b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 4.0}, {"znear", 0.1}}}}};
  b.doc["nodes"][0]["camera"] = 0;
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "cameras[0].perspective.yfov: 4 is not in (0, pi)");
  b.doc["cameras"][0]["perspective"] = {{"yfov", 1.0}, {"znear", 2.0}, {"zfar", 1.0}};
  SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "cameras[0].perspective.zfar: 1 is not > znear (2)");
  // Negative, and so wide the image would be one row (it became 1024x1 silently).
  for (const double aspect : {-1.5, 1e9}) {
    b.doc["cameras"][0]["perspective"] = {{"yfov", 1.0}, {"znear", 0.1}, {"aspectRatio", aspect}};
    SL_EXPECT_FILE_AND_PROBLEM(gltf_error(dir, b.gltf()), "m.gltf", "cameras[0].perspective.aspectRatio: ");
  }
}

}  // namespace
}  // namespace sightline
