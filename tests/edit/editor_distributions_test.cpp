// The Editor's distribution tools end to end in the core: the texture tool (exemplar frame,
// strokes, synthesis, dolly zoom) and the fill tool (container pick, sub-shapes painted
// inside, fill.run), driven by pen events and actions as a trace would.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "implicit/scalis_kernel.hpp"
#include "edit/editor.hpp"
#include "edit/tools/fill_tool.hpp"
#include "edit/tools/texture_tool.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"

namespace bs {
namespace {

PointerEvent pen(PointerPhase phase, glm::vec2 pos, float p = 0.6f, int id = 0) {
  PointerEvent e;
  e.id = id;
  e.source = PointerSource::pen;
  e.phase = phase;
  e.pos = pos;
  e.pressure = p;
  return e;
}

void stroke(Editor& ed, glm::vec2 a, glm::vec2 b, int n = 12, float p = 0.6f) {
  for (int i = 0; i < n; ++i) {
    const float t = float(i) / float(n - 1);
    const auto phase = i == 0 ? PointerPhase::down : i == n - 1 ? PointerPhase::up : PointerPhase::move;
    ed.apply(pen(phase, a + t * (b - a), p));
  }
}

bool act(Editor& ed, const char* name, const char* value = "") { return ed.apply(ActionEvent{name, value, 0}); }

void run_steps(Editor& ed, double& now, double seconds) {
  for (int i = 0; i < int(std::lround(seconds * 60)); ++i) {
    ed.step(now, 1.0 / 60);
    now += 1.0 / 60;
  }
}

// Seven fibres across the frame (the frame spans x in [0.344, 0.656] of a 1.6 view).
void sketch_fibres(Editor& ed) {
  for (int i = 0; i < 7; ++i) {
    const float y = 0.3f + 0.065f * float(i);
    stroke(ed, {0.36f, y}, {0.63f, y + 0.05f});
  }
}

TEST(TextureTool, StrokesInTheFrameBecomeTheExemplar) {
  Editor ed;
  ASSERT_TRUE(act(ed, "tool.texture"));
  ASSERT_TRUE(ed.find_tool<TextureTool>()->frame().has_value());
  ASSERT_TRUE(act(ed, "texture.color", "collagen"));
  sketch_fibres(ed);
  stroke(ed, {0.05f, 0.1f}, {0.2f, 0.1f});  // starts outside the frame: not part of it
  ASSERT_EQ(ed.document().fibres.size(), 1u);
  const FibreField& f = ed.document().fibres[0];
  EXPECT_FALSE(f.synthesized);
  ASSERT_EQ(f.exemplar.strokes.size(), 7u);
  EXPECT_TRUE(ed.document().ink.empty()) << "texture strokes are not ink";
  const TextureFrame& frame = *ed.find_tool<TextureTool>()->frame();
  for (const auto& s : f.exemplar.strokes) {
    EXPECT_GT(s.color.r, s.color.b) << "collagen is pink";
    EXPECT_GT(s.width, 0.0f);
    for (const glm::vec2 p : s.points) {
      EXPECT_GE(p.x, frame.min.x - 1e-3f);
      EXPECT_LE(p.x, frame.max.x + 1e-3f);
    }
  }
  // Until synthesis the field shows its exemplar, flat.
  ASSERT_EQ(ed.fibre_geometry().size(), 1u);
  EXPECT_EQ(ed.fibre_geometry()[0].strokes.size(), 7u);
  EXPECT_FALSE(ed.fibre_geometry()[0].synthesized);
}

TEST(TextureTool, SynthesisGrowsTheFieldAndDollyZoomsKeepingTheFrameSize) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  act(ed, "tool.texture");
  sketch_fibres(ed);
  const TextureFrame frame = *ed.find_tool<TextureTool>()->frame();
  const glm::vec3 corner = frame.plane.to_world(frame.max);
  const glm::vec3 before = ed.camera().project(corner);
  ASSERT_TRUE(act(ed, "texture.synthesize"));
  double now = 1.0;
  run_steps(ed, now, TextureTool::kDollySeconds + 0.2);
  EXPECT_NEAR(ed.camera().fov_y, TextureTool::kExploreFov, 1e-4f);
  EXPECT_LT(ed.camera().distance, 80.0f) << "the camera moved in";
  const glm::vec3 after = ed.camera().project(corner);
  EXPECT_NEAR(after.x, before.x, 1e-3f) << "the sketch plane keeps its size on screen";
  EXPECT_NEAR(after.y, before.y, 1e-3f);

