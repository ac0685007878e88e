// read_gltf on files made here: the three containers, index types, modes, strides, sparse and
// quantized accessors, the node hierarchy, instancing, mirroring, materials, cameras and notes.
// Bad input is in read_gltf_bad_input_test.cpp.
#include "mesh/read_gltf.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <numbers>

#include "tests/support/gltf_builder.hpp"
#include "tests/mesh/mesh_test_util.hpp"

namespace sightline {
namespace {

using nlohmann::json;
using testing::Faces;
using testing::GltfBuilder;
using testing::TempDir;

// A quad in z = 0 as two counter-clockwise (seen from +z) triangles over four vertices.
const std::vector<glm::vec3> kQuad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
const std::vector<std::uint16_t> kQuadIndices = {0, 1, 2, 0, 2, 3};
const Faces kQuadFaces = {{0, 1, 2}, {0, 2, 3}};

std::vector<glm::dvec3> as_double(const std::vector<glm::vec3>& v) { return {v.begin(), v.end()}; }

GltfScene read_text(const TempDir& dir, const GltfBuilder& b) { return read_gltf(dir.write("m.gltf", b.gltf())); }

bool has_note_containing(const GltfScene& scene, const std::string& fragment) {
  return std::any_of(scene.notes.begin(), scene.notes.end(),
                     [&](const std::string& n) { return n.find(fragment) != std::string::npos; });
}

// World-space normal of triangle t of a placed mesh (not normalised).
glm::dvec3 world_normal(const GltfMesh& m, std::size_t t) {
  glm::dvec3 p[3];
  for (int k = 0; k < 3; ++k)
    p[k] = glm::dvec3(m.world * glm::dvec4(m.data->positions[m.data->face_indices[3 * t + k]], 1.0));
  return glm::cross(p[1] - p[0], p[2] - p[0]);
}

GltfBuilder quad_builder() {
  GltfBuilder b;
  const int positions = b.add_positions(kQuad);
  b.single_node_scene({GltfBuilder::primitive(positions, b.add_indices(kQuadIndices))});
  return b;
}

TEST(ReadGltf, DataUriGltfGivesObjectSpaceTrianglesNamedByNodeMeshAndPrimitive) {
  TempDir dir;
  const GltfScene scene = read_text(dir, quad_builder());
  ASSERT_EQ(scene.meshes.size(), 1u);
  const GltfMesh& m = scene.meshes[0];
  EXPECT_EQ(m.name, "node#0/mesh#0/primitive 0");
  EXPECT_EQ(m.data->format, "gltf");
  EXPECT_EQ(m.data->positions, as_double(kQuad));
  EXPECT_EQ(testing::faces_of(*m.data), kQuadFaces);
  EXPECT_EQ(m.world, glm::dmat4(1.0));
  EXPECT_FALSE(m.winding_flipped);
  EXPECT_EQ(m.color, glm::vec3(1.0f));  // glTF's default material
  EXPECT_EQ(m.opacity, 1.0f);
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_TRUE(scene.notes.empty()) << scene.notes.front();
}

TEST(ReadGltf, GlbAndExternalBinGiveTheSameMeshAsTheDataUri) {
  TempDir dir;
  const GltfBuilder b = quad_builder();
  const GltfScene glb = read_gltf(dir.write("m.glb", b.glb()));
  dir.write("sub/quad.bin", b.bin);
  const GltfScene external = read_gltf(dir.write("sub/m.gltf", b.gltf_external("quad.bin")));
  for (const GltfScene* s : {&glb, &external}) {
    ASSERT_EQ(s->meshes.size(), 1u);
    EXPECT_EQ(s->meshes[0].data->positions, as_double(kQuad));
    EXPECT_EQ(testing::faces_of(*s->meshes[0].data), kQuadFaces);
  }
  EXPECT_EQ(glb.meshes[0].data->format, "glb");
  EXPECT_EQ(external.meshes[0].data->format, "gltf");
  // The content decides, not the name: .glb bytes in a .gltf file are read as binary.
  EXPECT_EQ(read_gltf(dir.write("binary.gltf", b.glb())).meshes[0].data->format, "glb");
}

// Buffer files must lie in the glTF's folder (read_gltf_bad_input_test.cpp has the refusals);
// a subfolder is inside, and GltfReadOptions::allow_outside_uris lets a file elsewhere be read.
TEST(ReadGltf, BufferFilesInSubfoldersAreReadAndOutsideOnesOnlyWhenAllowed) {
  TempDir dir;
  const GltfBuilder b = quad_builder();
  dir.write("scene/sub/buf.bin", b.bin);
  dir.write("outside.bin", b.bin);
  const auto quad_read = [](const GltfScene& s) {
    return s.meshes.size() == 1 && s.meshes[0].data->positions == as_double(kQuad);
  };
  EXPECT_TRUE(quad_read(read_gltf(dir.write("scene/m.gltf", b.gltf_external("sub/buf.bin")))));
  EXPECT_TRUE(quad_read(read_gltf(dir.write("scene/m.gltf", b.gltf_external("sub/../sub/buf.bin")))));
  const GltfReadOptions allow{.allow_outside_uris = true};
  for (const std::string& uri : {std::string("../outside.bin"), (dir.path() / "outside.bin").string()}) {
    const std::filesystem::path gltf = dir.write("scene/m.gltf", b.gltf_external(uri));
    EXPECT_THROW(read_gltf(gltf), Error) << uri;
    EXPECT_TRUE(quad_read(read_gltf(gltf, nullptr, allow))) << uri;
  }
}

TEST(ReadGltf, EveryIndexTypeAndNoIndicesGiveTheSameTriangles) {
  TempDir dir;
  GltfBuilder b;
  const int positions = b.add_positions(kQuad);
  const std::vector<std::uint8_t> i8(kQuadIndices.begin(), kQuadIndices.end());
  const std::vector<std::uint32_t> i32(kQuadIndices.begin(), kQuadIndices.end());
  // Non-indexed: the six corners written out in order.
  std::vector<glm::vec3> corners;
  for (const std::uint16_t i : kQuadIndices) corners.push_back(kQuad[i]);
  b.single_node_scene({GltfBuilder::primitive(positions, b.add_indices(i8)),
                       GltfBuilder::primitive(positions, b.add_indices(kQuadIndices)),
                       GltfBuilder::primitive(positions, b.add_indices(i32)),
                       GltfBuilder::primitive(b.add_positions(corners))});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 4u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(testing::faces_of(*scene.meshes[k].data), kQuadFaces) << "index type " << k;
  EXPECT_EQ(testing::faces_of(*scene.meshes[3].data), (Faces{{0, 1, 2}, {3, 4, 5}}));
  EXPECT_EQ(scene.meshes[3].data->positions, as_double(corners));
  EXPECT_EQ(scene.meshes[3].name, "node#0/mesh#0/primitive 3");
}

TEST(ReadGltf, StripAlternatesItsWindingAndFanTurnsAboutItsFirstVertex) {
  TempDir dir;
  GltfBuilder b;
  const std::vector<glm::vec3> zigzag = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}};
  const int strip = b.add_positions(zigzag);
  const std::vector<std::uint16_t> reversed = {4, 3, 2, 1, 0};
  b.single_node_scene({GltfBuilder::primitive(strip, -1, testing::kModeStrip),
                       GltfBuilder::primitive(strip, b.add_indices(reversed), testing::kModeStrip),
                       GltfBuilder::primitive(b.add_positions(kQuad), -1, testing::kModeFan)});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 3u);
  // glTF 2.0 §3.7.2.1: strip p_i = {v_i, v_{i+(1+i%2)}, v_{i+(2-i%2)}}; fan p_i = {v_{i+1}, v_{i+2}, v_0}.
  EXPECT_EQ(testing::faces_of(*scene.meshes[0].data), (Faces{{0, 1, 2}, {1, 3, 2}, {2, 3, 4}}));
  EXPECT_EQ(testing::faces_of(*scene.meshes[1].data), (Faces{{4, 3, 2}, {3, 1, 2}, {2, 1, 0}}));
  EXPECT_EQ(testing::faces_of(*scene.meshes[2].data), (Faces{{1, 2, 0}, {2, 3, 0}}));
  // Every strip triangle of the zig-zag faces the same way (here -z: the strip starts clockwise).
  for (std::size_t t = 0; t < 3; ++t) EXPECT_LT(world_normal(scene.meshes[0], t).z, 0.0) << t;
}

