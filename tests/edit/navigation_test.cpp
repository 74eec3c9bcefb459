// Navigation without touch: the navigate tool, right and middle drags with any tool, and
// play mode, where every drag navigates and no tool edits.
#include <gtest/gtest.h>

#include <cmath>

#include "derive/geometry_service.hpp"
#include "edit/editor.hpp"
#include "input/view_units.hpp"

namespace bs {
namespace {

PointerEvent mouse(PointerPhase phase, glm::vec2 pos, std::uint8_t buttons, std::uint8_t mods = 0, int id = 0) {
  PointerEvent e;
  e.id = id;
  e.source = PointerSource::mouse;
  e.phase = phase;
  e.pos = pos;
  e.buttons = buttons;
  e.modifiers = mods;
  return e;
}

// A drag from a to b in `n` moves.
void drag(Editor& ed, glm::vec2 a, glm::vec2 b, std::uint8_t buttons, std::uint8_t mods = 0, int n = 10) {
  ed.apply(mouse(PointerPhase::down, a, buttons, mods));
  for (int i = 1; i <= n; ++i) ed.apply(mouse(PointerPhase::move, a + (b - a) * (float(i) / n), buttons, mods));
  ed.apply(mouse(PointerPhase::up, b, buttons, mods));
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.view_matrix() == b.view_matrix() && a.projection_matrix() == b.projection_matrix();
}

// What the same motion does as one camera action, in view widths.
Camera expected_after(void (Camera::*move)(glm::vec2), glm::vec2 a, glm::vec2 b, int n = 10) {
  Camera c;
  c.aspect = 1.6f;
  glm::vec2 last = a;
  for (int i = 1; i <= n; ++i) {
    const glm::vec2 p = a + (b - a) * (float(i) / n);
    (c.*move)(to_view_widths(p - last, 1.6f));
    last = p;
  }
  return c;
}

struct NavigationTest : ::testing::Test {
  NavigationTest() { ed.set_view_aspect(1.6f); }
  Editor ed;
};

TEST_F(NavigationTest, RightDragOrbitsWithTheInkToolAndDrawsNothing) {
  ASSERT_EQ(ed.tool_name(), "ink");
  drag(ed, {0.3f, 0.5f}, {0.6f, 0.4f}, kButtonSecondary);
  EXPECT_TRUE(ed.document().ink.empty());
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::orbit, {0.3f, 0.5f}, {0.6f, 0.4f})));
}

TEST_F(NavigationTest, MiddleDragPansWithTheBrush) {
  ed.apply(ActionEvent{"tool.brush", "", 0});
  drag(ed, {0.3f, 0.5f}, {0.5f, 0.7f}, kButtonMiddle);
  EXPECT_FALSE(ed.region().has_live_region());
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::pan, {0.3f, 0.5f}, {0.5f, 0.7f})));
}

TEST_F(NavigationTest, TheNavigateToolOrbitsAndPans) {
  ed.apply(ActionEvent{"tool.navigate", "", 0});
  drag(ed, {0.2f, 0.2f}, {0.5f, 0.3f}, kButtonPrimary);
  EXPECT_TRUE(ed.document().ink.empty());
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::orbit, {0.2f, 0.2f}, {0.5f, 0.3f})));
  ed.apply(ActionEvent{"camera.reset", "", 0});
  drag(ed, {0.2f, 0.2f}, {0.5f, 0.3f}, kButtonPrimary, kModShift);
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::pan, {0.2f, 0.2f}, {0.5f, 0.3f})));
  ed.apply(ActionEvent{"camera.reset", "", 0});
  drag(ed, {0.2f, 0.2f}, {0.5f, 0.3f}, kButtonPrimary | kButtonSecondary);
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::pan, {0.2f, 0.2f}, {0.5f, 0.3f})));
}

TEST_F(NavigationTest, AButtonAddedMidDragSwitchesFromOrbitToPan) {
  ed.apply(ActionEvent{"tool.navigate", "", 0});
  ed.apply(mouse(PointerPhase::down, {0.2f, 0.2f}, kButtonPrimary));
  ed.apply(mouse(PointerPhase::move, {0.3f, 0.2f}, kButtonPrimary));
  ed.apply(mouse(PointerPhase::move, {0.4f, 0.2f}, kButtonPrimary | kButtonSecondary));
  ed.apply(mouse(PointerPhase::up, {0.4f, 0.2f}, kButtonPrimary | kButtonSecondary));
  Camera want;
  want.aspect = 1.6f;
  want.orbit(to_view_widths(glm::vec2(0.3f, 0.2f) - glm::vec2(0.2f, 0.2f), 1.6f));
  want.pan(to_view_widths(glm::vec2(0.4f, 0.2f) - glm::vec2(0.3f, 0.2f), 1.6f));
  EXPECT_TRUE(same_camera(ed.camera(), want));
}

TEST_F(NavigationTest, ALeftStrokeStillDrawsWhileARightDragNavigates) {
  // Two contacts at once (a pen drawing, a mouse navigating): each does its own thing.
  PointerEvent pen = mouse(PointerPhase::down, {0.2f, 0.5f}, kButtonPrimary, 0, 1);
  pen.source = PointerSource::pen;
  ed.apply(pen);
  ed.apply(mouse(PointerPhase::down, {0.5f, 0.5f}, kButtonSecondary, 0, 2));
  ed.apply(mouse(PointerPhase::move, {0.6f, 0.5f}, kButtonSecondary, 0, 2));
  pen.phase = PointerPhase::move;
  pen.pos = {0.3f, 0.5f};
  ed.apply(pen);
  pen.phase = PointerPhase::up;
  ed.apply(pen);
  ed.apply(mouse(PointerPhase::up, {0.6f, 0.5f}, kButtonSecondary, 0, 2));
  EXPECT_EQ(ed.document().ink.size(), 1u);
  Camera home;
  home.aspect = 1.6f;
  EXPECT_FALSE(same_camera(ed.camera(), home));
}