  ASSERT_EQ(ed.fibre_geometry().size(), 1u);
  const FibreGeometry& g = ed.fibre_geometry()[0];
  EXPECT_TRUE(g.synthesized);
  // k = 4: 16 frames of area; the field holds many times the exemplar.
  EXPECT_GT(g.strokes.size(), 7u * 8u);
  const float h = g.depth;
  for (const auto& s : g.strokes)
    for (const glm::vec3 p : s.points) {
      EXPECT_GE(p.x, g.domain_min.x - 0.5f * (frame.max.x - frame.min.x));
      EXPECT_LE(p.x, g.domain_max.x + 0.5f * (frame.max.x - frame.min.x));
      EXPECT_GT(p.z, -h) << "depth stays near [0, h)";
      EXPECT_LT(p.z, 2.0f * h);
    }
  // Undo brings the exemplar back, unsynthesized.
  ASSERT_TRUE(act(ed, "edit.undo"));
  EXPECT_FALSE(ed.document().fibres[0].synthesized);
  EXPECT_EQ(ed.fibre_geometry()[0].strokes.size(), 7u);
}

TEST(TextureTool, SameInputSameField) {
  auto make = [] {
    auto ed = std::make_unique<Editor>();
    act(*ed, "tool.texture");
    sketch_fibres(*ed);
    act(*ed, "texture.synthesize");
    return ed;
  };
  auto a = make(), b = make();
  const auto& sa = a->fibre_geometry()[0].strokes;
  const auto& sb = b->fibre_geometry()[0].strokes;
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    ASSERT_EQ(sa[i].points.size(), sb[i].points.size());
    for (std::size_t k = 0; k < sa[i].points.size(); ++k) ASSERT_EQ(sa[i].points[k], sb[i].points[k]);
  }
}

TEST(TextureTool, BadValuesAndMissingExemplarChangeNothing) {
  Editor ed;
  EXPECT_FALSE(act(ed, "texture.synthesize"));
  EXPECT_FALSE(act(ed, "texture.color", "1 2 3"));
  EXPECT_FALSE(act(ed, "texture.color", "nan 0 0"));
  EXPECT_FALSE(act(ed, "texture.color", "plaid"));
  EXPECT_FALSE(act(ed, "texture.k", "2")) << "no field yet";
  EXPECT_EQ(ed.undo_depth(), 0u);
  act(ed, "tool.texture");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ed.apply(pen(PointerPhase::down, {nan, 0.5f}));
  ed.apply(pen(PointerPhase::up, {0.5f, nan}));
  EXPECT_TRUE(ed.document().fibres.empty());
  EXPECT_TRUE(act(ed, "texture.color", "0.2 0.4 0.6"));
  EXPECT_FLOAT_EQ(ed.find_tool<TextureTool>()->color().g, 0.4f);
}

TEST(Camera, ZoomingPastTheNearestDistanceFliesForward) {
  Camera c;
  c.distance = Camera::kMinDistance * 2;
  const glm::vec3 eye0 = c.eye();
  c.zoom(8.0f);  // wants a quarter of the nearest distance
  EXPECT_FLOAT_EQ(c.distance, Camera::kMinDistance);
  const float moved = glm::dot(c.eye() - eye0, c.forward());
  EXPECT_NEAR(moved, Camera::kMinDistance * 2 - Camera::kMinDistance * 0.25f, 1e-4f);
}