TEST(ReadGltf, InterleavedPositionsAreReadThroughByteStrideAndByteOffset) {
  TempDir dir;
  GltfBuilder b;
  // Each vertex: a float normal, then the position (24 bytes apart); the accessor starts at 12.
  std::vector<float> interleaved;
  for (const glm::vec3& p : kQuad) interleaved.insert(interleaved.end(), {9.0f, 9.0f, 9.0f, p.x, p.y, p.z});
  const int view = b.add_view(testing::bytes_of(interleaved), 24);
  const int positions = b.add_accessor(view, testing::kGlFloat, 4, "VEC3", false, 12);
  b.single_node_scene({GltfBuilder::primitive(positions, b.add_indices(kQuadIndices))});
  EXPECT_EQ(read_text(dir, b).meshes[0].data->positions, as_double(kQuad));
}

TEST(ReadGltf, SparseAccessorsReplaceTheListedElementsOfTheirBaseOrOfZeros) {
  TempDir dir;
  GltfBuilder b;
  const std::vector<std::uint16_t> which = {1, 3};
  const std::vector<glm::vec3> values = {{5, 0, 0}, {0, 7, 0}};
  const json sparse = {
      {"count", 2},
      {"indices", {{"bufferView", b.add_view(testing::bytes_of(which))}, {"componentType", testing::kGlUnsignedShort}}},
      {"values", {{"bufferView", b.add_view(testing::bytes_of(values))}}}};
  const int on_base = b.add_positions(kQuad);
  b.doc["accessors"][on_base]["sparse"] = sparse;
  const int on_zeros = b.add_accessor(-1, testing::kGlFloat, 4, "VEC3");
  b.doc["accessors"][on_zeros]["sparse"] = sparse;
  const int indices = b.add_indices(kQuadIndices);
  b.single_node_scene({GltfBuilder::primitive(on_base, indices), GltfBuilder::primitive(on_zeros, indices)});
  const GltfScene scene = read_text(dir, b);
  EXPECT_EQ(scene.meshes[0].data->positions, (std::vector<glm::dvec3>{{0, 0, 0}, {5, 0, 0}, {1, 1, 0}, {0, 7, 0}}));
  EXPECT_EQ(scene.meshes[1].data->positions, (std::vector<glm::dvec3>{{0, 0, 0}, {5, 0, 0}, {0, 0, 0}, {0, 7, 0}}));
}

