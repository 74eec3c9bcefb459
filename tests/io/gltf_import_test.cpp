// Import of well-formed files that our exporter does not write: .gltf with embedded data,
// strips and fans, interleaved and byte indices, node hierarchies, scene selection.
#include "io/gltf_import.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "mesh/mesh_measure.hpp"
#include "io/gltf_export.hpp"
#include "io/gltf_test_util.hpp"

namespace bs {
namespace {

using gltf_test::ScratchDir;
using nlohmann::json;

// A hand-built glTF document with one embedded buffer.
struct Doc {
  json j = {{"asset", {{"version", "2.0"}}}};
  std::vector<unsigned char> bin;

  int view(const void* data, std::size_t bytes, std::size_t stride = 0) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (stride != 0) v["byteStride"] = stride;
    const auto* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + bytes);
    j["bufferViews"].push_back(v);
    return static_cast<int>(j["bufferViews"].size() - 1);
  }
  int accessor(int view, int component, const char* type, std::size_t count, std::size_t offset = 0) {
    j["accessors"].push_back({{"bufferView", view}, {"componentType", component}, {"type", type},
                              {"count", count}, {"byteOffset", offset}});
    return static_cast<int>(j["accessors"].size() - 1);
  }
  std::string gltf() const {
    json out = j;
    out["buffers"] = json::array({{{"byteLength", bin.size()},
                                   {"uri", "data:application/octet-stream;base64," + gltf_test::base64(bin)}}});
    return out.dump(1);
  }
};

// Four vertices of the unit square in z = 0, counter-clockwise seen from +z.
const std::vector<glm::vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};

void expect_facing_plus_z(const TriMesh& m) {
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
                    c = m.positions[m.indices[3 * t + 2]];
    EXPECT_GT(glm::cross(b - a, c - a).z, 0.0f) << "triangle " << t;
  }
}

TEST(GltfImport, EmbeddedDataUriGltfMatchesGlb) {
  ScratchDir dir("datauri");
  const TriMesh s = gltf_test::sphere(2.0f, 6, 8);
  ExportScene scene;
  scene.meshes.push_back({"s", &s, {0.1f, 0.2f, 0.3f, 1.0f}, false});
  ASSERT_TRUE(export_glb(dir / "s.glb", scene));
  gltf_test::Glb g = gltf_test::unpack(gltf_test::read_bytes(dir / "s.glb"));
  g.json["buffers"][0]["uri"] = "data:application/gltf-buffer;base64," + gltf_test::base64(g.bin);
  gltf_test::write_text(dir / "s.gltf", g.json.dump(2));

  auto a = import_gltf(dir / "s.glb");
  auto b = import_gltf(dir / "s.gltf");
  ASSERT_TRUE(a) << a.error().message();
  ASSERT_TRUE(b) << b.error().message();
  ASSERT_EQ(b->meshes.size(), 1u);
  EXPECT_EQ(a->meshes[0].mesh.positions, b->meshes[0].mesh.positions);
  EXPECT_EQ(a->meshes[0].mesh.indices, b->meshes[0].mesh.indices);
  EXPECT_EQ(a->meshes[0].mesh.normals, b->meshes[0].mesh.normals);
}

TEST(GltfImport, TriangleStripKeepsWindingAndDropsJoins) {
  ScratchDir dir("strip");
  Doc d;
  const int pos = d.accessor(d.view(kSquare.data(), 48), 5126, "VEC3", 4);
  const std::uint16_t strip[] = {0, 1, 2, 3, 3, 3};  // the trailing repeats draw nothing
  const int idx = d.accessor(d.view(strip, sizeof strip), 5123, "SCALAR", 6);
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"indices", idx}, {"mode", 5}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  gltf_test::write_text(dir / "strip.gltf", d.gltf());
  auto a = import_gltf(dir / "strip.gltf");
  ASSERT_TRUE(a) << a.error().message();
  ASSERT_EQ(a->meshes.size(), 1u);
  EXPECT_EQ(a->meshes[0].mesh.triangle_count(), 2u);
  expect_facing_plus_z(a->meshes[0].mesh);
  EXPECT_TRUE(a->meshes[0].mesh.normals.empty());
  EXPECT_FALSE(a->scene_unit_to_metres.has_value());
}

TEST(GltfImport, TriangleFanWithoutIndices) {
  ScratchDir dir("fan");
  Doc d;
  const std::vector<glm::vec3> fan = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  const int pos = d.accessor(d.view(fan.data(), fan.size() * 12), 5126, "VEC3", fan.size());
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 6}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  gltf_test::write_text(dir / "fan.gltf", d.gltf());
  auto a = import_gltf(dir / "fan.gltf");
  ASSERT_TRUE(a) << a.error().message();
  EXPECT_EQ(a->meshes[0].mesh.triangle_count(), 3u);
  expect_facing_plus_z(a->meshes[0].mesh);
}

