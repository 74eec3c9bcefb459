// Behaviours of the animation core: trajectories keep the drawing's timing, random motion
// is seeded per element, bounded, and stays inside its container.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/random_walk.hpp"
#include "anim/simulation.hpp"
#include "anim/trajectory.hpp"
#include "core/sim_clock.hpp"
#include "implicit/field.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs::anim {
namespace {

Trajectory line(std::vector<TrajectorySample> s) {
  Trajectory t;
  t.id = 1;
  t.samples = std::move(s);
  return t;
}

TEST(Trajectory, InterpolatesInDrawingTimeAndHoldsTheEnd) {
  // Drawn fast (10 units in 0.5 s) then slow (10 more in 2 s).
  const Trajectory t = line({{0.0, {0, 0, 0}}, {0.5, {10, 0, 0}}, {2.5, {20, 0, 0}}});
  EXPECT_EQ(trajectory_displacement(t, -1.0), glm::vec3(0.0f));
  EXPECT_EQ(trajectory_displacement(t, 0.0), glm::vec3(0.0f));
  EXPECT_NEAR(trajectory_displacement(t, 0.25).x, 5.0f, 1e-5f);
  EXPECT_NEAR(trajectory_displacement(t, 0.5).x, 10.0f, 1e-5f);
  EXPECT_NEAR(trajectory_displacement(t, 1.5).x, 15.0f, 1e-5f);
  EXPECT_EQ(trajectory_displacement(t, 2.5), glm::vec3(20, 0, 0));
  EXPECT_EQ(trajectory_displacement(t, 100.0), glm::vec3(20, 0, 0));
  EXPECT_EQ(trajectory_displacement(Trajectory{}, 1.0), glm::vec3(0.0f));
}

TEST(Trajectory, FastThenSlowDrawingMovesFastThenSlow) {
  const Trajectory t = line({{0.0, {0, 0, 0}}, {0.5, {10, 0, 0}}, {2.5, {20, 0, 0}}});
  SimElement e;
  e.trajectories.push_back({&t, 60});  // starts at 1 s
  // Per-step speed in the first half second of the motion is 4x that of the rest.
  const float fast = trajectory_offset(e, 60 + 11, kSimStep).x - trajectory_offset(e, 60 + 10, kSimStep).x;
  const float slow = trajectory_offset(e, 60 + 91, kSimStep).x - trajectory_offset(e, 60 + 90, kSimStep).x;
  EXPECT_NEAR(fast / slow, 4.0f, 1e-3f);
  EXPECT_EQ(trajectory_offset(e, 60, kSimStep), glm::vec3(0.0f));  // not yet started
  // Positions at the simulation steps are the drawing samples.
  EXPECT_NEAR(trajectory_offset(e, 60 + 30, kSimStep).x, 10.0f, 1e-4f);
  EXPECT_NEAR(trajectory_offset(e, 60 + 150, kSimStep).x, 20.0f, 1e-4f);
}

TEST(RandomWalk, NoiseIsKeyedByElementAndStepNotByCallOrder) {
  const ElementRef a{3, 0, 0}, b{3, 2, 7};
  const glm::vec3 a5 = walk_noise(9, a, 5);
  walk_noise(9, b, 5);
  walk_noise(9, a, 6);
  EXPECT_EQ(walk_noise(9, a, 5), a5);
  EXPECT_NE(walk_noise(9, b, 5), a5);
  EXPECT_NE(walk_noise(10, a, 5), a5);
  // Close to standard normal per axis.
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const glm::vec3 x = walk_noise(1, a, k);
    for (int i = 0; i < 3; ++i) sum += x[i], sum2 += double(x[i]) * x[i];
  }
  EXPECT_NEAR(sum / (3 * n), 0.0, 0.02);
  EXPECT_NEAR(sum2 / (3 * n), 1.0, 0.03);
}

TEST(RandomWalk, MeanSpeedIsTheParameterAndItStaysInRangeForTenMinutes) {
  RandomMotion m;
  m.speed = 5.0f;
  m.range = 20.0f;
  m.seed = 77;
  ElementState s;
  double speed_sum = 0;
  const std::int64_t steps = 10 * 60 * 60;
  for (std::int64_t k = 0; k < steps; ++k) {
    random_walk_step(s, m, {1, 0, 0}, k, kSimStep, {});
    ASSERT_LE(glm::length(s.wander), m.range + 1e-3f) << "step " << k;
    speed_sum += glm::length(s.velocity);
  }
  EXPECT_NEAR(speed_sum / double(steps), m.speed, 0.1 * m.speed);
}

TEST(RandomWalk, StaysInsideItsContainerForTenMinutes) {
  // A tube of radius 10 along x, from -60 to 60; a cell of radius 2 wanders inside.
  Field tube;
  ASSERT_TRUE(tube.add_segment({-60, 0, 0}, {60, 0, 0}, 10.0f, 10.0f));
  const float iso = float(scalis::kIso);
  SimElement e;
  e.ref = {5, 0, 0};
  e.rest_centre = {0, 0, 0};
  e.radius = 2.0f;
  e.container = &tube;
  e.container_iso = iso;
  RandomMotion m;
  m.speed = 6.0f;
  m.seed = 3;
  e.motion = &m;
  ElementState s;
  float max_x = 0;
  for (std::int64_t k = 0; k < 10 * 60 * 60; ++k) {
    step_element(e, s, k, kSimStep);
    const glm::vec3 p = e.rest_centre + s.wander;
    // Inside: the centre is at least the cell's radius (less a small margin for the tube's
    // rounding) from the wall.
    ASSERT_GT(tube.value(p), iso) << "step " << k;
    ASSERT_LE(std::hypot(p.y, p.z), 10.0f - 2.0f + 0.3f) << "step " << k;
    max_x = std::max(max_x, std::abs(p.x));
  }
  EXPECT_GT(max_x, 5.0f);  // it does wander along the tube
}

TEST(Simulation, AnEventSetsTheStateItRecorded) {
  RandomMotion m;
  m.range = 50.0f;
  SimElement e;
  e.ref = {1, 0, 0};
  e.motion = &m;
  StoryEvent ev;
  ev.step = 100;
  ElementState recorded;
  recorded.wander = {7, 8, 9};
  ev.recorded.elements.push_back({e.ref, recorded});
  const StoryEvent* events[] = {&ev};
  const ElementState at = simulate(e, {}, 0, 100, events, kSimStep);
  EXPECT_EQ(at.wander, recorded.wander);
  EXPECT_EQ(at.offset, recorded.wander);
  // After it, the walk goes on from there.
  const ElementState later = simulate(e, {}, 0, 101, events, kSimStep);
  EXPECT_LT(glm::length(later.wander - recorded.wander), 1.0f);
  EXPECT_EQ(simulate(e, at, 100, 101, events, kSimStep), later);
}

}  // namespace
}  // namespace bs::anim