TEST(ReadGltf, QuantizedPositionsAreDequantizedByTheGltfFormulas) {
  TempDir dir;
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  // Three vertices per type, each component padded to a 4-byte vertex as the spec requires.
  const std::vector<std::int8_t> i8 = {-128, -127, 0, 0, 127, 1, 2, 0, 64, -1, 3, 0};
  const std::vector<std::uint8_t> u8 = {0, 255, 51, 0, 1, 2, 3, 0, 128, 10, 20, 0};
  const std::vector<std::int16_t> i16 = {-32768, -32767, 0, 0, 32767, 100, -100, 0, 1, 2, 3, 0};
  const std::vector<std::uint16_t> u16 = {0, 65535, 13107, 0, 1, 2, 3, 0, 40000, 5, 6, 0};
  std::vector<json> primitives;
  const int indices = b.add_indices(std::vector<std::uint8_t>{0, 1, 2});
  for (bool normalized : {true, false}) {
    primitives.push_back(GltfBuilder::primitive(
        b.add_accessor(b.add_view(testing::bytes_of(i8), 4), testing::kGlByte, 3, "VEC3", normalized), indices));
    primitives.push_back(GltfBuilder::primitive(
        b.add_accessor(b.add_view(testing::bytes_of(u8), 4), testing::kGlUnsignedByte, 3, "VEC3", normalized),
        indices));
    primitives.push_back(GltfBuilder::primitive(
        b.add_accessor(b.add_view(testing::bytes_of(i16), 8), testing::kGlShort, 3, "VEC3", normalized), indices));
    primitives.push_back(GltfBuilder::primitive(
        b.add_accessor(b.add_view(testing::bytes_of(u16), 8), testing::kGlUnsignedShort, 3, "VEC3", normalized),
        indices));
  }
  b.single_node_scene(primitives);
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 8u);
  const auto& p = [&](int mesh) { return scene.meshes[static_cast<std::size_t>(mesh)].data->positions; };
  // Normalized: max(c / 127, -1), c / 255, max(c / 32767, -1), c / 65535 (glTF 2.0 §3.11).
  EXPECT_EQ(p(0), (std::vector<glm::dvec3>{
                      {-1.0, -1.0, 0.0}, {1.0, 1 / 127.0, 2 / 127.0}, {64 / 127.0, -1 / 127.0, 3 / 127.0}}));
  EXPECT_EQ(p(1), (std::vector<glm::dvec3>{
                      {0.0, 1.0, 0.2}, {1 / 255.0, 2 / 255.0, 3 / 255.0}, {128 / 255.0, 10 / 255.0, 20 / 255.0}}));
  EXPECT_EQ(p(2),
            (std::vector<glm::dvec3>{
                {-1.0, -1.0, 0.0}, {1.0, 100 / 32767.0, -100 / 32767.0}, {1 / 32767.0, 2 / 32767.0, 3 / 32767.0}}));
  EXPECT_EQ(p(3), (std::vector<glm::dvec3>{{0.0, 1.0, 0.2},
                                           {1 / 65535.0, 2 / 65535.0, 3 / 65535.0},
                                           {40000 / 65535.0, 5 / 65535.0, 6 / 65535.0}}));
  // Not normalized: the integers themselves (a node transform usually scales them).
  EXPECT_EQ(p(4), (std::vector<glm::dvec3>{{-128, -127, 0}, {127, 1, 2}, {64, -1, 3}}));
  EXPECT_EQ(p(5), (std::vector<glm::dvec3>{{0, 255, 51}, {1, 2, 3}, {128, 10, 20}}));
  EXPECT_EQ(p(6), (std::vector<glm::dvec3>{{-32768, -32767, 0}, {32767, 100, -100}, {1, 2, 3}}));
  EXPECT_EQ(p(7), (std::vector<glm::dvec3>{{0, 65535, 13107}, {1, 2, 3}, {40000, 5, 6}}));
}

