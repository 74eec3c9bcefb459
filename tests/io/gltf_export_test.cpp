#include "io/gltf_export.hpp"

#include <signal.h>
#include <sys/resource.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "mesh/mesh_measure.hpp"
#include "io/gltf_import.hpp"
#include "io/gltf_animation_reader.hpp"
#include "io/gltf_test_util.hpp"

namespace bs {
namespace {

using gltf_test::ScratchDir;
using nlohmann::json;

json file_json(const std::filesystem::path& p) { return gltf_test::unpack(gltf_test::read_bytes(p)).json; }

bool only_file_in(const std::filesystem::path& dir, const std::string& name) {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++n;
    if (e.path().filename() != name) return false;
  }
  return n == 1;
}

TEST(GltfExport, CubeRoundTripKeepsCountsAndScaledPositions) {
  ScratchDir dir("cube");
  const TriMesh cube = gltf_test::cube(-3.0f, 5.0f);
  ExportScene scene;
  scene.unit_to_metres = 1e-6;
  scene.meshes.push_back({"cube", &cube, {0.5f, 0.6f, 0.7f, 1.0f}, false});
  ASSERT_TRUE(export_glb(dir / "cube.glb", scene));

  auto asset = import_gltf(dir / "cube.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  ASSERT_EQ(asset->meshes.size(), 1u);
  const TriMesh& m = asset->meshes[0].mesh;
  EXPECT_EQ(m.vertex_count(), cube.vertex_count());
  EXPECT_EQ(m.triangle_count(), cube.triangle_count());
  EXPECT_EQ(m.indices, cube.indices);
  ASSERT_TRUE(asset->scene_unit_to_metres.has_value());
  EXPECT_DOUBLE_EQ(*asset->scene_unit_to_metres, 1e-6);
  EXPECT_EQ(asset->generator.rfind("Bio-Sketch ", 0), 0u) << asset->generator;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const glm::vec3 back = m.positions[v] / static_cast<float>(*asset->scene_unit_to_metres);
    EXPECT_NEAR(back.x, cube.positions[v].x, 1e-5f);
    EXPECT_NEAR(back.y, cube.positions[v].y, 1e-5f);
    EXPECT_NEAR(back.z, cube.positions[v].z, 1e-5f);
  }
  // Positions in the file are metres, with the bounds the spec requires.
  const json j = file_json(dir / "cube.glb");
  const json& pos = j["accessors"][j["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  EXPECT_NEAR(pos["min"][0].get<double>(), -3e-6, 1e-12);
  EXPECT_NEAR(pos["max"][2].get<double>(), 5e-6, 1e-12);
  EXPECT_DOUBLE_EQ(j["asset"]["extras"]["biosketch"]["scene_unit_to_metres"].get<double>(), 1e-6);
  EXPECT_EQ(j["asset"]["extras"]["biosketch"]["positions"], "metres");
  // Closed and outward both before and after.
  EXPECT_GT(mesh_signed_volume(m), 0.0);
  EXPECT_NEAR(mesh_signed_volume(m) / std::pow(1e-6, 3), mesh_signed_volume(cube), 1e-3);
}

TEST(GltfExport, RecomputedNormalsAreUnitAndOutward) {
  ScratchDir dir("normals");
  TriMesh cube = gltf_test::cube();
  cube.normals.assign(cube.vertex_count(), glm::vec3(0.0f));  // all zero: must be recomputed
  cube.normals[7] = {0.0f, 0.0f, 5.0f};                       // given: must be normalised
  ExportScene scene;
  scene.meshes.push_back({"cube", &cube, {1, 1, 1, 1}, false});
  ASSERT_TRUE(export_glb(dir / "n.glb", scene));
  auto asset = import_gltf(dir / "n.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  const TriMesh& m = asset->meshes[0].mesh;
  ASSERT_EQ(m.normals.size(), m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_NEAR(glm::length(m.normals[v]), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(m.normals[v], m.positions[v]), 0.0f) << "vertex " << v;  // cube centred at 0
  }
  EXPECT_NEAR(m.normals[7].z, 1.0f, 1e-6f);
}

TEST(GltfExport, SphereKeepsNormalsAndUsesShortIndices) {
  ScratchDir dir("sphere");
  const TriMesh s = gltf_test::sphere(10.0f, 12, 20);
  ExportScene scene;
  scene.unit_to_metres = 1e-3;
  scene.meshes.push_back({"sphere", &s, {0.2f, 0.3f, 0.4f, 1.0f}, false});
  ASSERT_TRUE(export_glb(dir / "s.glb", scene));
  auto asset = import_gltf(dir / "s.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  const TriMesh& m = asset->meshes[0].mesh;
  ASSERT_EQ(m.vertex_count(), s.vertex_count());
  ASSERT_EQ(m.normals.size(), s.normals.size());
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_NEAR(glm::distance(m.normals[v], s.normals[v]), 0.0f, 1e-5f);
    EXPECT_NEAR(glm::distance(m.positions[v] * 1000.0f, s.positions[v]), 0.0f, 1e-4f);
  }
  EXPECT_GT(mesh_signed_volume(s), 0.0);
  const json j = file_json(dir / "s.glb");
  EXPECT_EQ(j["accessors"][j["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"], 5123);
  EXPECT_EQ(j["materials"][0]["pbrMetallicRoughness"]["metallicFactor"], 0.0);
  EXPECT_FALSE(j["materials"][0].contains("alphaMode"));  // OPAQUE is the default
}

TEST(GltfExport, LargeMeshUsesIntIndices) {
  ScratchDir dir("large");
  const TriMesh s = gltf_test::sphere(1.0f, 260, 260);
  ASSERT_GE(s.vertex_count(), 65535u);
  ExportScene scene;
  scene.meshes.push_back({"big", &s, {1, 1, 1, 1}, false});
  ASSERT_TRUE(export_glb(dir / "b.glb", scene));
  const json j = file_json(dir / "b.glb");
  EXPECT_EQ(j["accessors"][j["meshes"][0]["primitives"][0]["indices"].get<int>()]["componentType"], 5125);
  auto asset = import_gltf(dir / "b.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  EXPECT_EQ(asset->meshes[0].mesh.indices, s.indices);
}

TEST(GltfExport, InstancedNodesShareOneMeshAndRoundTripTransforms) {
  ScratchDir dir("inst");
  const TriMesh cell = gltf_test::cube(-1.0f, 1.0f);
  ExportScene scene;
  scene.unit_to_metres = 1e-6;
  scene.meshes.push_back({"cell", &cell, {1, 0, 0, 1}, false});
  const glm::quat r = glm::angleAxis(0.9f, glm::normalize(glm::vec3(1, 2, 3)));
  scene.nodes = {
      {"a", ExportGeometry::mesh, 0, {10, 0, 0}, glm::quat(1, 0, 0, 0), glm::vec3(1)},
      {"b", ExportGeometry::mesh, 0, {0, 20, 0}, r, glm::vec3(2, 1, 0.5f)},
      {"c", ExportGeometry::mesh, 0, {0, 0, -30}, glm::quat(1, 0, 0, 0), glm::vec3(-1, 1, 1)},  // mirrored
  };
  ASSERT_TRUE(export_glb(dir / "i.glb", scene));
  const json j = file_json(dir / "i.glb");
  EXPECT_EQ(j["meshes"].size(), 1u);
  EXPECT_EQ(j["nodes"].size(), 3u);
  EXPECT_EQ(j["accessors"].size(), 3u);  // positions, normals, indices: once
  for (const json& n : j["nodes"]) EXPECT_EQ(n["mesh"], 0);

  auto asset = import_gltf(dir / "i.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  ASSERT_EQ(asset->meshes.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const ExportNode& n = scene.nodes[k];
    const glm::mat4 world = glm::translate(glm::mat4(1.0f), n.translation) * glm::mat4_cast(n.rotation) *
                            glm::scale(glm::mat4(1.0f), n.scale);
    const TriMesh& m = asset->meshes[k].mesh;
    ASSERT_EQ(m.vertex_count(), cell.vertex_count());
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const glm::vec3 want = glm::vec3(world * glm::vec4(cell.positions[v], 1.0f));
      EXPECT_NEAR(glm::distance(m.positions[v] * 1e6f, want), 0.0f, 1e-3f) << "node " << k << " vertex " << v;
    }
    // Outward stays outward, even under the mirror (the importer flips those triangles).
    EXPECT_GT(mesh_signed_volume(m), 0.0) << "node " << k;
    EXPECT_EQ(asset->meshes[k].name, n.name + "/cell");
  }
}

TEST(GltfExport, TranslucentColourGivesBlendAndMaterialsAreShared) {
  ScratchDir dir("alpha");
  const TriMesh a = gltf_test::cube();
  const TriMesh b = gltf_test::cube(2.0f, 3.0f);
  ExportScene scene;
  scene.meshes.push_back({"membrane", &a, {0.8f, 0.2f, 0.1f, 0.35f}, true});
  scene.meshes.push_back({"other", &b, {0.8f, 0.2f, 0.1f, 0.35f}, true});
  scene.meshes.push_back({"solid", &b, {0.1f, 0.2f, 0.3f, 1.0f}, false});
  ASSERT_TRUE(export_glb(dir / "a.glb", scene));
  const json j = file_json(dir / "a.glb");
  ASSERT_EQ(j["materials"].size(), 2u);
  EXPECT_EQ(j["materials"][0]["alphaMode"], "BLEND");
  EXPECT_EQ(j["materials"][0]["doubleSided"], true);
  EXPECT_NEAR(j["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][3].get<double>(), 0.35, 1e-6);
  EXPECT_EQ(j["meshes"][0]["primitives"][0]["material"], j["meshes"][1]["primitives"][0]["material"]);

  auto asset = import_gltf(dir / "a.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  ASSERT_EQ(asset->meshes.size(), 3u);
  EXPECT_TRUE(asset->meshes[0].blend);
  EXPECT_TRUE(asset->meshes[0].double_sided);
  EXPECT_NEAR(asset->meshes[0].base_color.a, 0.35f, 1e-6f);
  EXPECT_FALSE(asset->meshes[2].blend);
  EXPECT_NEAR(asset->meshes[2].base_color.b, 0.3f, 1e-6f);
}

TEST(GltfExport, LinesAndPointsAreWrittenAndSkippedOnImport) {
  ScratchDir dir("lines");
  const TriMesh cube = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"cube", &cube, {1, 1, 1, 1}, false});
  scene.lines.push_back({"flow", {{0, 0, 0}, {1, 0, 0}, {2, 1, 0}}, {0, 1, 1, 2}, {0, 0, 0, 1}});
  scene.points.push_back({"germs", {{0, 0, 0}, {0, 1, 0}}, {0, 1, 0, 1}});
  ASSERT_TRUE(export_glb(dir / "l.glb", scene));
  const json j = file_json(dir / "l.glb");
  ASSERT_EQ(j["meshes"].size(), 3u);
  EXPECT_EQ(j["meshes"][1]["primitives"][0]["mode"], 1);
  EXPECT_EQ(j["meshes"][2]["primitives"][0]["mode"], 0);
  EXPECT_FALSE(j["meshes"][1]["primitives"][0]["attributes"].contains("NORMAL"));
  auto asset = import_gltf(dir / "l.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  EXPECT_EQ(asset->meshes.size(), 1u);
  EXPECT_EQ(asset->warnings.size(), 2u);
}

TEST(GltfExport, BufferViewsAreAlignedAndTargeted) {
  ScratchDir dir("align");
  ExportScene scene;
  // Odd counts of 2-byte indices force padding between views.
  scene.lines.push_back({"l", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1, 1, 2, 0, 2}, {0, 0, 0, 1}});
  scene.lines.push_back({"m", {{0, 0, 0}, {1, 1, 0}}, {0, 1}, {0, 0, 0, 1}});
  ASSERT_TRUE(export_glb(dir / "v.glb", scene));
  const json j = file_json(dir / "v.glb");
  for (const json& v : j["bufferViews"]) {
    EXPECT_EQ(v.value("byteOffset", 0) % 4, 0);
    EXPECT_TRUE(v["target"] == 34962 || v["target"] == 34963);
  }
  EXPECT_EQ(j["buffers"][0]["byteLength"].get<int>() % 4, 0);
}

TEST(GltfExport, NonFinitePositionIsRefusedNamingMeshAndVertex) {
  ScratchDir dir("nan");
  TriMesh bad = gltf_test::cube();
  bad.positions[5].y = std::numeric_limits<float>::quiet_NaN();
  const TriMesh good = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"fine", &good, {1, 1, 1, 1}, false});
  scene.meshes.push_back({"vessel", &bad, {1, 1, 1, 1}, false});
  auto r = export_glb(dir / "x.glb", scene);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("'vessel'"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("meshes[1]"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("vertex 5"), std::string::npos) << r.error();
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));  // nothing written, no temp file left

  bad.positions[5].y = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
  // Finite in scene units but not once scaled to metres.
  bad.positions[5].y = 3e38f;
  scene.unit_to_metres = 10.0;
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
}

TEST(GltfExport, FailedExportLeavesPreviousFileIntact) {
  ScratchDir dir("atomic");
  const TriMesh good = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"cube", &good, {1, 1, 1, 1}, false});
  ASSERT_TRUE(export_glb(dir / "keep.glb", scene));
  const auto before = gltf_test::read_bytes(dir / "keep.glb");
  TriMesh bad = good;
  bad.positions[0].x = std::numeric_limits<float>::quiet_NaN();
  scene.meshes[0].mesh = &bad;
  EXPECT_FALSE(export_glb(dir / "keep.glb", scene));
  EXPECT_EQ(gltf_test::read_bytes(dir / "keep.glb"), before);
  EXPECT_TRUE(only_file_in(dir.path(), "keep.glb"));
  // Overwrite with a good one: replaced, still one file.
  scene.meshes[0].mesh = &good;
  scene.meshes[0].color = {0, 1, 0, 1};
  ASSERT_TRUE(export_glb(dir / "keep.glb", scene));
  EXPECT_NE(gltf_test::read_bytes(dir / "keep.glb"), before);
  EXPECT_TRUE(only_file_in(dir.path(), "keep.glb"));
  // A folder that does not exist: a clear error, no crash.
  auto r = export_glb(dir / "missing" / "x.glb", scene);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("temporary file"), std::string::npos) << r.error();
}

