// The story in the editor, end to end in the core: arrows drawn on elements move them at
// the speed they were drawn, random motion, events recorded and restored, play and seek
// agreeing bit for bit, undo, and the story saved in the scene file and loaded back.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/geometric.hpp>

#include "core/sim_clock.hpp"
#include "derive/fill_service.hpp"
#include "edit/editor.hpp"
#include "edit/tools/arrow_tool.hpp"
#include "io/scene_file.hpp"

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

// A fresh directory for one test's scene files.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const char* name)
      : path(std::filesystem::temp_directory_path() / (std::string(name) + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// The document with every revision zeroed: a loaded scene gets fresh revisions (they
// belong to the editing history), everything else must come back as it was.
Document without_revisions(Document d) {
  for_each_collection(d, [](std::string_view, auto& collection) {
    using T = typename std::remove_cvref_t<decltype(collection)>::value_type;
    if constexpr (RevisedElement<T>)
      for (T& x : collection) x.revision = 0;
  });
  d.revision = 0;
  return d;
}

// A story with every kind of motion: a bacterium wandering (by default), a white cell on
// an arrow from the start, an event recorded at 2 s, and a red cell on an arrow attached
// to that event.
void make_story(Table& t) {
  t.paint_cell({0.3f, 0.5f}, "bacterium");
  t.paint_cell({0.6f, 0.4f}, "white_cell");
  t.paint_cell({0.5f, 0.7f}, "red_cell");
  ASSERT_EQ(t.ed.document().shapes.size(), 3u);
  ASSERT_TRUE(t.act("tool.arrow"));
  t.draw({{0.6f, 0.4f}, {0.65f, 0.45f}, {0.7f, 0.5f}, {0.72f, 0.58f}}, {t.now, t.now + 0.7, t.now + 1.5, t.now + 2.5});
  ASSERT_TRUE(t.act("timeline.play"));
  t.run(2.0);
  ASSERT_TRUE(t.act("timeline.pause"));
  ASSERT_TRUE(t.act("timeline.add_event"));
  // The red cell has not moved: an arrow drawn on it now starts at the event, attached to it.
  t.draw({{0.5f, 0.7f}, {0.45f, 0.65f}, {0.4f, 0.68f}}, {t.now, t.now + 0.4, t.now + 1.2});
  const Document& d = t.ed.document();
  ASSERT_EQ(d.trajectories.size(), 2u);
  ASSERT_EQ(d.events.size(), 1u);
  ASSERT_EQ(d.motions.size(), 1u);
  ASSERT_EQ(d.trajectories[1].event, d.events[0].id);
  ASSERT_TRUE(t.act("timeline.play"));
  t.run(1.5);
  ASSERT_TRUE(t.act("timeline.pause"));
}

const std::int64_t kSteps[] = {0, 1, 60, 119, 120, 121, 150, 210, 299, 480};

std::vector<StoryState> states_at_steps(Table& t) {
  std::vector<StoryState> out;
  for (const std::int64_t step : kSteps) {
    EXPECT_TRUE(t.act("timeline.seek", std::to_string(double(step) * kSimStep)));
    EXPECT_EQ(t.ed.timeline().step(), step);
    out.push_back(t.ed.story_state());
  }
  return out;
}

TEST(StoryScene, SavedClearedAndLoadedTheStoryPlaysTheSameBitForBit) {
  const TempDir dir("bs_story_scene_test");
  const std::string path = (dir.path / "story.json").string();
  Table t;
  make_story(t);
  const std::int64_t playhead = t.ed.timeline().step();
  const StoryState at_playhead = t.ed.story_state();
  const Document before = t.ed.document();
  const std::vector<StoryState> expected = states_at_steps(t);
  // The story moves: the states differ from rest and from one step to the next.
  EXPECT_NE(expected[3], expected[6]);
  EXPECT_NE(expected[7], expected[8]);
  std::size_t moving = 0;
  for (const auto& [ref, s] : expected.back().elements) moving += s.offset != glm::vec3(0.0f);
  EXPECT_EQ(moving, 3u);

  t.act("timeline.seek", std::to_string(double(playhead) * kSimStep));
  ASSERT_TRUE(t.act("scene.save", path));
  ASSERT_TRUE(t.act("edit.clear"));
  EXPECT_TRUE(t.ed.document().empty());
  EXPECT_TRUE(t.ed.story_state().elements.empty());
  ASSERT_TRUE(t.act("scene.load", path));

  // The story came back whole (revisions are the editor's own), and the player was
  // handed it: at the playhead and at every step it is what it was, bit for bit.
  EXPECT_EQ(without_revisions(t.ed.document()), without_revisions(before));
  EXPECT_EQ(t.ed.timeline().step(), playhead);
  EXPECT_EQ(t.ed.story_state(), at_playhead);
  EXPECT_EQ(states_at_steps(t), expected);
  // And played rather than sought.
  t.act("timeline.seek", "0");
  t.act("timeline.play");
  t.run(double(kSteps[7]) * kSimStep);
  EXPECT_EQ(t.ed.story_state(), expected[7]);
}

TEST(StoryScene, RemovingAnEventRemovesItsArrowsAndTheSceneStillSaves) {
  const TempDir dir("bs_story_event_test");
  Table t;
  make_story(t);
  const std::uint32_t event = t.ed.document().events[0].id;
  ASSERT_TRUE(t.act("timeline.remove_event", std::to_string(event)));
  ASSERT_EQ(t.ed.document().trajectories.size(), 1u);  // the attached one went with it
  EXPECT_EQ(t.ed.document().trajectories[0].event, 0u);
  const std::string path = (dir.path / "without.json").string();
  ASSERT_TRUE(t.act("scene.save", path));
  auto saved = load_document(path);
  ASSERT_TRUE(saved.has_value()) << saved.error();
  EXPECT_TRUE(saved->events.empty());
  EXPECT_EQ(saved->trajectories.size(), 1u);
  // Undo brings both back.
  ASSERT_TRUE(t.act("edit.undo"));
  EXPECT_EQ(t.ed.document().events.size(), 1u);
  EXPECT_EQ(t.ed.document().trajectories.size(), 2u);
}

TEST(StoryScene, ARefusedSceneLeavesTheStoryAsItWas) {
  const TempDir dir("bs_story_refused_test");
  Table t;
  make_story(t);
  const std::string good = (dir.path / "good.json").string();
  ASSERT_TRUE(t.act("scene.save", good));
  // The same scene with an arrow attached to an event that is not in it.
  std::ifstream in(good);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Document doc = *parse_document(text, "good.json");
  doc.trajectories[1].event = 77;
  const std::string bad = (dir.path / "bad.json").string();
  std::ofstream(bad) << serialize_document(doc);
  const Document before = t.ed.document();
  const StoryState state = t.ed.story_state();
  EXPECT_FALSE(t.act("scene.load", bad));
  EXPECT_EQ(t.ed.document(), before);
  EXPECT_EQ(t.ed.story_state(), state);
}

}  // namespace
}  // namespace bs
