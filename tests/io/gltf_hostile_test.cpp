// Hostile files: each is a valid export patched to lie in one way, and must be refused with
// an error that names the file and the place. Run under AddressSanitizer these also show
// that the importer never reads outside the data it was given.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/gltf_export.hpp"
#include "io/gltf_import.hpp"
#include "io/gltf_test_util.hpp"

namespace bs {
namespace {

using gltf_test::Glb;
using nlohmann::json;

class GltfHostile : public ::testing::Test {
 protected:
  // The valid base: one cube mesh, one node. Accessors 0 POSITION, 1 NORMAL, 2 indices
  // (UNSIGNED_SHORT), each in its own bufferView of the same index.
  void SetUp() override {
    const TriMesh cube = gltf_test::cube();
    ExportScene scene;
    scene.unit_to_metres = 1.0;
    scene.meshes.push_back({"cube", &cube, {1, 1, 1, 1}, false});
    ASSERT_TRUE(export_glb(m_dir / "base.glb", scene));
    m_bytes = gltf_test::read_bytes(m_dir / "base.glb");
    m_base = gltf_test::unpack(m_bytes);
    ASSERT_EQ(m_base.json["meshes"][0]["primitives"][0]["indices"], 2);
    ASSERT_EQ(m_base.json["accessors"][2]["componentType"], 5123);
    ASSERT_TRUE(import_gltf(m_dir / "base.glb")) << "the base must be valid";
  }

  // Imports `bytes` as `name` and checks that it is refused at `place` for `reason`.
  void refused(const std::string& name, const std::vector<unsigned char>& bytes, const std::string& place,
               const std::string& reason, const ImportLimits& limits = {}) {
    gltf_test::write_bytes(m_dir / name, bytes);
    refused_file(name, place, reason, limits);
  }
  void refused(const std::string& name, const Glb& g, const std::string& place, const std::string& reason,
               const ImportLimits& limits = {}) {
    refused(name, gltf_test::pack(g.json, g.bin), place, reason, limits);
  }
  void refused_text(const std::string& name, const std::string& text, const std::string& place,
                    const std::string& reason) {
    gltf_test::write_text(m_dir / name, text);
    refused_file(name, place, reason, {});
  }
  void refused_file(const std::string& name, const std::string& place, const std::string& reason,
                    const ImportLimits& limits) {
    auto r = import_gltf(m_dir / name, limits);
    ASSERT_FALSE(r) << name << " was accepted";
    const std::string msg = r.error().message();
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_EQ(r.error().place, place) << msg;
    EXPECT_NE(r.error().reason.find(reason), std::string::npos) << name << ": " << msg;
  }

  // The base as a .gltf text with its buffer embedded as a data URI.
  json as_gltf() const {
    json j = m_base.json;
    j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + gltf_test::base64(m_base.bin);
    return j;
  }

  std::size_t index_bytes_at() const { return m_base.json["bufferViews"][2].value("byteOffset", 0u); }