// The export writes through core/atomic_file.hpp: a write that fails half way (a file-size
// limit, as a full disk would) leaves the previous export whole and no temporary file;
// a place where no file can be made is refused with the path.
TEST(GltfExport, AFailedWriteLeavesThePreviousExport) {
  ScratchDir dir("atomic_write");
  const TriMesh good = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"cube", &good, {1, 1, 1, 1}, false});
  const auto out = dir / "keep.glb";
  ASSERT_TRUE(export_glb(out, scene));
  const auto before = gltf_test::read_bytes(out);
  const TriMesh big = gltf_test::sphere(1.0f, 32, 64);
  scene.meshes[0].mesh = &big;
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = before.size() + 512;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto r = export_glb(out, scene);
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().rfind("cannot write " + out.string() + ": ", 0), 0u) << r.error();
  EXPECT_EQ(gltf_test::read_bytes(out), before);
  EXPECT_TRUE(only_file_in(dir.path(), "keep.glb"));

  const auto under_file = dir / "keep.glb" / "x.glb";
  const auto n = export_glb(under_file, scene);
  ASSERT_FALSE(n);
  EXPECT_NE(n.error().find(under_file.string()), std::string::npos) << n.error();
  EXPECT_NE(n.error().find("Not a directory"), std::string::npos) << n.error();
}