// A horizontal vessel band across the view (three overlapping passes `spread` apart),
// committed.
void paint_vessel(Editor& ed, double& now, float spread = 0.04f, float x0 = 0.15f, float x1 = 0.85f,
                  float pressure = 0.9f) {
  act(ed, "tool.brush");
  act(ed, "shape.category", "vessel");
  for (float off : {-spread, 0.0f, spread}) stroke(ed, {x0, 0.5f + off}, {x1, 0.5f + off}, 40, pressure);
  run_steps(ed, now, 1.0);
}

// The band, and three round cells painted inside it.
void paint_vessel_with_cells(Editor& ed, double& now) {
  paint_vessel(ed, now);
  act(ed, "shape.category", "red_cell");
  for (float x : {0.3f, 0.45f, 0.6f}) {
    stroke(ed, {x, 0.5f}, {x + 0.004f, 0.5f}, 4, 0.5f);
    run_steps(ed, now, 1.0);
  }
}

TEST(FillTool, TapPicksTheContainerAndFillRunClonesTheCellsInside) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  paint_vessel_with_cells(ed, now);
  ASSERT_EQ(ed.document().shapes.size(), 4u);
  EXPECT_FALSE(act(ed, "fill.run")) << "no container yet";

  act(ed, "tool.fill");
  stroke(ed, {0.75f, 0.5f}, {0.75f, 0.5f}, 2);  // a tap on the vessel
  const std::uint32_t vessel = ed.document().shapes[0].id;
  ASSERT_EQ(ed.find_tool<FillTool>()->container(), vessel);
  // The tap opened a see-through window on the vessel's wall under the pen.
  const glm::vec4 window = ed.find_tool<FillTool>()->window();
  ASSERT_GT(window.w, 0.0f);
  const glm::vec3 tapped = ed.camera().project(glm::vec3(window));
  EXPECT_NEAR(tapped.x, 0.75f, 1e-3f);
  EXPECT_NEAR(tapped.y, 0.5f, 1e-3f);
  EXPECT_NEAR(ed.geometry().field(vessel)->value(glm::vec3(window)), float(scalis::kIso), 0.05f) << "on the surface";
  ASSERT_TRUE(act(ed, "fill.run"));
  run_steps(ed, now, 0.1);
  ASSERT_EQ(ed.document().fills.size(), 1u);
  EXPECT_EQ(ed.document().fills[0].container, vessel);
  EXPECT_EQ(ed.document().fills[0].elements.size(), 3u);

  ASSERT_EQ(ed.fill_geometry().size(), 1u);
  const auto& clones = ed.fill_geometry()[0].clones;
  // The vessel is longer than the exemplar: it gets more cells, at the exemplar's density
  // along it (three cells 0.15 view widths apart: one per 0.15; the vessel is painted over
  // 0.7 of the view's width, its caps included).
  EXPECT_GE(clones.size(), 1u) << "the vessel is longer than the exemplar: it gets more cells";
  const double along = double(clones.size() + 3) / (0.7 / 0.15);
  EXPECT_GT(along, 0.7) << clones.size() << " clones";
  EXPECT_LT(along, 1.4) << clones.size() << " clones";
  const Field* field = ed.geometry().field(vessel);
  ASSERT_NE(field, nullptr);
  for (const CloneInstance& c : clones) {
    const Field* source = ed.geometry().field(c.source);
    ASSERT_NE(source, nullptr);
    const glm::vec3 centre = glm::vec3(c.model * glm::vec4(source->bounds().center(), 1.0f));
    EXPECT_GT(field->value(centre), float(scalis::kIso)) << "every clone lies inside the container";
  }
  // Undo removes the fill and its clones.
  act(ed, "edit.undo");
  run_steps(ed, now, 0.1);
  EXPECT_TRUE(ed.document().fills.empty());
  EXPECT_TRUE(ed.fill_geometry().empty());
}

