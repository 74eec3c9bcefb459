// Sketch-based modelling end to end, the way it is checked from outside: traces written
// here (not in the repo) are replayed headless by the app, exported to glTF, and the
// meshes read back from the file are measured.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>

#include "model/camera.hpp"
#include "io/gltf_import.hpp"
#include "util/mesh_checks.hpp"
#include "replay_util.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;

// Replays the trace and returns the exported meshes, in scene units (micrometres).
std::vector<ImportedMesh> replay_and_export(const std::string& name, const TraceWriter& w) {
  const fs::path glb = replay_to_glb("modelling", name, w);
  auto asset = import_gltf(glb);
  EXPECT_TRUE(asset) << (asset ? "" : asset.error().message());
  if (!asset) return {};
  for (auto& m : asset->meshes)
    for (auto& p : m.mesh.positions) p *= 1e6f;  // metres -> micrometres
  return asset->meshes;
}

// The brush at full pressure paints discs of 0.03 view heights; at the default camera
// one view height is this many scene units in the plane through the target.
float brush_radius_world() {
  Camera cam;
  cam.aspect = 1.6f;
  return 0.03f * cam.world_per_view_height(cam.distance);
}

glm::vec3 centroid(const TriMesh& m) {
  glm::dvec3 c(0);
  for (const auto& p : m.positions) c += glm::dvec3(p);
  return glm::vec3(c / double(m.positions.size()));
}

TEST(Modelling, ADabGivesASphereOfTheBrushRadius) {
  TraceWriter w;
  w.action("tool.brush");
  w.stroke({{0.5f, 0.5f}, {0.5f, 0.5f}});
  w.pause(1.0);
  const auto meshes = replay_and_export("dab", w);
  ASSERT_EQ(meshes.size(), 1u);
  const TriMesh& m = meshes[0].mesh;
  EXPECT_TRUE(test::closed_manifold(m));
  EXPECT_EQ(test::genus(m), 0);
  const glm::vec3 c = centroid(m);
  const float r = brush_radius_world();
  double sum = 0, worst = 0;
  for (const auto& p : m.positions) {
    const double d = glm::length(p - c);
    sum += d;
    worst = std::max(worst, std::abs(d - r) / r);
  }
  EXPECT_NEAR(sum / m.positions.size(), r, 0.03 * r);
  EXPECT_LT(worst, 0.08);
}

TEST(Modelling, ABandGivesATubeOfHalfItsWidth) {
  TraceWriter w;
  w.action("tool.brush");
  w.stroke(line({0.25f, 0.5f}, {0.75f, 0.5f}, 90));
  w.pause(1.0);
  const auto meshes = replay_and_export("band", w);
  ASSERT_EQ(meshes.size(), 1u);
  const TriMesh& m = meshes[0].mesh;
  EXPECT_TRUE(test::closed_manifold(m));
  const glm::vec3 c = centroid(m);
  const float r = brush_radius_world();
  // Away from the ends (the middle half of the length), distance from the axis.
  float xmin = 1e9f, xmax = -1e9f;
  for (const auto& p : m.positions) xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
  double sum = 0;
  int n = 0;
  for (const auto& p : m.positions) {
    if (std::abs(p.x - c.x) > 0.25f * (xmax - xmin)) continue;
    sum += std::hypot(p.y - c.y, p.z - c.z);
    ++n;
  }
  ASSERT_GT(n, 50);
  EXPECT_NEAR(sum / n, r, 0.03 * r);
}

TEST(Modelling, AYGivesOneWatertightComponent) {
  TraceWriter w;
  w.action("tool.brush");
  w.stroke(line({0.3f, 0.7f}, {0.5f, 0.5f}));
  w.stroke(line({0.5f, 0.5f}, {0.7f, 0.7f}));
  w.stroke(line({0.5f, 0.5f}, {0.5f, 0.2f}));
  w.pause(1.0);
  const auto meshes = replay_and_export("y", w);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_TRUE(test::closed_manifold(meshes[0].mesh));
  EXPECT_EQ(test::component_count(meshes[0].mesh), 1u);
  EXPECT_EQ(test::genus(meshes[0].mesh), 0);
}

TEST(Modelling, ARegionPaintedFromASideViewBlendsIntoTheShape) {
  TraceWriter w;
  w.action("tool.brush");
  w.stroke(line({0.3f, 0.5f}, {0.7f, 0.5f}));
  w.pause(1.0);
  w.action("camera.orbit", "0.5 0");  // a quarter turn
  w.stroke(line({0.48f, 0.5f}, {0.75f, 0.5f}));  // starts over the tube, seen end-on
  w.pause(1.0);
  const auto meshes = replay_and_export("two_views", w);
  ASSERT_EQ(meshes.size(), 1u) << "the second region should extend the first shape";
  const TriMesh& m = meshes[0].mesh;
  EXPECT_TRUE(test::closed_manifold(m));
  EXPECT_EQ(test::component_count(m), 1u);
  // It grew out of the first view's plane.
  float zmin = 1e9f, zmax = -1e9f;
  for (const auto& p : m.positions) zmin = std::min(zmin, p.z), zmax = std::max(zmax, p.z);
  EXPECT_GT(zmax - zmin, 4.0f * brush_radius_world());
}

