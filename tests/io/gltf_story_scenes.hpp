#pragma once
// Stories to export, for the glTF story tests and the validator's sample:
//  - HandStory: story elements made by hand (no painting), so that every part of an
//    element's state is exercised: an arrowed cell that an event turns and shrinks, a
//    later one hides and a third shows again turned the other way; a still vessel; a
//    wandering bacterium and two clones of it (each its own element) from a filling.
//  - build_editor_story: made with the editor's own tools as a person would: a painted
//    cell with an arrow, a bacterium on its own (bacteria wander), a vessel with bacteria
//    painted in it and filled, its clones wandering too.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/sim_clock.hpp"
#include "derive/fill_service.hpp"
#include "edit/editor.hpp"
#include "io/gltf_test_util.hpp"
#include "io/scene_export.hpp"

namespace bs::gltf_test {

struct HandStory {
  Document doc;
  std::vector<TriMesh> meshes;  // by shape id - 1
  std::vector<FillGeometry> fills;
  std::vector<anim::SimElement> elements;  // sorted by ref; point into doc

  SceneGeometry geometry() const {
    return {[this](std::uint32_t id) { return id >= 1 && id <= meshes.size() ? &meshes[id - 1] : nullptr; }, {}, fills,
            elements};
  }
};

// `moving` false: the same elements with no behaviour and no event (a still story).
inline std::unique_ptr<HandStory> make_hand_story(bool moving = true) {
  auto s = std::make_unique<HandStory>();
  Document& d = s->doc;
  struct Made {
    ShapeCategory category;
    glm::vec3 centre;
    float radius;
  };
  const Made made[] = {{ShapeCategory::white_cell, {10, 5, 0}, 6.0f},
                       {ShapeCategory::vessel, {0, 0, 0}, 40.0f},
                       {ShapeCategory::bacterium, {-15, 0, 3}, 3.0f}};
  for (std::uint32_t i = 0; i < 3; ++i) {
    Shape shape;
    shape.id = i + 1;
    shape.category = made[i].category;
    shape.color = category_info(made[i].category).color;
    d.shapes.push_back(shape);
    s->meshes.push_back(sphere(made[i].radius, 8, 12, made[i].centre));
  }
  d.next_shape_id = 4;
  if (moving) {
    Trajectory t;
    t.id = 1;
    t.element = {1, 0, 0};
    t.start = 12;
    t.samples = {{0.0, {0, 0, 0}}, {1.0, {30, 0, 0}}, {2.5, {30, 20, -10}}};
    d.trajectories.push_back(t);
    RandomMotion m;
    m.id = 1;
    m.shape = 3;
    m.speed = 6.0f;
    m.range = 25.0f;
    m.seed = 7;
    d.motions.push_back(m);
    // Events record whole states: the cell turned and shrunk, then hidden (still turned),
    // then shown again turned the other way and grown.
    auto event = [&](std::uint32_t id, std::int64_t step, glm::quat rotation, float scale, bool visible) {
      StoryEvent e;
      e.id = id;
      e.step = step;
      ElementState st;
      st.rotation = rotation;
      st.scale = scale;
      st.visible = visible;
      e.recorded.step = step;
      e.recorded.elements.push_back({{1, 0, 0}, st});
      d.events.push_back(e);
    };
    const glm::quat turned = glm::angleAxis(1.0f, glm::normalize(glm::vec3(0, 1, 1)));
    event(1, 90, turned, 0.6f, true);
    event(3, 200, glm::angleAxis(-2.5f, glm::vec3(1, 0, 0)), 1.3f, true);
    event(2, 150, turned, 0.6f, false);  // out of step order on purpose
  }
  FillGeometry fill;
  fill.id = 1;
  fill.elements = {3};
  const glm::vec3 src = made[2].centre;
  for (const glm::mat4& model : {glm::translate(glm::mat4(1.0f), {20, -10, 0}) * glm::mat4_cast(glm::angleAxis(0.8f, glm::vec3(0, 0, 1))),
                                 glm::translate(glm::mat4(1.0f), {-5, 12, 4}) *
                                     glm::mat4_cast(glm::angleAxis(2.0f, glm::normalize(glm::vec3(1, 1, 0))))})
    fill.clones.push_back({3, model, 0});
  s->fills.push_back(fill);

  auto element = [&](ElementRef ref, glm::vec3 centre, float radius) {
    anim::SimElement e;
    e.ref = ref;
    e.rest_centre = centre;
    e.radius = radius;
    if (moving && ref.shape == 3) e.motion = &d.motions[0];
    if (moving && ref == ElementRef{1, 0, 0}) e.trajectories.push_back({&d.trajectories[0], d.trajectories[0].start});
    s->elements.push_back(e);
  };
  for (std::uint32_t i = 0; i < 3; ++i) element({i + 1, 0, 0}, made[i].centre, made[i].radius);
  for (std::uint32_t k = 0; k < 2; ++k)
    element({3, 1, k}, glm::vec3(s->fills[0].clones[k].model * glm::vec4(src, 1.0f)), made[2].radius);
  return s;
}

inline PointerEvent story_pen(PointerPhase phase, glm::vec2 pos, double t, float pressure = 0.6f) {
  PointerEvent e;
  e.source = PointerSource::pen;
  e.phase = phase;
  e.pos = pos;
  e.pressure = pressure;
  e.time = t;
  return e;
}

// A stroke from a to b of n samples over `seconds` of pen time starting at `now`.
inline void story_stroke(Editor& ed, double now, glm::vec2 a, glm::vec2 b, int n, float pressure,
                         double seconds = 0.0) {
  for (int i = 0; i < n; ++i) {
    const float u = float(i) / float(n - 1);
    const auto phase = i == 0 ? PointerPhase::down : i == n - 1 ? PointerPhase::up : PointerPhase::move;
    ed.apply(story_pen(phase, a + u * (b - a), now + seconds * u, pressure));
  }
}

inline void story_run(Editor& ed, double& now, double seconds) {
  for (int i = 0; i < int(std::lround(seconds * kSimHz)); ++i) {
    ed.step(now, kSimStep);
    now += kSimStep;
  }
}

inline void build_editor_story(Editor& ed) {
  ed.set_view_aspect(1.6f);
  double now = 0.0;
  auto act = [&](const char* name, const char* value = "") { return ed.apply(ActionEvent{name, value, now}); };
  // A vessel across the lower half, two bacteria painted in it, filled.
  act("tool.brush");
  act("shape.category", "vessel");
  for (float off : {-0.04f, 0.0f, 0.04f}) story_stroke(ed, now, {0.15f, 0.65f + off}, {0.85f, 0.65f + off}, 40, 0.9f);
  story_run(ed, now, 1.0);
  act("shape.category", "bacterium");
  for (float x : {0.3f, 0.4f}) {  // 0.1 apart: the filling repeats them along the vessel
    story_stroke(ed, now, {x, 0.65f}, {x + 0.004f, 0.65f}, 4, 0.5f);
    story_run(ed, now, 1.0);
  }
  act("tool.fill");
  story_stroke(ed, now, {0.75f, 0.65f}, {0.75f, 0.65f}, 2, 0.6f);
  act("fill.run");
  story_run(ed, now, 0.1);
  // A white cell above it with an arrow drawn from it in 1.5 s.
  act("tool.brush");
  act("shape.category", "white_cell");
  story_stroke(ed, now, {0.3f, 0.3f}, {0.304f, 0.3f}, 4, 0.6f);
  story_run(ed, now, 1.0);
  act("tool.arrow");
  story_stroke(ed, now, {0.3f, 0.3f}, {0.55f, 0.22f}, 30, 0.6f, 1.5);
  story_run(ed, now, 0.1);
  // A bacterium on its own: it wanders about where it was painted.
  act("tool.brush");
  act("shape.category", "bacterium");
  story_stroke(ed, now, {0.75f, 0.3f}, {0.754f, 0.3f}, 4, 0.5f);
  story_run(ed, now, 1.0);
}

}  // namespace bs::gltf_test
