// The story player: seeking is exact (the same bits as playing there), fast (bounded by
// snapshots), and events' recorded states are restored exactly.
#include "story/story_player.hpp"

#include <gtest/gtest.h>

#include "core/sim_clock.hpp"

namespace bs {
namespace {

struct Story {
  std::vector<RandomMotion> motions;
  std::vector<Trajectory> trajectories;
  std::vector<StoryEvent> events;

  std::vector<anim::SimElement> elements() const {
    std::vector<anim::SimElement> out;
    for (std::uint32_t i = 0; i < motions.size(); ++i) {
      anim::SimElement e;
      e.ref = {i + 1, 0, 0};
      e.rest_centre = {float(i) * 10.0f, 0, 0};
      e.radius = 1.0f;
      e.motion = &motions[i];
      for (const Trajectory& t : trajectories)
        if (t.element == e.ref) e.trajectories.push_back({&t, t.start});
      out.push_back(e);
    }
    return out;
  }
};

Story make_story() {
  Story s;
  for (int i = 0; i < 5; ++i) {
    RandomMotion m;
    m.shape = std::uint32_t(i + 1);
    m.speed = 3.0f + float(i);
    m.range = 15.0f;
    m.seed = 11 + std::uint64_t(i);
    s.motions.push_back(m);
  }
  Trajectory t;
  t.id = 1;
  t.element = {2, 0, 0};
  t.start = 90;
  t.samples = {{0.0, {0, 0, 0}}, {1.0, {20, 0, 0}}, {3.0, {20, 30, 0}}};
  s.trajectories.push_back(t);
  return s;
}

TEST(StoryPlayer, SeekingGivesTheSameStatesAsPlaying) {
  const Story s = make_story();
  StoryPlayer played(kSimStep);
  played.set_scene(s.elements(), s.events, 1);
  std::vector<StoryState> at;
  for (std::int64_t k = 0; k <= 1200; ++k) {
    const StoryState& st = played.state_at(k);
    if (k % 97 == 0) at.push_back(st);
  }
  StoryPlayer seeking(kSimStep);
  seeking.set_scene(s.elements(), s.events, 1);
  // Jump around: forward far, back, forward a little.
  for (int round = 0; round < 3; ++round)
    for (std::size_t i = at.size(); i-- > 0;) {
      const std::size_t j = (i * 7 + std::size_t(round)) % at.size();
      EXPECT_EQ(seeking.state_at(at[j].step), at[j]) << "step " << at[j].step;
    }
  // Seeking back costs at most a snapshot interval per element.
  const auto before = seeking.steps_simulated();
  seeking.state_at(1200);
  seeking.state_at(1000);
  EXPECT_LE(seeking.steps_simulated() - before, std::uint64_t(2 * StoryPlayer::kSnapshotSteps * 5));
}

TEST(StoryPlayer, ARecordedEventIsRestoredExactlyAndWinsOverTheSimulation) {
  Story s = make_story();
  StoryPlayer p(kSimStep);
  p.set_scene(s.elements(), s.events, 1);
  // Record the state at 5 s as an event, then place the element elsewhere in it.
  StoryEvent ev;
  ev.id = 1;
  ev.step = 300;
  ev.recorded = p.state_at(300);
  ev.recorded.elements[0].second.wander = {1, 2, 3};
  s.events.push_back(ev);
  StoryPlayer q(kSimStep);
  q.set_scene(s.elements(), s.events, 2);
  EXPECT_EQ(q.state_at(300).elements[0].second.wander, glm::vec3(1, 2, 3));
  const StoryState after = q.state_at(420);
  q.state_at(0);
  EXPECT_EQ(q.state_at(300).elements[0].second.wander, glm::vec3(1, 2, 3));
  EXPECT_EQ(q.state_at(420), after);
  // Elements the event did not change go on as before it.
  EXPECT_EQ(q.state_at(299).elements[1], p.state_at(299).elements[1]);
}

TEST(StoryPlayer, TheTrajectoryMovesItsElementOnTime) {
  const Story s = make_story();
  StoryPlayer p(kSimStep);
  p.set_scene(s.elements(), s.events, 1);
  const ElementState& a = p.state_at(90).elements[1].second;
  const glm::vec3 before = a.offset - a.wander;
  EXPECT_EQ(before, glm::vec3(0.0f));
  const ElementState& b = p.state_at(150).elements[1].second;
  EXPECT_NEAR((b.offset - b.wander).x, 20.0f, 1e-4f);
  const ElementState& c = p.state_at(1000).elements[1].second;
  EXPECT_NEAR((c.offset - c.wander).y, 30.0f, 1e-4f);
}

TEST(StoryPlayer, ANewKeyDropsTheSnapshots) {
  const Story s = make_story();
  StoryPlayer p(kSimStep);
  p.set_scene(s.elements(), s.events, 1);
  p.state_at(600);
  EXPECT_GT(p.snapshot_count(), 4u);
  p.set_scene(s.elements(), s.events, 2);
  EXPECT_EQ(p.snapshot_count(), 1u);  // step 0
  EXPECT_EQ(p.current().step, 0);
}

}  // namespace
}  // namespace bs