TEST(Modelling, ARingGivesGenusOne) {
  TraceWriter w;
  w.action("tool.brush");
  std::vector<glm::vec2> ring;
  for (int i = 0; i <= 96; ++i) {
    const float a = 6.2832f * float(i) / 96.0f * 1.04f;
    ring.push_back({0.5f + 0.15f * std::cos(a) / 1.6f, 0.5f + 0.15f * std::sin(a)});
  }
  w.stroke(ring);
  w.pause(1.0);
  const auto meshes = replay_and_export("ring", w);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_TRUE(test::closed_manifold(meshes[0].mesh));
  EXPECT_EQ(test::genus(meshes[0].mesh), 1);
}

TEST(Modelling, CellsPaintedOverAVesselAreNewShapesInsideIt) {
  TraceWriter w;
  w.action("tool.brush");
  w.action("shape.category", "vessel");
  for (float y : {0.46f, 0.5f, 0.54f}) w.stroke(line({0.2f, y}, {0.8f, y}));
  w.pause(1.0);
  w.action("shape.category", "red_cell");
  w.stroke({{0.5f, 0.5f}, {0.5f, 0.5f}}, 0.4f);
  w.pause(1.0);
  const auto meshes = replay_and_export("cell_in_vessel", w);
  ASSERT_EQ(meshes.size(), 2u);
  const TriMesh& vessel = meshes[0].mesh;
  const TriMesh& cell = meshes[1].mesh;
  EXPECT_TRUE(test::closed_manifold(cell));
  // Every cell vertex lies within the vessel's bounds: it is nested, not on the surface.
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const auto& p : vessel.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (const auto& p : cell.positions) {
    ASSERT_TRUE(glm::all(glm::greaterThan(p, lo)) && glm::all(glm::lessThan(p, hi)));
  }
}

TEST(Modelling, DegenerateInputNeverCrashes) {
  TraceWriter w;
  w.action("tool.brush");
  w.stroke({{0.0f, 0.0f}, {0.0f, 0.0f}});              // a dab in the corner
  w.stroke(line({0.9f, 0.5f}, {1.0f, 0.5f}, 20));      // a stroke leaving the screen
  w.stroke({{0.4f, 0.4f}, {0.4001f, 0.4f}}, 0.0f);     // a sliver at zero pressure
  w.pause(1.0);
  w.action("shape.commit");
  w.action("edit.undo");
  w.action("edit.redo");
  w.pause(0.2);
  const auto meshes = replay_and_export("degenerate", w);
  for (const auto& m : meshes) EXPECT_TRUE(test::closed_manifold(m.mesh)) << m.name;
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

TEST(Modelling, ImportsABundledAssetAsAShape) {
  TraceWriter w;
  w.action("shape.category", "bacterium");
  w.action("shape.import", "bacterium.glb");
  w.pause(0.2);
  const auto meshes = replay_and_export("import", w);
  ASSERT_EQ(meshes.size(), 1u);
  EXPECT_TRUE(test::closed_manifold(meshes[0].mesh));
  EXPECT_NE(meshes[0].name.find("bacterium"), std::string::npos) << meshes[0].name;
}

TEST(Modelling, AHostileAssetIsRefusedAndChangesNothing) {
  const fs::path dir = fs::path(BIOSKETCH_REPLAY_OUT) / "modelling";
  fs::create_directories(dir);
  const fs::path bad = dir / "hostile.glb";
  {
    // A GLB header whose JSON chunk claims far more bytes than the file has.
    std::ofstream f(bad, std::ios::binary);
    const std::uint32_t header[5] = {0x46546C67u, 2u, 40u, 0x7fffffffu, 0x4E4F534Au};
    f.write(reinterpret_cast<const char*>(header), sizeof header);
    f << "{\"asset\":{\"version\":\"2.0\"}}";
  }
  TraceWriter w;
  w.action("tool.brush");
  w.stroke({{0.5f, 0.5f}, {0.5f, 0.5f}});
  w.pause(1.0);
  w.action("shape.import", bad.string());
  w.pause(0.2);
  const auto meshes = replay_and_export("hostile_import", w);
  EXPECT_EQ(meshes.size(), 1u) << "only the painted shape: the refused file added nothing";
}

}  // namespace
}  // namespace bs