TEST(GltfExport, BadIndicesAndReferencesAreRefused) {
  ScratchDir dir("refs");
  TriMesh m = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"m", &m, {1, 1, 1, 1}, false});

  m.indices[7] = 8;  // one past the last vertex
  auto r = export_glb(dir / "x.glb", scene);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("index 7 is 8"), std::string::npos) << r.error();

  m = gltf_test::cube();
  m.indices.pop_back();
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));

  m = gltf_test::cube();
  m.normals.assign(3, glm::vec3(0, 0, 1));  // neither empty nor one per vertex
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));

  m = gltf_test::cube();
  scene.nodes = {{"n", ExportGeometry::mesh, 4, {0, 0, 0}, glm::quat(1, 0, 0, 0), glm::vec3(1)}};
  r = export_glb(dir / "x.glb", scene);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("meshes[4]"), std::string::npos) << r.error();

  scene.nodes = {{"n", ExportGeometry::mesh, 0, {0, 0, 0}, glm::quat(0, 0, 0, 0), glm::vec3(1)}};
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
  scene.nodes = {{"n", ExportGeometry::mesh, 0, {0, std::nanf(""), 0}, glm::quat(1, 0, 0, 0), glm::vec3(1)}};
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
  scene.nodes.clear();

  scene.meshes[0].color.g = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
  scene.meshes[0].color.g = 1.0f;
  scene.meshes[0].mesh = nullptr;
  EXPECT_FALSE(export_glb(dir / "x.glb", scene));
  scene.meshes[0].mesh = &m;
  for (double unit : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    scene.unit_to_metres = unit;
    EXPECT_FALSE(export_glb(dir / "x.glb", scene)) << unit;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(GltfExport, EmptyGeometryIsLeftOutWithItsNodes) {
  ScratchDir dir("empty");
  const TriMesh empty;
  const TriMesh cube = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"empty", &empty, {1, 1, 1, 1}, false});
  scene.meshes.push_back({"cube", &cube, {1, 1, 1, 1}, false});
  scene.lines.push_back({"no segments", {{0, 0, 0}}, {}, {0, 0, 0, 1}});
  ASSERT_TRUE(export_glb(dir / "e.glb", scene));
  const json j = file_json(dir / "e.glb");
  EXPECT_EQ(j["meshes"].size(), 1u);
  EXPECT_EQ(j["nodes"].size(), 1u);
  EXPECT_EQ(j["nodes"][0]["name"], "cube");
  // Nothing at all: still a valid, empty file.
  ExportScene none;
  ASSERT_TRUE(export_glb(dir / "none.glb", none));
  auto asset = import_gltf(dir / "none.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  EXPECT_TRUE(asset->meshes.empty());
}

