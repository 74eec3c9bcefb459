// Elements carried by a flow, stepped together for ten simulated minutes in four vessels
// (straight, a U in one plane, an S painted from two views, a Y): nothing leaves the
// container (the field at points all over each element's surface), nothing overlaps beyond
// a small tolerance, every element goes round and round through the wrap; the speed
// across a tube is the sketched profile; the paper's view-direction rule would stall in the
// U; the same bits on every run and on 1 or 4 threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/flow_placement.hpp"
#include "anim/flow_system.hpp"
#include "core/job_pool.hpp"
#include "core/sim_clock.hpp"
#include "flow_test_vessels.hpp"

namespace bs::anim {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct FlowRun {
  std::shared_ptr<const VesselCoordinates> vessel;
  std::unique_ptr<FlowSystem> system;
  std::vector<FlowElement> elements;
  std::vector<FlowBody> bodies;
  std::int64_t step = 0;

  FlowRun(const test::TestVessel& v, std::size_t count, float radius, FlowSketch sketch, FlowSettings settings = {}) {
    vessel = std::make_shared<const VesselCoordinates>(v.skeleton, &v.field, 1.0f);
    system = std::make_unique<FlowSystem>(vessel, sketch, settings);
    const std::vector<glm::vec3> at = place_in_container(v.field, 1.0f, count, radius, 7);
    for (std::size_t i = 0; i < at.size(); ++i) {
      elements.push_back({ElementRef{2, 1, std::uint32_t(i)}, radius, nullptr, false});
      bodies.push_back(system->body_at(at[i], radius));
    }
  }
  void advance(JobPool* pool = nullptr) { system->step(elements, bodies, step++, kSimStep, pool); }
};

FlowSketch sketch_of(const test::TestVessel& v, float speed, SpeedProfile profile) {
  FlowSketch s;
  s.point = v.sketch_point;
  s.direction = v.sketch_direction;
  s.max_speed = speed;
  s.profile = profile;
  return s;
}

// The lowest field value minus the iso-value at points all over every element's surface.
float worst_surface(const FlowRun& r, const Field& field, const std::vector<glm::vec3>& dirs) {
  float worst = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    for (const glm::vec3& d : dirs)
      worst = std::min(worst, field.value(r.bodies[i].position + r.elements[i].radius * d) - 1.0f);
  return worst;
}

// The deepest overlap of two elements, relative to the smaller radius.
float worst_overlap(const FlowRun& r) {
  float worst = 0.0f;
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    for (std::size_t j = i + 1; j < r.bodies.size(); ++j) {
      const float gap = glm::length(r.bodies[i].position - r.bodies[j].position) - r.elements[i].radius -
                        r.elements[j].radius;
      worst = std::max(worst, -gap / std::min(r.elements[i].radius, r.elements[j].radius));
    }
  return worst;
}

struct VesselCase {
  const char* name;
  test::TestVessel (*make)();
  std::size_t count;
};

test::TestVessel make_straight() { return test::straight_vessel(); }
test::TestVessel make_u() { return test::u_vessel(); }
test::TestVessel make_s() { return test::s_two_view_vessel(); }
test::TestVessel make_y() { return test::y_vessel(); }

class TenMinutes : public ::testing::TestWithParam<VesselCase> {};

TEST_P(TenMinutes, NothingEscapesNothingOverlapsAndEveryElementComesRound) {
  const VesselCase c = GetParam();
  const test::TestVessel v = c.make();
  FlowRun r(v, c.count, 1.2f, sketch_of(v, 10.0f, SpeedProfile::parabolic(0.3f)));
  ASSERT_EQ(r.bodies.size(), c.count);
  for (const FlowBody& b : r.bodies) ASSERT_TRUE(b.contained);
  const std::vector<glm::vec3> dirs = test::sphere_directions(64);
  const std::int64_t steps = 10 * 60 * std::int64_t(kSimHz);
  float surface = std::numeric_limits<float>::max(), overlap = 0.0f;
  std::size_t visible_min = r.bodies.size();
  for (std::int64_t k = 0; k < steps; ++k) {
    r.advance();
    overlap = std::max(overlap, worst_overlap(r));
    if (k % 15 == 0) surface = std::min(surface, worst_surface(r, v.field, dirs));
    std::size_t visible = 0;
    for (const FlowBody& b : r.bodies) visible += b.opacity > 0.0f;
    visible_min = std::min(visible_min, visible);
  }
  EXPECT_GE(surface, 0.0f) << c.name << ": an element's surface left the container";
  EXPECT_LE(overlap, 0.05f) << c.name;
  ASSERT_EQ(r.bodies.size(), c.count);
  std::uint32_t fewest = std::numeric_limits<std::uint32_t>::max();
  for (const FlowBody& b : r.bodies) {
    EXPECT_TRUE(b.contained);
    EXPECT_TRUE(finite(b.position) && finite(b.velocity));
    fewest = std::min(fewest, b.wraps);
  }
  // Every element went the whole length and round again many times (the shortest lap, the
  // straight tube's or a child of the Y, takes ~12-20 s at these speeds).
  EXPECT_GE(fewest, 8u) << c.name;
  // Only those at the seam are faded: most are seen at every moment.
  EXPECT_GE(visible_min, c.count * 3 / 4) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Vessels, TenMinutes,
                         ::testing::Values(VesselCase{"straight", make_straight, 40}, VesselCase{"u", make_u, 60},
                                           VesselCase{"s_two_views", make_s, 70}, VesselCase{"y", make_y, 60}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(FlowSystem, SpeedAcrossAStraightTubeFollowsTheSketchedProfile) {
  const test::TestVessel v = test::straight_vessel(200.0f);
  const SpeedProfile profile = SpeedProfile::from_samples(std::vector<float>{1.0f, 0.95f, 0.8f, 0.55f, 0.2f});
  FlowSketch sk = sketch_of(v, 8.0f, profile);
  FlowRun r(v, 0, 0.5f, sk);
  // Small elements far apart at depths 0 .. 0.8, so no collision disturbs them.
  const float depths[] = {0.0f, 0.2f, 0.4f, 0.6f, 0.8f};
  for (int k = 0; k < 5; ++k) {
    const float d = depths[k] * 5.0f;
    const glm::vec3 p(20.0f + 10.0f * float(k), d * std::cos(1.3f * float(k)), d * std::sin(1.3f * float(k)));
    r.elements.push_back({ElementRef{3, 0, 0}, 0.5f, nullptr, false});
    r.elements.back().ref.clone = std::uint32_t(k);
    r.bodies.push_back(r.system->body_at(p, 0.5f));
  }
  for (int k = 0; k < 120; ++k) r.advance();  // two seconds: friction has long settled them
  std::vector<glm::vec3> start;
  for (const FlowBody& b : r.bodies) start.push_back(b.position);
  for (int k = 0; k < 600; ++k) r.advance();
  float previous = std::numeric_limits<float>::max();
  for (int k = 0; k < 5; ++k) {
    const FlowBody& b = r.bodies[k];
    ASSERT_EQ(b.wraps, 0u);
    const float speed = (b.position.x - start[k].x) / 10.0f;
    const float depth = std::hypot(b.position.y, b.position.z) / 5.0f;  // geometric, not the field's
    EXPECT_NEAR(depth, depths[k], 0.01f);                                // no drift across the tube
    EXPECT_NEAR(speed, 8.0f * profile.at(depth), 0.1f * 8.0f * profile.at(depth)) << "depth " << depth;
    EXPECT_LT(speed, previous);  // fastest on the axis, slower toward the wall
    previous = speed;
  }
}

TEST(FlowSystem, InTheUTheViewDirectionRuleStallsWhereTheSkeletonFlowGoesRound) {
  const test::TestVessel v = test::u_vessel();
  const VesselCoordinates vc(v.skeleton, &v.field, 1.0f);
  const FlowField flow(vc, sketch_of(v, 10.0f, {}));
  const ToroidalWrap wrap(flow);
  // A point advected from the inlet along the field for a minute; the paper's rule takes
  // the direction along the iso-lines from the sign of tangent . (sketched direction).
  auto ride = [&](bool view_rule) {
    glm::vec3 x(5, 0, 0);
    for (int k = 0; k < 60 * 60; ++k) {
      const VesselPoint at = vc.locate(x);
      glm::vec3 u = flow.velocity(at, vc.depth(x, at));
      if (view_rule) {
        const glm::vec3 t = at.frame.tangent;
        u = glm::length(u) * (glm::dot(t, v.sketch_direction) >= 0.0f ? t : -t);
      }
      x += float(kSimStep) * u;
      if (wrap.to_outlet(x, vc.locate(x)) <= 0.0f) return true;  // reached the far end
    }
    return false;
  };
  EXPECT_TRUE(ride(false));
  EXPECT_FALSE(ride(true));
}

TEST(FlowSystem, AtTheYElementsShareTheChildrenAndComeBackByTheTrunk) {
  const test::TestVessel v = test::y_vessel();
  FlowRun r(v, 60, 1.2f, sketch_of(v, 10.0f, SpeedProfile::parabolic(0.3f)));
  const std::int64_t steps = 3 * 60 * std::int64_t(kSimHz);
  std::size_t up = 0, down = 0;
  for (std::int64_t k = 0; k < steps; ++k) {
    std::vector<float> y_before;
    for (const FlowBody& b : r.bodies) y_before.push_back(b.position.y);
    std::vector<std::uint32_t> w_before;
    for (const FlowBody& b : r.bodies) w_before.push_back(b.wraps);
    r.advance();
    for (std::size_t i = 0; i < r.bodies.size(); ++i)
      if (r.bodies[i].wraps != w_before[i]) {
        (y_before[i] > 0.0f ? up : down) += 1;
        EXPECT_LT(r.bodies[i].position.x, 3.0f);  // re-entered at the trunk's end
      }
  }
  const double total = double(up + down);
  ASSERT_GT(total, 200.0);
  // Equal children: about half each way.
  EXPECT_NEAR(double(up) / total, 0.5, 0.15);
}

TEST(FlowSystem, SameBitsOnEveryRunAndOnOneOrFourThreads) {
  const test::TestVessel v = test::s_two_view_vessel();
  const FlowSketch sk = sketch_of(v, 12.0f, SpeedProfile::parabolic(0.2f));
  RandomMotion swim;
  swim.speed = 3.0f;
  swim.seed = 5;
  auto run = [&](JobPool* pool) {
    FlowRun r(v, 70, 1.2f, sk);
    for (std::size_t i = 0; i < r.elements.size(); i += 3) r.elements[i].motion = &swim;
    for (int k = 0; k < 900; ++k) r.advance(pool);
    return r.bodies;
  };
  JobPool one(1), four(4);
  const std::vector<FlowBody> a = run(nullptr), b = run(nullptr), c = run(&one), d = run(&four);
  ASSERT_EQ(a.size(), 70u);
  EXPECT_TRUE(a == b);
  EXPECT_TRUE(a == c);
  EXPECT_TRUE(a == d);
  std::uint32_t wraps = 0;
  for (const FlowBody& body : a) wraps += body.wraps;
  EXPECT_GT(wraps, 0u);  // the comparison covered the wrap too
}

TEST(FlowSystem, RandomMotionSwimsRelativeToTheMediumAndStaysInside) {
  const test::TestVessel v = test::straight_vessel(200.0f);
  FlowRun r(v, 30, 1.0f, sketch_of(v, 6.0f, {}));
  RandomMotion m;
  m.speed = 4.0f;
  m.seed = 11;
  for (FlowElement& e : r.elements) e.motion = &m;
  const std::vector<glm::vec3> dirs = test::sphere_directions(48);
  double lateral = 0.0, axial = 0.0;
  std::size_t samples = 0;
  float surface = std::numeric_limits<float>::max();
  for (int k = 0; k < 60 * 60; ++k) {
    r.advance();
    for (const FlowBody& b : r.bodies) {
      axial += b.velocity.x;
      lateral += std::hypot(b.velocity.y, b.velocity.z);
      ++samples;
    }
    if (k % 10 == 0) surface = std::min(surface, worst_surface(r, v.field, dirs));
  }
  EXPECT_GE(surface, 0.0f);
  // Carried at the flow's speed on average, wandering across it.
  EXPECT_NEAR(axial / double(samples), 6.0, 1.0);
  EXPECT_GT(lateral / double(samples), 0.5);
}

TEST(FlowSystem, AKinematicElementPushesTheOthersAndIsNotPushed) {
  const test::TestVessel v = test::straight_vessel(120.0f);
  FlowRun r(v, 0, 1.0f, sketch_of(v, 0.0f, {}));  // still medium
  r.elements.push_back({ElementRef{9, 0, 0}, 2.0f, nullptr, true});
  r.bodies.push_back(r.system->body_at({20, 0, 0}, 2.0f));
  for (int k = 0; k < 5; ++k) {
    r.elements.push_back({ElementRef{9, 1, std::uint32_t(k)}, 1.0f, nullptr, false});
    r.bodies.push_back(r.system->body_at({40.0f + 6.0f * float(k), 0.3f * float(k % 3) - 0.3f, 0.0f}, 1.0f));
  }
  for (int k = 0; k < 360; ++k) {
    r.bodies[0].position.x += 10.0f * float(kSimStep);  // the caller moves it: 20 -> 80
    const glm::vec3 set = r.bodies[0].position;
    r.advance();
    ASSERT_EQ(r.bodies[0].position, set);
    EXPECT_LE(worst_overlap(r), 0.05f);
  }
  for (std::size_t i = 1; i < r.bodies.size(); ++i) {
    // Pushed aside or ahead, never through it, and still inside.
    EXPECT_GE(glm::length(r.bodies[i].position - r.bodies[0].position), 3.0f * 0.95f);
    EXPECT_GT(v.field.value(r.bodies[i].position), 1.0f);
  }
}

TEST(FlowSystem, BadInputNeverCrashesNorSpreadsNaN) {
  const test::TestVessel v = test::u_vessel();
  FlowRun r(v, 10, 1.0f, sketch_of(v, 10.0f, {}));
  r.bodies[3].position.x = std::numeric_limits<float>::quiet_NaN();
  r.elements[5].radius = -1.0f;
  r.elements[6].radius = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 120; ++k) r.advance();
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    if (i != 3) {
      EXPECT_TRUE(finite(r.bodies[i].position)) << i;
    }
  // No skeleton, no field: nothing moves, nothing breaks.
  FlowSystem empty(std::make_shared<const VesselCoordinates>(), FlowSketch{});
  std::vector<FlowElement> e{{ElementRef{}, 1.0f, nullptr, false}};
  std::vector<FlowBody> b{empty.body_at({1, 2, 3}, 1.0f)};
  empty.step(e, b, 0, kSimStep);
  EXPECT_EQ(b[0].position, glm::vec3(1, 2, 3));
  empty.step(e, b, 1, std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(b[0].position, glm::vec3(1, 2, 3));
}

}  // namespace
}  // namespace bs::anim
