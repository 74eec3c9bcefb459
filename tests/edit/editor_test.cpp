#include "edit/editor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace bs {
namespace {

PointerEvent pen(PointerPhase phase, float x, float y, float p = 0.5f, int id = 0, bool eraser = false) {
  PointerEvent e;
  e.id = id;
  e.source = PointerSource::pen;
  e.phase = phase;
  e.pos = {x, y};
  e.pressure = p;
  e.eraser = eraser;
  return e;
}

void draw_line(Editor& ed, float y, int id = 0, bool eraser = false) {
  ed.apply(pen(PointerPhase::down, 0.2f, y, 0.5f, id, eraser));
  for (int i = 1; i < 10; ++i) ed.apply(pen(PointerPhase::move, 0.2f + 0.05f * i, y, 0.5f, id, eraser));
  ed.apply(pen(PointerPhase::up, 0.7f, y, 0.5f, id, eraser));
}

TEST(Editor, PenDrawsAStrokeThatCommitsOnLift) {
  Editor ed;
  ed.apply(pen(PointerPhase::down, 0.2f, 0.3f));
  ed.apply(pen(PointerPhase::move, 0.3f, 0.3f));
  EXPECT_EQ(ed.overlay().live_ink.size(), 1u);
  EXPECT_TRUE(ed.document().ink.empty());
  ed.apply(pen(PointerPhase::up, 0.4f, 0.3f));
  EXPECT_TRUE(ed.overlay().live_ink.empty());
  ASSERT_EQ(ed.document().ink.size(), 1u);
  EXPECT_EQ(ed.document().ink[0].samples.size(), 3u);
}

TEST(Editor, CancelLeavesNoInkAndTouchDoesNotDraw) {
  Editor ed;
  ed.apply(pen(PointerPhase::down, 0.2f, 0.3f));
  ed.apply(pen(PointerPhase::cancel, 0.3f, 0.3f));
  PointerEvent t = pen(PointerPhase::down, 0.5f, 0.5f);
  t.source = PointerSource::touch;
  ed.apply(t);
  t.phase = PointerPhase::up;
  ed.apply(t);
  EXPECT_TRUE(ed.document().ink.empty());
}

TEST(Editor, NaNNeverReachesTheDocument) {
  Editor ed;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  ed.apply(pen(PointerPhase::down, nan, 0.3f));
  ed.apply(pen(PointerPhase::down, 0.2f, 0.3f, nan));
  ed.apply(pen(PointerPhase::move, 0.3f, nan));
  ed.apply(pen(PointerPhase::up, 0.4f, 0.3f));
  ASSERT_EQ(ed.document().ink.size(), 1u);
  for (const auto& s : ed.document().ink[0].samples) {
    EXPECT_TRUE(std::isfinite(s.pos.x) && std::isfinite(s.pos.y) && std::isfinite(s.pressure));
  }
}

TEST(Editor, UndoRedoAndClear) {
  Editor ed;
  draw_line(ed, 0.3f);
  draw_line(ed, 0.5f);
  EXPECT_EQ(ed.document().ink.size(), 2u);
  ed.apply(ActionEvent{"edit.undo", "", 0});
  EXPECT_EQ(ed.document().ink.size(), 1u);
  ed.apply(ActionEvent{"edit.redo", "", 0});
  EXPECT_EQ(ed.document().ink.size(), 2u);
  ed.apply(ActionEvent{"edit.clear", "", 0});
  EXPECT_TRUE(ed.document().ink.empty());
  ed.apply(ActionEvent{"edit.undo", "", 0});
  EXPECT_EQ(ed.document().ink.size(), 2u);
  // A new edit after an undo drops the redo branch.
  ed.apply(ActionEvent{"edit.undo", "", 0});
  draw_line(ed, 0.7f);
  EXPECT_EQ(ed.redo_depth(), 0u);
  // Undo past the beginning is harmless.
  for (int i = 0; i < 10; ++i) ed.apply(ActionEvent{"edit.undo", "", 0});
  EXPECT_TRUE(ed.document().ink.empty());
}

TEST(Editor, EraserEndRemovesTheStrokesItCrossesInOneUndoStep) {
  Editor ed;
  draw_line(ed, 0.3f);
  draw_line(ed, 0.5f);
  draw_line(ed, 0.7f);
  // Vertical eraser pass over the first two lines.
  ed.apply(pen(PointerPhase::down, 0.45f, 0.25f, 0.5f, 5, true));
  for (int i = 0; i <= 20; ++i) ed.apply(pen(PointerPhase::move, 0.45f, 0.25f + 0.015f * i, 0.5f, 5, true));
  ed.apply(pen(PointerPhase::up, 0.45f, 0.55f, 0.5f, 5, true));
  ASSERT_EQ(ed.document().ink.size(), 1u);
  EXPECT_FLOAT_EQ(ed.document().ink[0].samples[0].pos.y, 0.7f);
  ed.apply(ActionEvent{"edit.undo", "", 0});
  EXPECT_EQ(ed.document().ink.size(), 3u);
}

TEST(Editor, ToolsSelectAndUnavailableToolsDoNothing) {
  Editor ed;
  EXPECT_TRUE(ed.apply(ActionEvent{"tool.flow", "", 0}));
  EXPECT_EQ(ed.tool_name(), "flow");
  draw_line(ed, 0.4f);
  EXPECT_TRUE(ed.document().ink.empty());
  ed.apply(ActionEvent{"tool.ink", "", 0});
  draw_line(ed, 0.4f);
  EXPECT_EQ(ed.document().ink.size(), 1u);
}

TEST(Editor, TheEraserToolCarvesARegionBeingPaintedWithoutCommittingIt) {
  Editor ed;
  ed.apply(ActionEvent{"tool.brush", "", 0});
  ed.apply(pen(PointerPhase::down, 0.3f, 0.5f));
  for (int i = 1; i <= 20; ++i) ed.apply(pen(PointerPhase::move, 0.3f + 0.02f * i, 0.5f));
  ed.apply(pen(PointerPhase::up, 0.7f, 0.5f));
  const auto painted = ed.region().live_region().stamps().size();
  ed.apply(ActionEvent{"tool.eraser", "", 0});
  EXPECT_TRUE(ed.region().has_live_region()) << "picking the eraser must not commit the region";
  ed.apply(pen(PointerPhase::down, 0.5f, 0.45f));
  ed.apply(pen(PointerPhase::move, 0.5f, 0.55f));
  ed.apply(pen(PointerPhase::up, 0.5f, 0.55f));
  const auto& stamps = ed.region().live_region().stamps();
  ASSERT_GT(stamps.size(), painted);
  EXPECT_TRUE(stamps.back().erase);
  EXPECT_TRUE(ed.document().shapes.empty());
  // Lifting for longer than the commit delay commits the carved region as one shape.
  for (int i = 0; i < 60; ++i) ed.step(0.1 + i / 60.0, 1.0 / 60);
  EXPECT_EQ(ed.document().shapes.size(), 1u);
}

TEST(Editor, TimelinePlaysOnTheSimulationClock) {
  Editor ed;
  ed.apply(ActionEvent{"timeline.toggle", "", 0});
  EXPECT_TRUE(ed.timeline().playing());
  for (int i = 0; i < 60; ++i) ed.step(i / 60.0, 1.0 / 60);
  EXPECT_NEAR(ed.timeline().time(), 1.0, 1e-9);
  EXPECT_TRUE(ed.apply(ActionEvent{"timeline.seek", "0.25", 0}));
  EXPECT_DOUBLE_EQ(ed.timeline().time(), 0.25);
  EXPECT_FALSE(ed.apply(ActionEvent{"timeline.seek", "soon", 0}));
  EXPECT_FALSE(ed.apply(ActionEvent{"timeline.seek", "-1", 0}));
  EXPECT_DOUBLE_EQ(ed.timeline().time(), 0.25);
}

TEST(Editor, SameEventsSameDocument) {
  auto run = [] {
    Editor ed;
    draw_line(ed, 0.3f);
    draw_line(ed, 0.6f, 1, true);
    draw_line(ed, 0.6f, 2);
    ed.apply(ActionEvent{"edit.undo", "", 0});
    return ed.document();
  };
  const Document a = run(), b = run();
  ASSERT_EQ(a.ink.size(), b.ink.size());
  for (std::size_t i = 0; i < a.ink.size(); ++i) {
    ASSERT_EQ(a.ink[i].samples.size(), b.ink[i].samples.size());
    for (std::size_t k = 0; k < a.ink[i].samples.size(); ++k) {
      EXPECT_EQ(a.ink[i].samples[k].pos, b.ink[i].samples[k].pos);
      EXPECT_EQ(a.ink[i].samples[k].pressure, b.ink[i].samples[k].pressure);
    }
  }
}

}  // namespace
}  // namespace bs