  gltf_test::ScratchDir m_dir{"hostile"};
  std::vector<unsigned char> m_bytes;
  Glb m_base;
};

TEST_F(GltfHostile, TruncatedGlb) {
  refused("short.glb", std::vector<unsigned char>(m_bytes.begin(), m_bytes.begin() + 100), "GLB header",
          "but the file has 100");
  refused("tiny.glb", std::vector<unsigned char>(m_bytes.begin(), m_bytes.begin() + 10), "GLB header", "too short");
  // Cut inside the BIN chunk with the total length patched to match: the chunk lies.
  auto cut = std::vector<unsigned char>(m_bytes.begin(), m_bytes.end() - 16);
  gltf_test::put_u32(cut, 8, static_cast<std::uint32_t>(cut.size()));
  refused("cut.glb", cut, "GLB chunk 1", "remain in the file");
  refused("empty.glb", std::vector<unsigned char>{}, "file", "neither a GLB");
}

TEST_F(GltfHostile, WrongMagicAndVersion) {
  auto b = m_bytes;
  b[3] = 'X';
  refused("magic.glb", b, "file", "neither a GLB");
  b = m_bytes;
  gltf_test::put_u32(b, 4, 1);
  refused("version.glb", b, "GLB header", "version 1");
}

TEST_F(GltfHostile, ChunkLengthsLie) {
  auto b = m_bytes;
  gltf_test::put_u32(b, 12, 0x7FFFFFF0u);
  refused("json_len.glb", b, "GLB chunk 0", "remain in the file");
  // The BIN length counted without its 8-byte header: tinygltf 2.7's own check lets this
  // one read 8 bytes past the end of the file.
  b = m_bytes;
  const std::size_t bin_at = 20 + gltf_test::get_u32(b, 12);
  gltf_test::put_u32(b, bin_at, gltf_test::get_u32(b, bin_at) + 8);
  refused("bin_len.glb", b, "GLB chunk 1", "remain in the file");
  b = m_bytes;
  gltf_test::put_u32(b, bin_at, gltf_test::get_u32(b, bin_at) - 2);
  refused("bin_odd.glb", b, "GLB chunk 1", "not a multiple of 4");
  b = m_bytes;
  gltf_test::put_u32(b, bin_at, gltf_test::get_u32(b, bin_at) - 4);
  refused("bin_short.glb", b, "GLB chunk 2", "chunk header runs past");
  b = m_bytes;
  gltf_test::put_u32(b, 16, 0x004E4942u);  // first chunk claims to be BIN
  refused("json_type.glb", b, "GLB chunk 0", "must be JSON");
}

TEST_F(GltfHostile, BufferByteLengthLargerThanData) {
  Glb g = m_base;
  g.json["buffers"][0]["byteLength"] = g.bin.size() + 64;
  refused("buflen.glb", g, "buffers[0]", "does not match the BIN chunk");
  json j = as_gltf();
  j["buffers"][0]["byteLength"] = m_base.bin.size() + 1;
  refused_text("buflen.gltf", j.dump(), "buffers[0]", "embedded data holds");
  g = m_base;
  g.json["buffers"].push_back({{"byteLength", 4}});  // a second buffer cannot use the BIN chunk
  refused("twobin.glb", g, "buffers[1]", "only the first buffer");
  g = m_base;
  g.bin.clear();
  refused("nobin.glb", g, "buffers[0]", "the file has none");
}

TEST_F(GltfHostile, BufferViewBeyondBuffer) {
  Glb g = m_base;
  g.json["bufferViews"][1]["byteOffset"] = 1000000;
  refused("view_off.glb", g, "bufferViews[1]", "run past the end of buffers[0]");
  g = m_base;
  g.json["bufferViews"][1]["byteLength"] = std::numeric_limits<std::uint64_t>::max();
  refused("view_len.glb", g, "bufferViews[1]", "run past the end");
  g = m_base;
  g.json["bufferViews"][0]["buffer"] = 3;
  refused("view_buf.glb", g, "bufferViews[0]", "buffers[3], which does not exist");
  g = m_base;
  g.json["bufferViews"][0]["byteOffset"] = -8;  // tinygltf alone would read this as 0
  refused("view_neg.glb", g, "bufferViews[0]", "not a non-negative integer");
  g = m_base;
  g.json["bufferViews"][0]["byteStride"] = 3;
  refused("stride.glb", g, "bufferViews[0]", "byteStride 3");
}

TEST_F(GltfHostile, AccessorOutOfRange) {
  Glb g = m_base;
  g.json["accessors"][0]["count"] = 9;  // 8 vertices fill the view exactly
  refused("acc_count.glb", g, "accessors[0]", "run past the end of bufferViews[0]");
  g = m_base;
  g.json["accessors"][0]["byteOffset"] = 4;
  refused("acc_off.glb", g, "accessors[0]", "run past the end");
  g = m_base;
  g.json["accessors"][0]["byteOffset"] = 2;
  g.json["accessors"][0]["count"] = 7;
  refused("acc_align.glb", g, "accessors[0]", "not aligned");
  g = m_base;
  g.json["bufferViews"][0]["byteStride"] = 8;
  refused("acc_stride.glb", g, "accessors[0]", "smaller than one element");
  g = m_base;
  g.json["accessors"][0]["bufferView"] = 50;
  refused("acc_view.glb", g, "accessors[0]", "bufferViews[50], which does not exist");
  g = m_base;
  g.json["accessors"][0].erase("bufferView");
  refused("acc_noview.glb", g, "accessors[0]", "without a bufferView");
}

TEST_F(GltfHostile, OutOfRangeReferences) {
  Glb g = m_base;
  g.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99;
  refused("attr.glb", g, "meshes[0].primitives[0]", "accessors[99], which does not exist");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["indices"] = 3;
  refused("indices.glb", g, "meshes[0].primitives[0]", "accessors[3], which does not exist");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["indices"] = -1;
  refused("indices_neg.glb", g, "meshes[0].primitives[0]", "not a valid index");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["indices"] = 4294967298.0 - 0.5;  // not an integer
  refused("indices_float.glb", g, "meshes[0].primitives[0]", "not a valid index");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["indices"] = 4294967298ull;  // tinygltf would wrap it to 2
  refused("indices_wrap.glb", g, "meshes[0].primitives[0]", "not a valid index");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["material"] = 7;
  refused("material.glb", g, "meshes[0].primitives[0]", "materials[7], which does not exist");
  g = m_base;
  g.json["meshes"][0]["primitives"][0]["mode"] = 9;
  refused("mode.glb", g, "meshes[0].primitives[0]", "mode 9");
  g = m_base;
  g.json["nodes"][0]["mesh"] = 5;
  refused("node_mesh.glb", g, "nodes[0]", "meshes[5], which does not exist");
  g = m_base;
  g.json["scenes"][0]["nodes"] = {4};
  refused("scene_node.glb", g, "scenes[0]", "nodes[4], which does not exist");
  g = m_base;
  g.json["scene"] = 2;
  refused("scene.glb", g, "scene", "does not exist");
}

TEST_F(GltfHostile, IndexPastVertexCount) {
  Glb g = m_base;
  const std::uint16_t past = 8;  // the cube has 8 vertices
  std::memcpy(g.bin.data() + index_bytes_at() + 2 * 5, &past, 2);
  refused("index8.glb", g, "accessors[2]", "index 5 is 8, past the 8 vertices");
  const std::uint16_t max = 0xFFFF;
  std::memcpy(g.bin.data() + index_bytes_at(), &max, 2);
  refused("index_max.glb", g, "accessors[2]", "index 0 is 65535");
  g = m_base;
  g.json["accessors"][2]["count"] = 35;
  refused("index_count.glb", g, "meshes[0].primitives[0]", "not a whole number of triangles");
}

TEST_F(GltfHostile, ExternalUrisAreNeverOpened) {
  const std::pair<const char*, const char*> cases[] = {
      {"../../etc/passwd", "path outside the asset's folder"},
      {"/etc/passwd", "path outside the asset's folder"},
      {"..\\..\\secret.bin", "path outside the asset's folder"},
      {"http://example.com/a.bin", "remote URI"},
      {"https://example.com/a.bin", "remote URI"},
      {"file:///etc/passwd", "remote URI"},
      {"base.bin", "external file"},
      {"data:text/plain;base64,AAAA", "data URI that is not base64"},
      {"data:application/octet-stream,raw", "data URI that is not base64"},
  };
  int k = 0;
  for (const auto& [uri, why] : cases) {
    json j = as_gltf();
    j["buffers"][0]["uri"] = uri;
    refused_text("uri" + std::to_string(k) + ".gltf", j.dump(), "buffers[0].uri", why);
    Glb g = m_base;
    g.json["buffers"][0]["uri"] = uri;
    refused("uri" + std::to_string(k) + ".glb", g, "buffers[0].uri", why);
    ++k;
  }
  json j = as_gltf();
  j["buffers"][0].erase("uri");
  refused_text("no_uri.gltf", j.dump(), "buffers[0]", "only the first buffer of a GLB");
  j = as_gltf();
  std::string uri = j["buffers"][0]["uri"];
  uri[uri.size() - 5] = '*';
  j["buffers"][0]["uri"] = uri;
  refused_text("bad_b64.gltf", j.dump(), "buffers[0].uri", "invalid base64");
}

TEST_F(GltfHostile, HugeCounts) {
  Glb g = m_base;
  g.json["accessors"][0]["count"] = 2147483648ull;
  refused("count31.glb", g, "accessors[0]", "count 2147483648 is over the limit");
  g.json["accessors"][0]["count"] = std::numeric_limits<std::uint64_t>::max();
  refused("count64.glb", g, "accessors[0]", "is over the limit");
  g.json["accessors"][0]["count"] = 0;
  refused("count0.glb", g, "accessors[0]", "count is 0");
  // Instancing multiplies: two placements of 8 vertices with a limit of 10.
  g = m_base;
  g.json["nodes"].push_back({{"mesh", 0}});
  g.json["scenes"][0]["nodes"].push_back(1);
  ImportLimits limits;
  limits.max_vertices = 10;
  refused("instances.glb", g, "meshes[0].primitives[0]", "exceeds the limit of 10 vertices", limits);
  limits = {};
  limits.max_triangles = 20;
  refused("instances_t.glb", g, "meshes[0].primitives[0]", "exceeds the limit of 20 triangles", limits);
  limits = {};
  limits.max_file_bytes = 100;
  refused("big.glb", m_bytes, "file", "over the limit of 100", limits);
}

TEST_F(GltfHostile, InvalidComponentAndAccessorTypes) {
  int k = 0;
  for (const json& ct : {json(5130), json(5124), json(5127), json("5126"), json(-5126)}) {
    Glb g = m_base;
    g.json["accessors"][0]["componentType"] = ct;
    refused("ctype" + std::to_string(k++) + ".glb", g, "accessors[0]", "is not a glTF component type");
  }
  Glb g = m_base;
  g.json["accessors"][0]["type"] = "VEC5";
  refused("type.glb", g, "accessors[0]", "not a glTF accessor type");
  g = m_base;
  g.json["accessors"][0]["type"] = "VEC2";
  refused("pos_vec2.glb", g, "accessors[0]", "must be float VEC3");
  g = m_base;
  g.json["accessors"][2]["componentType"] = 5126;
  g.json["accessors"][2]["count"] = 18;  // keep the range valid: only the type is wrong
  refused("idx_float.glb", g, "accessors[2]", "unsigned byte, short or int");
  g = m_base;
  g.json["accessors"][1]["count"] = 4;
  refused("normal_count.glb", g, "meshes[0].primitives[0]", "NORMAL has 4 entries for 8 positions");
}

TEST_F(GltfHostile, SparseAccessorsAndRequiredExtensions) {
  Glb g = m_base;
  g.json["accessors"][0]["sparse"] = {{"count", 1},
                                      {"indices", {{"bufferView", 2}, {"componentType", 5123}}},
                                      {"values", {{"bufferView", 0}}}};
  refused("sparse.glb", g, "accessors[0]", "sparse accessors are not supported");
  g = m_base;
  g.json["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  refused("ext.glb", g, "extensionsRequired", "KHR_draco_mesh_compression");
}

TEST_F(GltfHostile, NodeCyclesSharedChildrenAndDepth) {
  Glb g = m_base;
  g.json["nodes"][0]["children"] = {0};
  refused("self.glb", g, "nodes[0]", "cycle");
  g = m_base;
  g.json["nodes"][0]["children"] = {1};
  g.json["nodes"].push_back({{"children", {0}}});
  refused("cycle2.glb", g, "nodes[0]", "cycle");
  // A cycle the scene never reaches is refused as well.
  g = m_base;
  g.json["nodes"].push_back({{"children", {2}}});
  g.json["nodes"].push_back({{"children", {1}}});
  refused("cycle_off.glb", g, "nodes[1]", "cycle");
  g = m_base;
  g.json["nodes"].push_back({{"children", {0}}});
  g.json["nodes"].push_back({{"children", {0}}});
  refused("two_parents.glb", g, "nodes[0]", "more than one parent");
  g = m_base;
  g.json["nodes"].push_back({{"children", {0}}});
  refused("root_child.glb", g, "scenes[0]", "is also a child");
  // A chain of 100 nodes, the mesh at the bottom: the walk stops at the depth limit.
  g = m_base;
  g.json["nodes"] = json::array();
  for (int i = 0; i < 100; ++i) g.json["nodes"].push_back({{"children", {i + 1}}});
  g.json["nodes"].push_back({{"mesh", 0}});
  refused("deep.glb", g, "nodes[64]", "deeper than 64");
}

TEST_F(GltfHostile, NonFiniteData) {
  Glb g = m_base;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(g.bin.data() + 12 * 3 + 4, &nan, 4);
  refused("nan.glb", g, "accessors[0]", "vertex 3 has a non-finite position");
  g = m_base;
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(g.bin.data(), &inf, 4);
  refused("inf.glb", g, "accessors[0]", "vertex 0 has a non-finite position");
  g = m_base;
  g.json["nodes"][0]["scale"] = {1e300, 1, 1};
  refused("overflow.glb", g, "nodes[0]", "overflows once transformed");
  g = m_base;
  g.json["nodes"][0]["matrix"] = json::array();
  for (int i = 0; i < 16; ++i) g.json["nodes"][0]["matrix"].push_back(i % 5 == 0 ? 1e300 : 0.0);
  g.json["nodes"].push_back({{"matrix", g.json["nodes"][0]["matrix"]}, {"children", {0}}});
  g.json["scenes"][0]["nodes"] = {1};
  refused("matrix.glb", g, "nodes[0]", "world transform is not finite");
  g = m_base;
  g.json["nodes"][0]["rotation"] = {0, 0, 0, 0};
  refused("rotation.glb", g, "nodes[0]", "not a valid quaternion");
  g = m_base;
  g.json["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  g.json["nodes"][0]["translation"] = {1, 2, 3};
  refused("matrix_trs.glb", g, "nodes[0]", "both a matrix and");
  // 1e400 is not a double: the JSON itself is refused.
  std::string text = as_gltf().dump();
  text.replace(text.find("\"nodes\":[{"), 10, "\"nodes\":[{\"translation\":[1e400,0,0],");
  refused_text("1e400.gltf", text, "JSON", "not valid JSON");
}

TEST_F(GltfHostile, MalformedJson) {
  Glb g = m_base;
  std::string nested(5000, '[');
  nested += std::string(5000, ']');
  std::string text = as_gltf().dump();
  text.replace(text.find("\"asset\":{"), 9, "\"asset\":{\"extras\":" + nested + ",");
  refused_text("deep.gltf", text, "JSON", "levels deep, over the limit of 64");
  refused_text("garbage.gltf", "{\"asset\": {\"version\": \"2.0\"", "JSON", "not valid JSON");
  refused_text("array.gltf", "[1, 2, 3]", "file", "neither a GLB");
  refused_text("noasset.gltf", "{}", "asset", "missing");
  refused_text("v1.gltf", "{\"asset\": {\"version\": \"1.0\"}}", "asset", "expected 2.x");
  refused_text("nodes_obj.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": {}}", "nodes", "not an array");
  refused_text("bad_utf8.gltf", "{\"asset\": {\"version\": \"2.0\", \"generator\": \"\xff\xfe\"}}", "JSON",
               "not valid JSON");
  // The JSON chunk of a GLB with garbage in it.
  auto b = m_bytes;
  b[20] = '#';
  refused("garbage.glb", b, "JSON", "not valid JSON");
}

TEST_F(GltfHostile, NotAPlainFile) {
  std::filesystem::create_directories(m_dir / "folder.glb");
  refused_file("folder.glb", "file", "not a regular file", {});
  refused_file("missing.glb", "file", "cannot open", {});
}

}  // namespace
}  // namespace bs