TEST_F(NavigationTest, PlayModeTurnsEditingOffAndDragsNavigate) {
  ASSERT_TRUE(ed.apply(ActionEvent{"mode.play", "", 0}));
  EXPECT_EQ(ed.timeline().mode(), StoryMode::play);
  EXPECT_TRUE(ed.timeline().playing());
  drag(ed, {0.3f, 0.5f}, {0.6f, 0.4f}, kButtonPrimary);
  EXPECT_TRUE(ed.document().ink.empty());
  EXPECT_TRUE(same_camera(ed.camera(), expected_after(&Camera::orbit, {0.3f, 0.5f}, {0.6f, 0.4f})));
  // Editing commands and tool picks are refused; the camera and the timeline still work.
  EXPECT_FALSE(ed.apply(ActionEvent{"tool.brush", "", 0}));
  EXPECT_EQ(ed.tool_name(), "ink");
  EXPECT_FALSE(ed.apply(ActionEvent{"edit.clear", "", 0}));
  EXPECT_FALSE(ed.apply(ActionEvent{"texture.synthesize", "", 0}));
  EXPECT_TRUE(ed.apply(ActionEvent{"camera.zoom", "1.5", 0}));
  EXPECT_TRUE(ed.apply(ActionEvent{"timeline.pause", "", 0}));
  EXPECT_TRUE(ed.apply(ActionEvent{"timeline.seek", "2", 0}));
  // Back in creation mode, the pen draws again and the playhead stays where it was.
  ASSERT_TRUE(ed.apply(ActionEvent{"mode.create", "", 0}));
  EXPECT_FALSE(ed.timeline().playing());  // it was paused in play mode
  EXPECT_DOUBLE_EQ(ed.timeline().time(), 2.0);
  drag(ed, {0.3f, 0.5f}, {0.6f, 0.4f}, kButtonPrimary);
  EXPECT_EQ(ed.document().ink.size(), 1u);
}

TEST_F(NavigationTest, EnteringPlayModeCommitsTheRegionBeingPainted) {
  ed.apply(ActionEvent{"tool.brush", "", 0});
  drag(ed, {0.3f, 0.5f}, {0.6f, 0.5f}, kButtonPrimary);
  ASSERT_TRUE(ed.region().has_live_region());
  ed.apply(ActionEvent{"mode.play", "", 0});
  ed.step(0.0, 1.0 / 60);
  EXPECT_FALSE(ed.region().has_live_region());
  EXPECT_EQ(ed.document().shapes.size(), 1u);
}

TEST_F(NavigationTest, TheSameDragsGiveTheSameCamera) {
  auto run = [] {
    Editor e;
    e.set_view_aspect(1.6f);
    e.apply(ActionEvent{"tool.navigate", "", 0});
    drag(e, {0.1f, 0.9f}, {0.7f, 0.2f}, kButtonPrimary, 0, 37);
    drag(e, {0.5f, 0.5f}, {0.2f, 0.6f}, kButtonMiddle, 0, 13);
    drag(e, {0.5f, 0.5f}, {0.52f, 0.1f}, kButtonSecondary, kModShift, 5);
    return e.camera().view_matrix();
  };
  EXPECT_EQ(run(), run());
}

}  // namespace
}  // namespace bs

namespace bs {
namespace {

// The lattice follows the camera through the editor: zooming in on a shape re-meshes it
// on a finer lattice (derive/geometry_service.hpp, set_view); orbiting at the same
// distance does not. Without a view height (tests, the core bench) it never changes.
TEST(NavigationLattice, ZoomingInOnAShapeMeshesItFinerAndOrbitingDoesNot) {
  Editor ed;
  ed.set_view_aspect(1.6f);
  ed.set_view_height_px(800.0f);
  ed.apply(ActionEvent{"tool.brush", "", 0});
  drag(ed, {0.40f, 0.5f}, {0.60f, 0.52f}, kButtonPrimary);
  ed.apply(ActionEvent{"shape.commit", "", 0});
  double now = 0.0;
  auto run = [&](int steps) {
    for (int i = 0; i < steps; ++i, now += 1.0 / 60.0) ed.step(now, 1.0 / 60.0);
  };
  run(5);
  ASSERT_EQ(ed.document().shapes.size(), 1u);
  const std::uint32_t id = ed.document().shapes[0].id;
  ASSERT_NE(ed.shape_mesh(id), nullptr);
  const float painted = ed.geometry().cell_size(id);
  ed.apply(ActionEvent{"camera.orbit", "0.05 0.02", 0});
  run(3);
  EXPECT_EQ(ed.geometry().cell_size(id), painted);
  for (int i = 0; i < 6; ++i) ed.apply(ActionEvent{"camera.zoom", "1.5", 0});
  run(3);
  EXPECT_LT(ed.geometry().cell_size(id), 0.6f * painted);
  const std::size_t closer = ed.shape_mesh(id)->triangle_count();
  EXPECT_GT(closer, 0u);
}

}  // namespace
}  // namespace bs