TEST(ReadGltf, NodeWorldMatricesAreParentTimesTranslationRotationScaleOrMatrix) {
  TempDir dir;
  GltfBuilder b;
  const int mesh = b.add_mesh({GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices))});
  const double h = std::sqrt(0.5);
  // child: matrix = translate(1, 0, 0) (column-major); parent: T(1, 2, 3) R(90 deg about z) S(2).
  const int child =
      b.add_node({{"name", "child"}, {"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1}}});
  const int parent = b.add_node({{"name", "parent"},
                                 {"mesh", mesh},
                                 {"children", {child}},
                                 {"translation", {1, 2, 3}},
                                 {"rotation", {0, 0, h, h}},
                                 {"scale", {2, 2, 2}}});
  const int sibling = b.add_node({{"mesh", mesh}, {"translation", {0, 0, -4}}});
  b.set_scene({parent, sibling});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 3u);
  // Depth-first in listed order: the parent, its child, then the next root.
  EXPECT_EQ(scene.meshes[0].name, "parent/mesh#0/primitive 0");
  EXPECT_EQ(scene.meshes[1].name, "child/mesh#0/primitive 0");
  EXPECT_EQ(scene.meshes[2].name, "node#2/mesh#0/primitive 0");
  // By hand: (1,0,0) -> child (2,0,0) -> scale (4,0,0) -> rotate (0,4,0) -> translate (1,6,3).
  const auto near = [](glm::dvec3 a, glm::dvec3 e) { return glm::length(a - e) < 1e-12; };
  EXPECT_TRUE(near(glm::dvec3(scene.meshes[1].world * glm::dvec4(1, 0, 0, 1)), {1, 6, 3}));
  EXPECT_TRUE(near(glm::dvec3(scene.meshes[0].world * glm::dvec4(1, 0, 0, 1)), {1, 4, 3}));
  EXPECT_EQ(scene.meshes[2].world * glm::dvec4(1, 0, 0, 1), glm::dvec4(1, 0, -4, 1));
  EXPECT_FALSE(scene.meshes[1].winding_flipped);
}

TEST(ReadGltf, AMeshPlacedByTwoNodesIsTwoMeshesSharingOneDecodedCopy) {
  TempDir dir;
  GltfBuilder b;
  const int mesh = b.add_mesh({GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices))}, "tile");
  b.set_scene({b.add_node({{"name", "a"}, {"mesh", mesh}}),
               b.add_node({{"name", "b"}, {"mesh", mesh}, {"translation", {2, 0, 0}}})});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[0].name, "a/tile/primitive 0");
  EXPECT_EQ(scene.meshes[1].name, "b/tile/primitive 0");
  EXPECT_EQ(scene.meshes[0].data, scene.meshes[1].data);
  EXPECT_EQ(scene.meshes[1].world[3], glm::dvec4(2, 0, 0, 1));
}

