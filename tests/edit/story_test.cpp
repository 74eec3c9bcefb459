// The story in the editor, end to end in the core: arrows drawn on elements move them at
// the speed they were drawn, random motion, events recorded and restored, play and seek
// agreeing bit for bit, undo.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <glm/geometric.hpp>

#include "core/sim_clock.hpp"
#include "derive/fill_service.hpp"
#include "edit/editor.hpp"
#include "edit/tools/arrow_tool.hpp"

namespace bs {
namespace {

struct Table {
  Editor ed;
  double now = 0.0;
  Table() { ed.set_view_aspect(1.6f); }

  bool act(const char* name, const std::string& value = "") { return ed.apply(ActionEvent{name, value, now}); }
  void run(double seconds) {
    for (int i = 0; i < int(std::lround(seconds * kSimHz)); ++i) {
      ed.step(now, kSimStep);
      now += kSimStep;
    }
  }
  PointerEvent pen(PointerPhase phase, glm::vec2 pos, double t) const {
    PointerEvent e;
    e.source = PointerSource::pen;
    e.phase = phase;
    e.pos = pos;
    e.pressure = 0.6f;
    e.time = t;
    return e;
  }
  // A round cell at `at` (view position), committed.
  void paint_cell(glm::vec2 at, const char* category = "white_cell") {
    act("tool.brush");
    act("shape.category", category);
    for (int i = 0; i < 4; ++i)
      ed.apply(pen(i == 0 ? PointerPhase::down : i == 3 ? PointerPhase::up : PointerPhase::move,
                   at + glm::vec2(0.002f * float(i), 0.0f), now));
    run(1.0);
  }
  // A stroke through `points`, the i-th sample at times[i] (simulation seconds).
  void draw(const std::vector<glm::vec2>& points, const std::vector<double>& times) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto phase = i == 0 ? PointerPhase::down : i + 1 == points.size() ? PointerPhase::up : PointerPhase::move;
      ed.apply(pen(phase, points[i], times[i]));
    }
  }
  const ElementState& state_of(std::uint32_t shape) const {
    const auto& els = ed.story_elements();
    for (std::size_t i = 0; i < els.size(); ++i)
      if (els[i].ref == ElementRef{shape, 0, 0}) return ed.story_state().elements[i].second;
    ADD_FAILURE() << "no element for shape " << shape;
    static ElementState none;
    return none;
  }
};

TEST(Story, AnArrowDrawnFastThenSlowMovesTheElementFastThenSlow) {
  Table t;
  t.paint_cell({0.3f, 0.5f});
  ASSERT_EQ(t.ed.document().shapes.size(), 1u);
  const std::uint32_t cell = t.ed.document().shapes[0].id;
  ASSERT_TRUE(t.act("tool.arrow"));
  // 0.2 of the view in 0.25 s, then 0.2 more in 1 s, starting on the cell.
  const double t0 = t.now;
  std::vector<glm::vec2> pts;
  std::vector<double> times;
  for (int i = 0; i <= 15; ++i) pts.push_back({0.3f + 0.2f * float(i) / 15.0f, 0.5f}), times.push_back(t0 + 0.25 * i / 15.0);
  for (int i = 1; i <= 60; ++i) pts.push_back({0.5f + 0.2f * float(i) / 60.0f, 0.5f}), times.push_back(t0 + 0.25 + 1.0 * i / 60.0);
  t.draw(pts, times);
  ASSERT_EQ(t.ed.document().trajectories.size(), 1u);
  const Trajectory& tr = t.ed.document().trajectories[0];
  EXPECT_EQ(tr.element, (ElementRef{cell, 0, 0}));
  EXPECT_NEAR(tr.duration(), 1.25, 1e-9);
  // The motion starts at the playhead (0): play it and watch the cell.
  ASSERT_TRUE(t.act("timeline.play"));
  std::vector<float> x;
  for (int k = 0; k <= 90; ++k) {
    x.push_back(t.state_of(cell).offset.x);
    t.run(kSimStep);
  }
  const float fast = x[10] - x[5], slow = x[60] - x[55];
  EXPECT_GT(fast, 0.0f);
  EXPECT_NEAR(fast / slow, 4.0f, 0.2f);
  // At each step the element is where the stroke was at that drawing time: after 0.25 s
  // it has covered half the path, at the end all of it, and it stays there.
  const float total = glm::length(tr.samples.back().d);
  EXPECT_NEAR(x[15], 0.5f * total, 0.02f * total);
  EXPECT_NEAR(x[75], total, 1e-3f * total);
  EXPECT_NEAR(x[90], total, 1e-3f * total);
  // It kept its depth: the displacement lies in the view plane.
  EXPECT_NEAR(glm::dot(tr.samples.back().d, t.ed.camera().forward()), 0.0f, 1e-3f * total);
}

TEST(Story, AStrokeThatStartsOnNothingIsRefusedWithAHint) {
  Table t;
  t.paint_cell({0.3f, 0.5f});
  t.act("tool.arrow");
  t.draw({{0.8f, 0.2f}, {0.85f, 0.25f}, {0.9f, 0.3f}}, {t.now, t.now + 0.1, t.now + 0.2});
  EXPECT_TRUE(t.ed.document().trajectories.empty());
  EXPECT_FALSE(t.ed.hint_text().empty());
  t.run(Editor::kHintSeconds + 0.5);
  EXPECT_TRUE(t.ed.hint_text().empty());
}