TEST(FillTool, PenStrokesAfterThePickPaintSubShapesInside) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  paint_vessel(ed, now);
  act(ed, "tool.fill");
  stroke(ed, {0.5f, 0.5f}, {0.5f, 0.5f}, 2);
  ASSERT_NE(ed.find_tool<FillTool>()->container(), 0u);
  act(ed, "shape.category", "white_cell");
  stroke(ed, {0.4f, 0.5f}, {0.404f, 0.5f}, 4, 0.5f);
  run_steps(ed, now, 1.0);
  ASSERT_EQ(ed.document().shapes.size(), 2u) << "the dab is a new shape, not more vessel";
  EXPECT_EQ(ed.document().shapes[1].category, ShapeCategory::white_cell);
  EXPECT_TRUE(act(ed, "fill.run"));
}

// "Instances of existing shapes": an imported glTF shape placed inside the container is an
// exemplar element too, and its clones are instances of its mesh.
TEST(FillTool, AnImportedShapeInsideIsClonedToo) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  paint_vessel(ed, now, 0.05f, 0.1f, 0.9f, 1.0f);  // wide enough for the bacterium
  act(ed, "shape.category", "bacterium");
  ASSERT_TRUE(act(ed, "shape.import", "bacterium.glb"));  // at the camera target: in the vessel
  ASSERT_EQ(ed.document().shapes.size(), 2u);
  const std::uint32_t vessel = ed.document().shapes[0].id, bacterium = ed.document().shapes[1].id;
  act(ed, "tool.fill");
  stroke(ed, {0.8f, 0.5f}, {0.8f, 0.5f}, 2);
  ASSERT_EQ(ed.find_tool<FillTool>()->container(), vessel);
  ASSERT_TRUE(act(ed, "fill.run"));
  run_steps(ed, now, 0.1);
  ASSERT_EQ(ed.fill_geometry().size(), 1u);
  const FillGeometry& g = ed.fill_geometry()[0];
  ASSERT_EQ(g.elements, std::vector<std::uint32_t>{bacterium}) << g.note;
  ASSERT_GE(g.clones.size(), 2u) << g.note;
  const Field* field = ed.geometry().field(vessel);
  const TriMesh* mesh = ed.shape_mesh(bacterium);
  ASSERT_NE(mesh, nullptr);
  glm::vec3 c(0.0f);
  for (const glm::vec3& p : mesh->positions) c += p;
  c /= float(mesh->positions.size());
  for (const CloneInstance& k : g.clones) {
    EXPECT_EQ(k.source, bacterium);
    EXPECT_GT(field->value(glm::vec3(k.model * glm::vec4(c, 1.0f))), float(scalis::kIso));
  }
}