TEST(ReadGltf, MirroringNodesReverseTheWindingSoFrontFacesStayFrontInWorldSpace) {
  TempDir dir;
  GltfBuilder b;
  const int mesh = b.add_mesh({GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices))});
  // Mirrored by a scale, by a matrix, and twice (parent and child: not mirrored in the end).
  const int inner = b.add_node({{"mesh", mesh}, {"scale", {1, -1, 1}}});
  b.set_scene({b.add_node({{"mesh", mesh}}), b.add_node({{"mesh", mesh}, {"scale", {-1, 1, 1}}}),
               b.add_node({{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1}}}),
               b.add_node({{"scale", {1, 1, -1}}, {"children", {inner}}})});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 4u);
  EXPECT_FALSE(scene.meshes[0].winding_flipped);
  EXPECT_TRUE(scene.meshes[1].winding_flipped);
  EXPECT_TRUE(scene.meshes[2].winding_flipped);
  EXPECT_FALSE(scene.meshes[3].winding_flipped);
  EXPECT_EQ(testing::faces_of(*scene.meshes[1].data), (Faces{{0, 2, 1}, {0, 3, 2}}));
  EXPECT_EQ(scene.meshes[1].data, scene.meshes[2].data);  // one reversed copy serves both
  // The quad faces +z; mirrored in x it still faces +z, mirrored in z it faces -z: as it looks.
  for (std::size_t t = 0; t < 2; ++t) {
    EXPECT_GT(world_normal(scene.meshes[0], t).z, 0.0);
    EXPECT_GT(world_normal(scene.meshes[1], t).z, 0.0);
    EXPECT_LT(world_normal(scene.meshes[2], t).z, 0.0);
    EXPECT_LT(world_normal(scene.meshes[3], t).z, 0.0);
  }
}

TEST(ReadGltf, BaseColorFactorIsTheColourAndOnlyBlendMakesItsAlphaTheOpacity) {
  TempDir dir;
  GltfBuilder b;
  b.doc["materials"] = {
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.25, 0.5, 0.75, 0.4}}}}, {"alphaMode", "BLEND"}},
      {{"pbrMetallicRoughness", {{"baseColorFactor", {0.1, 0.2, 0.3, 0.4}}}}},
      {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0, 0.4}}}}, {"alphaMode", "MASK"}}};
  const int positions = b.add_positions(kQuad), indices = b.add_indices(kQuadIndices);
  b.single_node_scene({GltfBuilder::primitive(positions, indices, testing::kModeTriangles, 0),
                       GltfBuilder::primitive(positions, indices, testing::kModeTriangles, 1),
                       GltfBuilder::primitive(positions, indices, testing::kModeTriangles, 2),
                       GltfBuilder::primitive(positions, indices)});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 4u);
  EXPECT_EQ(scene.meshes[0].color, glm::vec3(0.25f, 0.5f, 0.75f));
  EXPECT_EQ(scene.meshes[0].opacity, 0.4f);
  EXPECT_EQ(scene.meshes[1].color, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(scene.meshes[1].opacity, 1.0f);
  EXPECT_EQ(scene.meshes[2].opacity, 1.0f);
  EXPECT_TRUE(has_note_containing(scene, "materials[2]: alphaMode MASK drawn opaque"));
  EXPECT_EQ(scene.meshes[3].color, glm::vec3(1.0f));
}