TEST(GltfExport, UnreferencedGeometryIsCheckedButNotWritten) {
  ScratchDir dir("unref");
  const TriMesh a = gltf_test::cube();
  TriMesh b = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"a", &a, {1, 1, 1, 1}, false});
  scene.meshes.push_back({"b", &b, {0, 0, 1, 1}, false});
  scene.nodes = {{"only a", ExportGeometry::mesh, 0, {0, 0, 0}, glm::quat(1, 0, 0, 0), glm::vec3(1)}};
  ASSERT_TRUE(export_glb(dir / "u.glb", scene));
  const json j = file_json(dir / "u.glb");
  EXPECT_EQ(j["meshes"].size(), 1u);
  EXPECT_EQ(j["materials"].size(), 1u);
  b.positions[0].x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(export_glb(dir / "u.glb", scene));
}

// A pivot node (no geometry) with the cube under it, and one channel of each kind.
ExportScene animated_cube(const TriMesh& cube) {
  ExportScene scene;
  scene.meshes.push_back({"cube", &cube, {1, 1, 1, 1}, false});
  ExportNode pivot;
  pivot.name = "pivot";
  pivot.kind = ExportGeometry::none;
  pivot.translation = {10, 0, 0};
  ExportNode child;
  child.name = "cube mesh";
  child.translation = {-10, 0, 0};
  child.parent = 0;
  scene.nodes = {pivot, child};
  ExportAnimation a;
  a.name = "story";
  a.channels.push_back({0, ExportPath::translation, {0.0f, 0.5f, 1.0f}, {{10, 0, 0}, {20, 0, 0}, {20, 5, 0}}, {}});
  a.channels.push_back({0, ExportPath::rotation, {0.0f, 1.0f}, {}, {glm::quat(2, 0, 0, 0), glm::angleAxis(1.0f, glm::vec3(0, 0, 1))}});
  a.channels.push_back({1, ExportPath::scale, {0.0f, 0.5f, 1.0f}, {glm::vec3(1), glm::vec3(0), glm::vec3(1)}, {}});
  scene.animations.push_back(a);
  return scene;
}