TEST(Story, ASecondArrowContinuesAfterTheFirst) {
  Table t;
  t.paint_cell({0.3f, 0.5f});
  t.act("tool.arrow");
  t.draw({{0.3f, 0.5f}, {0.35f, 0.5f}, {0.4f, 0.5f}}, {t.now, t.now + 0.5, t.now + 1.0});
  t.draw({{0.3f, 0.5f}, {0.3f, 0.45f}, {0.3f, 0.4f}}, {t.now, t.now + 0.5, t.now + 1.0});
  ASSERT_EQ(t.ed.document().trajectories.size(), 2u);
  EXPECT_EQ(t.ed.document().trajectories[0].start, 0);
  EXPECT_EQ(t.ed.document().trajectories[1].start, 60);  // the first lasts 1 s
}

TEST(Story, ATapSwitchesRandomMotionAndBacteriaWanderByDefault) {
  Table t;
  t.paint_cell({0.3f, 0.5f}, "bacterium");
  ASSERT_EQ(t.ed.document().motions.size(), 1u);  // bacteria wander
  t.paint_cell({0.6f, 0.5f}, "white_cell");
  const std::uint32_t white = t.ed.document().shapes[1].id;
  t.act("tool.arrow");
  t.draw({{0.6f, 0.5f}, {0.6f, 0.5f}}, {t.now, t.now + 0.1});
  ASSERT_EQ(t.ed.document().motions.size(), 2u);
  EXPECT_EQ(t.ed.document().motions[1].shape, white);
  t.act("timeline.play");
  t.run(2.0);
  EXPECT_GT(glm::length(t.state_of(white).wander), 0.0f);
  // Back at the start, where the cell rests, a second tap switches it off; undo brings it back.
  t.act("timeline.pause");
  t.act("timeline.seek", "0");
  t.draw({{0.6f, 0.5f}, {0.6f, 0.5f}}, {t.now, t.now + 0.1});
  EXPECT_EQ(t.ed.document().motions.size(), 1u);
  t.act("edit.undo");
  EXPECT_EQ(t.ed.document().motions.size(), 2u);
}

TEST(Story, AnEventRecordsEveryStateAndGoingBackRestoresItExactly) {
  Table t;
  t.paint_cell({0.3f, 0.5f}, "bacterium");
  t.paint_cell({0.6f, 0.5f}, "bacterium");
  t.act("timeline.play");
  t.run(3.0);
  t.act("timeline.pause");
  ASSERT_TRUE(t.act("timeline.add_event"));
  ASSERT_EQ(t.ed.document().events.size(), 1u);
  const StoryEvent ev = t.ed.document().events[0];
  EXPECT_EQ(ev.step, 180);
  EXPECT_EQ(ev.recorded, t.ed.story_state());
  EXPECT_FALSE(t.act("timeline.add_event"));  // one event per moment
  t.act("timeline.play");
  t.run(2.0);
  t.act("timeline.seek", "0.5");
  ASSERT_TRUE(t.act("timeline.goto_event", std::to_string(ev.id)));
  EXPECT_EQ(t.ed.timeline().step(), 180);
  EXPECT_EQ(t.ed.story_state(), ev.recorded);
  // Removing it is undoable.
  ASSERT_TRUE(t.act("timeline.remove_event", std::to_string(ev.id)));
  EXPECT_TRUE(t.ed.document().events.empty());
  t.act("edit.undo");
  EXPECT_EQ(t.ed.document().events.size(), 1u);
}

TEST(Story, SeekingGivesWhatPlayingGaveBitForBit) {
  Table t;
  t.paint_cell({0.3f, 0.5f}, "bacterium");
  t.paint_cell({0.5f, 0.4f}, "bacterium");
  t.act("tool.arrow");
  t.draw({{0.5f, 0.4f}, {0.55f, 0.45f}, {0.6f, 0.5f}}, {t.now, t.now + 0.7, t.now + 1.5});
  t.act("timeline.play");
  std::vector<StoryState> played;
  for (int s = 0; s < 8; ++s) {
    t.run(1.0);
    played.push_back(t.ed.story_state());
  }
  for (int s = 7; s >= 0; --s) {
    t.act("timeline.seek", std::to_string(double(played[std::size_t(s)].step) * kSimStep));
    EXPECT_EQ(t.ed.story_state(), played[std::size_t(s)]) << "step " << played[std::size_t(s)].step;
  }
}

TEST(Story, ArrowsAreDrawnWhileEditingAndHiddenInPlayMode) {
  Table t;
  t.paint_cell({0.3f, 0.5f});
  t.act("tool.arrow");
  t.draw({{0.3f, 0.5f}, {0.4f, 0.5f}, {0.5f, 0.5f}}, {t.now, t.now + 0.5, t.now + 1.0});
  const auto& guides = t.ed.overlay().guides;
  ASSERT_GE(guides.size(), 1u);
  EXPECT_EQ(guides[0].strokes.size(), 3u);  // the path and the two barbs of its head
  ASSERT_NE(t.ed.find_tool<ArrowTool>()->selected(), 0u);  // the new arrow is selected
  ASSERT_TRUE(t.act("mode.play"));
  EXPECT_TRUE(t.ed.overlay().guides.empty());
  t.act("mode.create");
  EXPECT_EQ(t.ed.find_tool<ArrowTool>()->selected(), 0u);  // play mode dropped the selection
  t.draw({{0.45f, 0.5f}, {0.45f, 0.5f}}, {t.now, t.now + 0.05});  // a tap on the arrow selects it
  ASSERT_NE(t.ed.find_tool<ArrowTool>()->selected(), 0u);
  ASSERT_TRUE(t.act("arrow.delete"));
  EXPECT_TRUE(t.ed.document().trajectories.empty());
}

}  // namespace
}  // namespace bs