TEST(ReadGltf, PerspectiveCamerasBecomeNamedCamerasPlacedByTheirNodes) {
  TempDir dir;
  GltfBuilder b;
  b.single_node_scene({GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices))});
  b.doc["cameras"] = {
      {{"type", "perspective"},
       {"name", "front"},
       {"perspective", {{"yfov", std::numbers::pi / 3}, {"znear", 0.5}, {"zfar", 50.0}, {"aspectRatio", 1.5}}}},
      {{"type", "perspective"}, {"perspective", {{"yfov", 1.0}, {"znear", 0.1}}}},
      {{"type", "orthographic"}, {"name", "plan"}, {"orthographic", {{"xmag", 2}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}},
      {{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0}, {"zfar", 10}}}}};
  const double h = std::sqrt(0.5);
  // "front" at (1, 2, 3) turned 90 degrees about +y: it looks down -x, up stays +y.
  const int front = b.add_node({{"camera", 0}, {"translation", {1, 2, 3}}, {"rotation", {0, h, 0, h}}});
  const int side = b.add_node({{"name", "rig"}, {"camera", 1}, {"translation", {0, 0, 9}}});
  const int again = b.add_node({{"name", "rig2"}, {"camera", 0}});
  const int ortho = b.add_node({{"camera", 2}, {"translation", {0, 5, 0}}, {"rotation", {-h, 0, 0, h}}});
  const int flush = b.add_node({{"camera", 3}});
  b.doc["scenes"][0]["nodes"] = {0, front, side, again, ortho, flush};
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.cameras.size(), 5u);

  const NamedCamera& c = scene.cameras[0];
  EXPECT_EQ(c.name, "front");
  EXPECT_EQ(c.spec.camera.eye, glm::dvec3(1, 2, 3));
  const glm::dvec3 view = glm::normalize(c.spec.camera.target - c.spec.camera.eye);
  EXPECT_LT(glm::length(view - glm::dvec3(-1, 0, 0)), 1e-12);
  EXPECT_LT(glm::length(c.spec.camera.up - glm::dvec3(0, 1, 0)), 1e-12);
  EXPECT_DOUBLE_EQ(c.spec.camera.fov_y_deg, 60.0);
  EXPECT_TRUE(c.spec.has_clip);
  EXPECT_EQ(c.spec.camera.near, 0.5);
  EXPECT_EQ(c.spec.camera.far, 50.0);
  EXPECT_TRUE(c.spec.has_size);
  EXPECT_EQ(c.spec.camera.width, kGltfCameraWidth);
  EXPECT_EQ(c.spec.camera.height, 683);  // 1024 / 1.5, rounded

  // Unnamed, no zfar, no aspect: clip planes and size are left to the scene and the command.
  EXPECT_EQ(scene.cameras[1].name, "camera#1");
  EXPECT_EQ(scene.cameras[1].spec.camera.eye, glm::dvec3(0, 0, 9));
  EXPECT_EQ(scene.cameras[1].spec.camera.target.z < 9.0, true);
  EXPECT_FALSE(scene.cameras[1].spec.has_clip);
  EXPECT_FALSE(scene.cameras[1].spec.has_size);
  EXPECT_TRUE(has_note_containing(scene, "camera 'camera#1' has no zfar"));
  // The same camera on a second node.
  EXPECT_EQ(scene.cameras[2].name, "front@rig2");
  // Orthographic: at (0, 5, 0) turned -90 degrees about +x it looks straight down; 4 x 2 units
  // across, so 1024 x 512 pixels of 4/1024 units.
  const NamedCamera& plan = scene.cameras[3];
  EXPECT_EQ(plan.name, "plan");
  ASSERT_TRUE(plan.spec.camera.orthographic.has_value());
  EXPECT_LT(glm::length(glm::normalize(plan.spec.camera.target - plan.spec.camera.eye) - glm::dvec3(0, -1, 0)), 1e-12);
  EXPECT_EQ(plan.spec.camera.width, kGltfCameraWidth);
  EXPECT_EQ(plan.spec.camera.height, 512);
  EXPECT_DOUBLE_EQ(plan.spec.camera.orthographic->pixel_size, 4.0 / 1024.0);
  EXPECT_TRUE(plan.spec.has_clip);
  EXPECT_EQ(plan.spec.camera.near, 0.1);
  EXPECT_EQ(plan.spec.camera.far, 10.0);
  // znear 0 (allowed for orthographic cameras): the near plane a hair after the eye's, noted.
  ASSERT_TRUE(scene.cameras[4].spec.camera.orthographic.has_value());
  EXPECT_GT(scene.cameras[4].spec.camera.near, 0.0);
  EXPECT_LT(scene.cameras[4].spec.camera.near, 1e-6);
  EXPECT_TRUE(has_note_containing(scene, "camera 'camera#3' has znear 0"));
}