// The exemplars are the source of truth and are saved: a scene saved, cleared and loaded
// back grows the same field and the same clones.
TEST(SceneFile, SaveAndLoadKeepExemplarsAndFills) {
  const auto dir = std::filesystem::temp_directory_path() / "bs_editor_scene_test";
  std::filesystem::remove_all(dir);
  const std::string path = (dir / "scene.json").string();
  Editor ed;
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  paint_vessel_with_cells(ed, now);
  act(ed, "tool.fill");
  stroke(ed, {0.75f, 0.5f}, {0.75f, 0.5f}, 2);
  ASSERT_TRUE(act(ed, "fill.run"));
  act(ed, "tool.texture");
  sketch_fibres(ed);
  ASSERT_TRUE(act(ed, "texture.synthesize"));
  run_steps(ed, now, 0.2);
  const auto strokes = ed.fibre_geometry().at(0).strokes;
  const auto clones = ed.fill_geometry().at(0).clones;
  ASSERT_FALSE(clones.empty());

  ASSERT_TRUE(act(ed, "scene.save", path.c_str()));
  ASSERT_TRUE(act(ed, "edit.clear"));
  EXPECT_TRUE(ed.fibre_geometry().empty());
  EXPECT_FALSE(act(ed, "scene.load", (dir / "missing.json").string().c_str()));
  EXPECT_TRUE(ed.document().shapes.empty()) << "a refused file changes nothing";
  ASSERT_TRUE(act(ed, "scene.load", path.c_str()));
  run_steps(ed, now, 0.2);
  ASSERT_EQ(ed.document().fibres.size(), 1u);
  EXPECT_EQ(ed.document().fibres[0].exemplar.strokes.size(), 7u);
  ASSERT_EQ(ed.fibre_geometry().size(), 1u);
  const auto& again = ed.fibre_geometry()[0].strokes;
  ASSERT_EQ(again.size(), strokes.size());
  for (std::size_t i = 0; i < again.size(); ++i) ASSERT_EQ(again[i].points, strokes[i].points);
  ASSERT_EQ(ed.fill_geometry().size(), 1u);
  const auto& clones_again = ed.fill_geometry()[0].clones;
  ASSERT_EQ(clones_again.size(), clones.size());
  for (std::size_t i = 0; i < clones.size(); ++i) EXPECT_EQ(clones_again[i].model, clones[i].model);
  // Loading is one undo step.
  ASSERT_TRUE(act(ed, "edit.undo"));
  EXPECT_TRUE(ed.document().shapes.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

// A clone of a container filling is a story element: clones of a bacterium (which wanders
// by default) wander too, each its own way, and stay inside the vessel.
TEST(FillTool, ClonesOfAWanderingShapeWanderInsideTheVessel) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  paint_vessel(ed, now);
  act(ed, "shape.category", "bacterium");
  for (float x : {0.3f, 0.45f, 0.6f}) {
    stroke(ed, {x, 0.5f}, {x + 0.004f, 0.5f}, 4, 0.5f);
    run_steps(ed, now, 1.0);
  }
  act(ed, "tool.fill");
  stroke(ed, {0.75f, 0.5f}, {0.75f, 0.5f}, 2);
  ASSERT_TRUE(act(ed, "fill.run"));
  run_steps(ed, now, 0.1);
  ASSERT_EQ(ed.fill_geometry().size(), 1u);
  const FillGeometry& fill = ed.fill_geometry()[0];
  ASSERT_GE(fill.clones.size(), 1u);
  const std::uint32_t vessel = ed.document().shapes[0].id;
  const Field* field = ed.geometry().field(vessel);
  ASSERT_NE(field, nullptr);

  ASSERT_TRUE(act(ed, "timeline.play"));
  run_steps(ed, now, 10.0);
  const auto& elements = ed.story_elements();
  const auto& states = ed.story_state().elements;
  ASSERT_EQ(elements.size(), states.size());
  std::size_t clones = 0, moved = 0;
  std::vector<glm::vec3> offsets;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (!elements[i].ref.is_clone()) continue;
    ++clones;
    EXPECT_EQ(elements[i].ref.fill, fill.id);
    EXPECT_NE(elements[i].motion, nullptr) << "the source's random motion applies to its clones";
    const ElementState& s = states[i].second;
    if (glm::length(s.offset) > 1e-3f) ++moved;
    offsets.push_back(s.offset);
    EXPECT_GT(field->value(elements[i].rest_centre + s.offset), float(scalis::kIso)) << "clone " << elements[i].ref.clone;
  }
  EXPECT_EQ(clones, fill.clones.size());
  EXPECT_EQ(moved, clones);
  // Each its own way: no two clones moved alike.
  for (std::size_t a = 0; a < offsets.size(); ++a)
    for (std::size_t b = a + 1; b < offsets.size(); ++b) EXPECT_GT(glm::length(offsets[a] - offsets[b]), 1e-3f);
}

}  // namespace
}  // namespace bs