TEST(GltfImport, InterleavedAttributesAndByteIndices) {
  ScratchDir dir("interleaved");
  Doc d;
  std::vector<float> inter;  // position, normal, position, normal, ...
  for (const glm::vec3& p : kSquare) inter.insert(inter.end(), {p.x, p.y, p.z, 0.0f, 0.0f, 2.0f});
  const int v = d.view(inter.data(), inter.size() * 4, 24);
  const int pos = d.accessor(v, 5126, "VEC3", 4, 0);
  const int nrm = d.accessor(v, 5126, "VEC3", 4, 12);
  const std::uint8_t tris[] = {0, 1, 2, 2, 1, 3};
  const int idx = d.accessor(d.view(tris, sizeof tris), 5121, "SCALAR", 6);
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  gltf_test::write_text(dir / "i.gltf", d.gltf());
  auto a = import_gltf(dir / "i.gltf");
  ASSERT_TRUE(a) << a.error().message();
  const TriMesh& m = a->meshes[0].mesh;
  EXPECT_EQ(m.positions, kSquare);
  ASSERT_EQ(m.normals.size(), 4u);
  for (const glm::vec3& n : m.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));  // normalised
  EXPECT_EQ(m.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3}));
}

TEST(GltfImport, NodeHierarchyComposesTransformsAndNormals) {
  ScratchDir dir("tree");
  Doc d;
  const int pos = d.accessor(d.view(kSquare.data(), 48), 5126, "VEC3", 4);
  const std::vector<glm::vec3> up(4, glm::vec3(0, 0, 1));
  const int nrm = d.accessor(d.view(up.data(), 48), 5126, "VEC3", 4);
  d.j["meshes"] = {{{"name", "sq"}, {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"mode", 5}}}}}};
  // parent: translate (10, 0, 0); child: scale (2, 1, 1) then rotate 90 degrees about x
  // (column-major matrix), so +z normals turn to -y.
  d.j["nodes"] = {{{"name", "parent"}, {"translation", {10, 0, 0}}, {"children", {1}}},
                  {{"name", "child"}, {"mesh", 0},
                   {"matrix", {2, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1}}}};
  d.j["scenes"] = {{{"nodes", {0}}}};
  gltf_test::write_text(dir / "tree.gltf", d.gltf());
  auto a = import_gltf(dir / "tree.gltf");
  ASSERT_TRUE(a) << a.error().message();
  ASSERT_EQ(a->meshes.size(), 1u);
  const TriMesh& m = a->meshes[0].mesh;
  EXPECT_EQ(a->meshes[0].name, "child/sq");
  EXPECT_EQ(m.positions[3], glm::vec3(12, 0, 1));  // (1,1,0) -> scale (2,1,0) -> rot (2,0,1) -> +10
  for (const glm::vec3& n : m.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, -1, 0)), 0.0f, 1e-6f);
}

TEST(GltfImport, SceneSelectionAndParentlessFallback) {
  ScratchDir dir("scenes");
  Doc d;
  const int pos = d.accessor(d.view(kSquare.data(), 48), 5126, "VEC3", 4);
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}}}, {"mode", 5}}}}}};
  d.j["nodes"] = {{{"name", "a"}, {"mesh", 0}}, {{"name", "b"}, {"mesh", 0}}, {{"name", "c"}, {"mesh", 0}}};
  d.j["scenes"] = {{{"nodes", {0}}}, {{"nodes", {1, 2}}}};
  d.j["scene"] = 1;
  gltf_test::write_text(dir / "s1.gltf", d.gltf());
  auto a = import_gltf(dir / "s1.gltf");
  ASSERT_TRUE(a) << a.error().message();
  ASSERT_EQ(a->meshes.size(), 2u);
  EXPECT_EQ(a->meshes[0].name, "b/");
  d.j.erase("scene");
  gltf_test::write_text(dir / "s0.gltf", d.gltf());
  a = import_gltf(dir / "s0.gltf");
  ASSERT_TRUE(a) << a.error().message();
  EXPECT_EQ(a->meshes.size(), 1u);  // scenes[0]
  d.j.erase("scenes");
  gltf_test::write_text(dir / "none.gltf", d.gltf());
  a = import_gltf(dir / "none.gltf");
  ASSERT_TRUE(a) << a.error().message();
  EXPECT_EQ(a->meshes.size(), 3u);  // every parentless node
}

TEST(GltfImport, ImagesAndTexturesAreIgnoredNotLoaded) {
  ScratchDir dir("images");
  Doc d;
  const int pos = d.accessor(d.view(kSquare.data(), 48), 5126, "VEC3", 4);
  d.j["meshes"] = {{{"primitives", {{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", pos}}}, {"mode", 5}, {"material", 0}}}}}};
  d.j["nodes"] = {{{"mesh", 0}}};
  // An image an unguarded loader would try to fetch, and one whose bufferView lies.
  d.j["images"] = {{{"uri", "../../../../etc/passwd"}}, {{"bufferView", 0}, {"mimeType", "image/png"}}};
  d.j["bufferViews"][0]["byteOffset"] = 0;
  d.j["textures"] = {{{"source", 0}}};
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}, {"baseColorFactor", {1, 0.5, 0.25, 1}}}}}};
  gltf_test::write_text(dir / "img.gltf", d.gltf());
  auto a = import_gltf(dir / "img.gltf");
  ASSERT_TRUE(a) << a.error().message();
  EXPECT_EQ(a->meshes[0].base_color, glm::vec4(1, 0.5f, 0.25f, 1));
  bool warned = false;
  for (const std::string& w : a->warnings) warned |= w.find("images ignored") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace bs