TEST(ReadGltf, PointsAndLinesAreSkippedWithANoteAndTheTrianglesKept) {
  TempDir dir;
  GltfBuilder b;
  const int positions = b.add_positions(kQuad), indices = b.add_indices(kQuadIndices);
  b.single_node_scene({GltfBuilder::primitive(positions, indices, testing::kModeLines),
                       GltfBuilder::primitive(positions, indices),
                       GltfBuilder::primitive(positions, -1, testing::kModePoints),
                       GltfBuilder::primitive(b.add_positions({{0, 0, 0}, {1, 0, 0}}), -1, testing::kModeFan)});
  const GltfScene scene = read_text(dir, b);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "node#0/mesh#0/primitive 1");
  EXPECT_TRUE(has_note_containing(scene, "meshes[0].primitives[0]: mode LINES skipped"));
  EXPECT_TRUE(has_note_containing(scene, "meshes[0].primitives[2]: mode POINTS skipped"));
  EXPECT_TRUE(has_note_containing(scene, "meshes[0].primitives[3]: 2 vertices make no TRIANGLE_FAN triangle"));
}

TEST(ReadGltf, TheDefaultSceneIsDrawnAndWithoutOneEveryScene) {
  TempDir dir;
  GltfBuilder b;
  const int mesh = b.add_mesh({GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices))});
  const int a = b.add_node({{"name", "a"}, {"mesh", mesh}}), c = b.add_node({{"name", "c"}, {"mesh", mesh}});
  b.doc["scenes"] = {{{"nodes", {a}}}, {{"nodes", {c, a}}}};
  b.doc["scene"] = 1;
  const GltfScene chosen = read_text(dir, b);
  ASSERT_EQ(chosen.meshes.size(), 2u);
  EXPECT_EQ(chosen.meshes[0].name, "c/mesh#0/primitive 0");
  b.doc.erase("scene");
  const GltfScene all = read_text(dir, b);
  ASSERT_EQ(all.meshes.size(), 2u);  // "a" is in both scenes and drawn once
  EXPECT_EQ(all.meshes[0].name, "a/mesh#0/primitive 0");
  EXPECT_EQ(all.meshes[1].name, "c/mesh#0/primitive 0");
  EXPECT_TRUE(has_note_containing(all, "no default scene: all 2 scenes are drawn"));
  EXPECT_TRUE(has_note_containing(all, "nodes[0] is in scenes[0] and scenes[1]: drawn once"));
  b.doc.erase("scenes");
  EXPECT_EQ(read_text(dir, b).meshes.size(), 2u);  // no scenes at all: every root node
}

TEST(ReadGltf, TexturesAreNeverDecodedAndIgnoredFeaturesAreNoted) {
  TempDir dir;
  GltfBuilder b;
  b.single_node_scene(
      {GltfBuilder::primitive(b.add_positions(kQuad), b.add_indices(kQuadIndices), testing::kModeTriangles, 0)});
  // Images that would fail to decode (not PNG at all), one embedded, one a missing file.
  b.doc["images"] = {{{"uri", "data:image/png;base64," + testing::base64("not a png")}}, {{"uri", "missing.png"}}};
  b.doc["textures"] = {{{"source", 0}}, {{"source", 1}}};
  b.doc["materials"] = {
      {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {0.5, 0.5, 0.5, 1}}}}}};
  b.doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] =
      b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
  b.doc["extensionsUsed"] = {"KHR_materials_unlit", "KHR_texture_transform"};
  b.doc["extensionsRequired"] = {"KHR_texture_transform"};
  const GltfScene scene = read_text(dir, b);
  EXPECT_EQ(scene.meshes[0].color, glm::vec3(0.5f));
  EXPECT_TRUE(has_note_containing(scene, "textures ignored"));
  EXPECT_TRUE(has_note_containing(scene, "vertex colours (COLOR_0) ignored"));
  EXPECT_TRUE(has_note_containing(scene, "extension KHR_materials_unlit ignored"));
  EXPECT_TRUE(has_note_containing(scene, "required extension KHR_texture_transform changes only the look"));
}

}  // namespace
}  // namespace sightline