TEST(GltfExport, NodeHierarchyAndAnimationsAreWritten) {
  ScratchDir dir("anim");
  const TriMesh cube = gltf_test::cube();
  ASSERT_TRUE(export_glb(dir / "a.glb", animated_cube(cube)));
  const json j = file_json(dir / "a.glb");
  ASSERT_EQ(j["nodes"].size(), 2u);
  EXPECT_FALSE(j["nodes"][0].contains("mesh"));
  EXPECT_EQ(j["nodes"][0]["children"], json::array({1}));
  EXPECT_EQ(j["scenes"][0]["nodes"], json::array({0}));
  ASSERT_EQ(j["animations"].size(), 1u);
  const json& a = j["animations"][0];
  EXPECT_EQ(a["name"], "story");
  ASSERT_EQ(a["channels"].size(), 3u);
  EXPECT_EQ(a["channels"][0]["target"], json({{"node", 0}, {"path", "translation"}}));
  EXPECT_EQ(a["channels"][2]["target"], json({{"node", 1}, {"path", "scale"}}));
  for (const json& sampler : a["samplers"]) {
    EXPECT_EQ(sampler.value("interpolation", "LINEAR"), "LINEAR");
    const json& in = j["accessors"][sampler["input"].get<int>()];
    EXPECT_EQ(in["type"], "SCALAR");
    EXPECT_DOUBLE_EQ(in["min"][0].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(in["max"][0].get<double>(), 1.0);
    // Animation data is no vertex buffer.
    EXPECT_FALSE(j["bufferViews"][in["bufferView"].get<int>()].contains("target"));
    EXPECT_FALSE(j["bufferViews"][j["accessors"][sampler["output"].get<int>()]["bufferView"].get<int>()].contains("target"));
  }
  // The translation and the scale have the same times: stored once.
  EXPECT_EQ(a["samplers"][0]["input"], a["samplers"][2]["input"]);
  EXPECT_NE(a["samplers"][0]["input"], a["samplers"][1]["input"]);
  // Values: translations in metres, rotations normalised (x, y, z, w).
  gltf_test::AnimationReader r(gltf_test::unpack(gltf_test::read_bytes(dir / "a.glb")));
  EXPECT_NEAR(r.translation(0, 0.75).x, 20e-6, 1e-12);
  EXPECT_NEAR(r.translation(0, 0.75).y, 2.5e-6, 1e-12);
  EXPECT_NEAR(r.rotation(0, 0.0).w, 1.0, 1e-7);
  EXPECT_NEAR(r.scale(1, 0.25).x, 0.5, 1e-7);
  // Static placements compose through the hierarchy: an importer that ignores the
  // animation sees the cube where it was made.
  auto asset = import_gltf(dir / "a.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  ASSERT_EQ(asset->meshes.size(), 1u);
  for (std::size_t v = 0; v < cube.positions.size(); ++v)
    EXPECT_NEAR(glm::length(asset->meshes[0].mesh.positions[v] - cube.positions[v] * 1e-6f), 0.0f, 1e-11f);
}

TEST(GltfExport, AnimationMistakesAreRefusedWithTheChannelNamed) {
  ScratchDir dir("anim_bad");
  const TriMesh cube = gltf_test::cube();
  struct Case {
    const char* what;
    std::function<void(ExportScene&)> spoil;
    const char* message;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<Case> cases = {
      {"parent after", [](ExportScene& s) { s.nodes[0].parent = 1; }, "is not an earlier node"},
      {"own parent", [](ExportScene& s) { s.nodes[1].parent = 1; }, "is not an earlier node"},
      {"times back", [](ExportScene& s) { s.animations[0].channels[0].times = {0.0f, 0.7f, 0.7f}; }, "strictly increase"},
      {"negative time", [](ExportScene& s) { s.animations[0].channels[0].times[0] = -0.1f; }, "finite time >= 0"},
      {"nan time", [nan](ExportScene& s) { s.animations[0].channels[1].times[1] = nan; }, "finite time >= 0"},
      {"count", [](ExportScene& s) { s.animations[0].channels[0].vectors.pop_back(); }, "2 values for 3 keys"},
      {"no keys", [](ExportScene& s) { s.animations[0].channels[2] = {1, ExportPath::scale, {}, {}, {}}; }, "no keys"},
      {"zero quaternion", [](ExportScene& s) { s.animations[0].channels[1].rotations[1] = glm::quat(0, 0, 0, 0); },
       "not a valid quaternion"},
      {"nan value", [nan](ExportScene& s) { s.animations[0].channels[2].vectors[1].y = nan; }, "non-finite value"},
      {"overflow", [](ExportScene& s) { s.animations[0].channels[0].vectors[1].x = 3e38f; s.unit_to_metres = 1e10; },
       "non-finite value"},
      {"no node", [](ExportScene& s) { s.animations[0].channels[2].node = 7; }, "drives node 7, which does not exist"},
      {"twice", [](ExportScene& s) { s.animations[0].channels[2].node = 0; s.animations[0].channels[2].path = ExportPath::translation; },
       "already driven by channel 0"},
  };
  for (const Case& c : cases) {
    ExportScene scene = animated_cube(cube);
    c.spoil(scene);
    const auto r = export_glb(dir / "x.glb", scene);
    ASSERT_FALSE(r) << c.what;
    EXPECT_NE(r.error().find(c.message), std::string::npos) << c.what << ": " << r.error();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(GltfExport, ChannelsOfNodesLeftOutAreLeftOutToo) {
  ScratchDir dir("anim_empty");
  const TriMesh empty;
  // The cube is empty: its node goes, and so do the scale channel on it; the pivot and its
  // channels stay.
  ExportScene scene = animated_cube(empty);
  ASSERT_TRUE(export_glb(dir / "a.glb", scene));
  json j = file_json(dir / "a.glb");
  ASSERT_EQ(j["nodes"].size(), 1u);
  EXPECT_EQ(j["animations"][0]["channels"].size(), 2u);
  // A geometry node with a child: the child goes with it; an animation with no channel
  // left is not written.
  scene.nodes = {{"empty", ExportGeometry::mesh, 0}, {"under it", ExportGeometry::none, 0}};
  scene.nodes[1].parent = 0;
  scene.animations[0].channels = {{1, ExportPath::translation, {0.0f, 1.0f}, {{0, 0, 0}, {1, 0, 0}}, {}}};
  ASSERT_TRUE(export_glb(dir / "b.glb", scene));
  j = file_json(dir / "b.glb");
  EXPECT_FALSE(j.contains("nodes") && !j["nodes"].empty());
  EXPECT_FALSE(j.contains("animations"));
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

TEST(GltfExport, InvalidUtf8NamesAreRepairedNotFatal) {
  gltf_test::ScratchDir dir("utf8");
  const TriMesh cube = gltf_test::cube();
  ExportScene scene;
  scene.meshes.push_back({"z\xc3\xa9ll\xff\xc0\xaf", &cube, {1, 1, 1, 1}, false});  // é kept; bad bytes, overlong '/'
  auto r = export_glb(dir / "u.glb", scene);
  ASSERT_TRUE(r) << r.error();
  auto asset = import_gltf(dir / "u.glb");
  ASSERT_TRUE(asset) << asset.error().message();
  const std::string repaired = std::string("z\xc3\xa9ll") + "?" + "?" + "?";
  EXPECT_EQ(asset->meshes[0].name, repaired + "/" + repaired);
}

}  // namespace
}  // namespace bs
