// The story in the glTF export (io/story_animation.hpp, io/scene_export.hpp): the node
// animation a viewer plays puts every element where the story player does, at every
// simulation step, within the documented key tolerance (and exactly, to float precision,
// at the kept keys); what does not move gets no channel; a still story no animation; the
// export is deterministic; the key reduction keeps its bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

#include "core/rng.hpp"
#include "edit/story_scene.hpp"
#include "io/gltf_animation_reader.hpp"
#include "io/gltf_import.hpp"
#include "io/gltf_story_scenes.hpp"
#include "io/key_reduction.hpp"
#include "io/story_animation.hpp"
#include "story/story_player.hpp"

namespace bs {
namespace {

using gltf_test::AnimationReader;
using gltf_test::ScratchDir;

// ---- key reduction ----------------------------------------------------------------------

// Linear interpolation of the kept keys at every sample; the largest miss.
double worst_miss(const std::vector<double>& y, const std::vector<std::size_t>& keys) {
  double worst = 0.0;
  for (std::size_t j = 0; j + 1 < keys.size(); ++j)
    for (std::size_t k = keys[j]; k <= keys[j + 1]; ++k) {
      const double u = double(k - keys[j]) / double(keys[j + 1] - keys[j]);
      worst = std::max(worst, std::fabs(y[keys[j]] + (y[keys[j + 1]] - y[keys[j]]) * u - y[k]));
    }
  return worst;
}

std::vector<std::size_t> reduce(const std::vector<double>& y, double tolerance) {
  auto miss = [&](std::size_t a, std::size_t b, std::size_t k) {
    const double u = double(k - a) / double(b - a);
    return std::fabs(y[a] + (y[b] - y[a]) * u - y[k]);
  };
  return reduce_keys(y.size(), miss, tolerance);
}

TEST(KeyReduction, StraightAndStillCurvesKeepOnlyTheirEnds) {
  std::vector<double> line, still(500, 3.25);
  for (int k = 0; k < 1000; ++k) line.push_back(0.5 * k - 7.0);
  EXPECT_EQ(reduce(line, 1e-9), (std::vector<std::size_t>{0, 999}));
  EXPECT_EQ(reduce(still, 0.0), (std::vector<std::size_t>{0, 499}));
  // Two straight pieces: the corner and the ends.
  std::vector<double> corner;
  for (int k = 0; k <= 300; ++k) corner.push_back(k < 120 ? 2.0 * k : 240.0 - 0.5 * (k - 120));
  EXPECT_EQ(reduce(corner, 1e-9), (std::vector<std::size_t>{0, 120, 300}));
  EXPECT_EQ(reduce({}, 1.0).size(), 0u);
  EXPECT_EQ(reduce({4.0}, 1.0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(reduce({4.0, 5.0}, 1.0), (std::vector<std::size_t>{0, 1}));
}

TEST(KeyReduction, EverySampleStaysWithinTheToleranceOnVariedCurves) {
  // A smooth wave, a random walk with persistence (like the bacteria's) and white noise.
  Rng rng(99);
  auto uniform = [&] { return rng.uniform(-0.5, 0.5); };
  std::vector<double> wave, walk, noise;
  double v = 0.0, x = 0.0;
  for (int k = 0; k < 3000; ++k) {
    wave.push_back(10.0 * std::sin(0.002 * k) + 2.0 * std::sin(0.007 * k));
    v = 0.98 * v + 0.2 * uniform();
    x += v;
    walk.push_back(x);
    noise.push_back(uniform());
  }
  for (const auto* curve : {&wave, &walk, &noise})
    for (double tol : {1e-3, 1e-2, 0.1}) {
      const auto keys = reduce(*curve, tol);
      ASSERT_GE(keys.size(), 2u);
      EXPECT_EQ(keys.front(), 0u);
      EXPECT_EQ(keys.back(), curve->size() - 1);
      EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()));
      EXPECT_LE(worst_miss(*curve, keys), tol) << "tolerance " << tol;
    }
  // Smooth curves lose most of their samples; a tighter tolerance keeps more.
  EXPECT_LT(reduce(wave, 1e-2).size(), wave.size() / 10);
  EXPECT_LT(reduce(wave, 1e-2).size(), reduce(wave, 1e-3).size());
  EXPECT_LT(reduce(walk, 0.1).size(), walk.size() / 2);
  // Tolerance 0 keeps every sample that is off the line through its neighbours' keys.
  EXPECT_EQ(worst_miss(noise, reduce(noise, 0.0)), 0.0);
}

// ---- the story's length -----------------------------------------------------------------

TEST(StoryExport, LengthIsTheLastMotionOrEventPlusATailInWholeTenSecondsCapped) {
  Trajectory t;
  t.samples = {{0.0, {0, 0, 0}}, {1.25, {5, 0, 0}}};
  anim::SimElement e;
  e.trajectories.push_back({&t, 60});  // ends at 2.25 s
  std::vector<anim::SimElement> els{e};
  EXPECT_EQ(story_export_steps(els, {}), 600);  // 2.25 + 2 -> 10 s
  StoryEvent ev;
  ev.step = 60 * 31;  // 31 s
  EXPECT_EQ(story_export_steps(els, std::span(&ev, 1)), 60 * 40);
  ev.step = 60 * 38;  // 38 s + 2 s is 40 s exactly
  EXPECT_EQ(story_export_steps(els, std::span(&ev, 1)), 60 * 40);
  ev.step = 60 * 3600;  // an hour: capped
  EXPECT_EQ(story_export_steps(els, std::span(&ev, 1)), std::int64_t(kMaxStorySeconds * kSimHz));
  t.samples.back().t = 1e300;
  EXPECT_EQ(story_export_steps(els, {}), std::int64_t(kMaxStorySeconds * kSimHz));
  // Random motion only (no end): the shortest story the timeline shows.
  EXPECT_EQ(story_export_steps(std::vector<anim::SimElement>(1), {}), 600);
}

// ---- exported stories -------------------------------------------------------------------

// Where the file puts one element at story step k, against where the player does.
struct ElementCheck {
  ElementRef ref;
  std::string name;
  glm::mat4 placement{1.0f};  // the mesh's rest placement (a clone's model)
};

std::string element_name(const Document& doc, const ElementRef& ref) {
  if (ref.is_clone())
    return "clone " + std::to_string(ref.fill) + "." + std::to_string(ref.clone) + " of " + std::to_string(ref.shape);
  for (const Shape& s : doc.shapes)
    if (s.id == ref.shape) return std::string(category_info(s.category).name) + " " + std::to_string(s.id);
  return "?";
}

std::vector<ElementCheck> checks_of(const Document& doc, const std::vector<anim::SimElement>& elements,
                                    const std::vector<FillGeometry>& fills) {
  std::vector<ElementCheck> out;
  for (const anim::SimElement& e : elements) {
    ElementCheck c{e.ref, element_name(doc, e.ref)};
    if (e.ref.is_clone())
      for (const FillGeometry& f : fills)
        if (f.id == e.ref.fill) c.placement = f.clones[e.ref.clone].model;
    out.push_back(c);
  }
  return out;
}

// The box around every element's bounding sphere: its diagonal is the scene's size.
double scene_size(const std::vector<anim::SimElement>& elements) {
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const anim::SimElement& e : elements) {
    lo = glm::min(lo, glm::dvec3(e.rest_centre) - double(e.radius));
    hi = glm::max(hi, glm::dvec3(e.rest_centre) + double(e.radius));
  }
  return glm::length(hi - lo);
}

// The mesh node the file holds for an element: "<name> mesh" under its moving node when
// it moves, else "<name>" itself.
int mesh_node(const AnimationReader& r, const std::string& name) {
  const int child = r.node(name + " mesh");
  return child >= 0 ? child : r.node(name);
}

struct Miss {
  double at_keys = 0.0;    // largest miss at a step that is a key of the element's channels
  double elsewhere = 0.0;  // largest miss at the other steps
};

// At every step 0..steps: the element's bounding-sphere points (centre and six poles) as
// the file's animation places its mesh node, against element_motion(player state) x its
// placement, in scene units.
std::map<ElementRef, Miss> compare(const AnimationReader& r, const std::vector<ElementCheck>& checks,
                                   const std::vector<anim::SimElement>& elements, StoryPlayer& player,
                                   std::int64_t steps) {
  std::map<ElementRef, Miss> out;
  std::map<ElementRef, std::vector<double>> keys;
  for (const ElementCheck& c : checks) {
    const int mover = r.node(c.name);
    for (const char* path : {"translation", "rotation", "scale"})
      if (const auto* t = r.track(mover, path)) keys[c.ref].insert(keys[c.ref].end(), t->times.begin(), t->times.end());
  }
  for (std::int64_t k = 0; k <= steps; ++k) {
    const StoryState& state = player.state_at(k);
    const double t = double(float(double(k) * kSimStep));  // as the file stores key times
    for (std::size_t i = 0; i < checks.size(); ++i) {
      const ElementCheck& c = checks[i];
      const anim::SimElement& e = elements[i];
      const ElementState& st = state.elements[i].second;
      const glm::mat4 expected = element_motion(st, e.rest_centre) * c.placement;
      const glm::dmat4 file = r.world(mesh_node(r, c.name), t);
      const glm::mat4 to_mesh = glm::inverse(c.placement);
      double miss = 0.0;
      for (int p = 0; p < 7; ++p) {
        glm::vec3 world = e.rest_centre;
        if (p > 0) world[(p - 1) / 2] += (p % 2 ? 1.0f : -1.0f) * e.radius;
        const glm::vec3 q = glm::vec3(to_mesh * glm::vec4(world, 1.0f));  // in the mesh's own space
        // Hidden (not drawn): the file shrinks it to a point at its centre.
        const glm::dvec3 want = st.visible ? glm::dvec3(expected * glm::vec4(q, 1.0f)) : glm::dvec3(e.rest_centre + st.offset);
        const glm::dvec3 got = glm::dvec3(file * glm::dvec4(glm::dvec3(q) * kSceneUnitToMetres, 1.0)) / kSceneUnitToMetres;
        miss = std::max(miss, glm::length(got - want));
      }
      const auto& kt = keys[c.ref];
      double& worst = std::find(kt.begin(), kt.end(), t) != kt.end() ? out[c.ref].at_keys : out[c.ref].elsewhere;
      worst = std::max(worst, miss);
    }
  }
  return out;
}

TEST(StoryExport, TheAnimationPutsEveryElementWhereThePlayerDoesAtEveryStep) {
  ScratchDir dir("story_hand");
  const auto story = gltf_test::make_hand_story();
  ASSERT_TRUE(export_scene_glb(dir / "s.glb", story->doc, story->geometry()));
  const gltf_test::Glb glb = gltf_test::unpack(gltf_test::read_bytes(dir / "s.glb"));
  ASSERT_EQ(glb.json["animations"].size(), 1u);
  EXPECT_EQ(glb.json["animations"][0]["name"], "story");
  for (const auto& s : glb.json["animations"][0]["samplers"]) EXPECT_EQ(s.value("interpolation", "LINEAR"), "LINEAR");
  const AnimationReader r(glb);

  // The arrowed cell: all three parts change (events turn, scale and hide it).
  const int cell = r.node("white_cell 1");
  ASSERT_GE(cell, 0);
  ASSERT_EQ(r.parent(r.node("white_cell 1 mesh")), cell);
  EXPECT_TRUE(r.track(cell, "translation") && r.track(cell, "rotation") && r.track(cell, "scale"));
  // The still vessel: one node, no channel, as before the story existed.
  const int vessel = r.node("vessel 2");
  ASSERT_GE(vessel, 0);
  EXPECT_FALSE(r.drives(vessel));
  EXPECT_EQ(r.node("vessel 2 mesh"), -1);
  EXPECT_EQ(r.parent(vessel), -1);
  // The bacterium and each of its clones: its own moving node, translation only.
  for (const char* name : {"bacterium 3", "clone 1.0 of 3", "clone 1.1 of 3"}) {
    const int n = r.node(name);
    ASSERT_GE(n, 0) << name;
    EXPECT_TRUE(r.track(n, "translation")) << name;
    EXPECT_FALSE(r.track(n, "rotation") || r.track(n, "scale")) << name << ": they never turn or grow";
    EXPECT_EQ(r.parent(r.node(std::string(name) + " mesh")), n);
  }
  EXPECT_EQ(r.channel_count(), 6u);

  // Hidden from step 150 to 200: scale 0 there (and only there).
  for (std::int64_t k : {150, 170, 199}) EXPECT_EQ(r.scale(cell, float(k * kSimStep)), glm::dvec3(0.0)) << k;
  for (std::int64_t k : {149, 200, 400}) EXPECT_GT(r.scale(cell, float(k * kSimStep)).x, 0.5) << k;

  // Everywhere: within the tolerance; at the keys: to float precision.
  const double size = scene_size(story->elements);
  const double tolerance = kKeyTolerance * size;
  StoryPlayer player(kSimStep);
  player.set_scene(story->elements, story->doc.events, 0);
  const auto misses = compare(r, checks_of(story->doc, story->elements, story->fills), story->elements, player,
                              story_export_steps(story->elements, story->doc.events));
  ASSERT_EQ(misses.size(), story->elements.size());
  for (const auto& [ref, m] : misses) {
    EXPECT_LE(m.at_keys, 2e-6 * size) << "element " << ref.shape << "/" << ref.fill << "/" << ref.clone;
    EXPECT_LE(m.elsewhere, tolerance + 2e-6 * size) << "element " << ref.shape << "/" << ref.fill << "/" << ref.clone;
  }
  // The keys are fewer than the samples: a straight run of the arrow, a still stretch
  // after it and a hidden one need no more than their ends.
  const auto* cell_t = r.track(cell, "translation");
  EXPECT_LT(cell_t->times.size(), 60u) << "of 601 samples";
  EXPECT_DOUBLE_EQ(r.track(r.node("bacterium 3"), "translation")->times.back(), float(600 * kSimStep));
}

TEST(StoryExport, AStillStoryExportsNoAnimationAndTheSameNodesAsBefore) {
  ScratchDir dir("story_still");
  const auto still = gltf_test::make_hand_story(false);
  ASSERT_TRUE(export_scene_glb(dir / "still.glb", still->doc, still->geometry()));
  const auto j = gltf_test::unpack(gltf_test::read_bytes(dir / "still.glb")).json;
  EXPECT_FALSE(j.contains("animations"));
  // One root node per shape and clone, the clones at their placements.
  ASSERT_EQ(j["nodes"].size(), 5u);
  for (const auto& n : j["nodes"]) EXPECT_FALSE(n.contains("children"));
  EXPECT_EQ(j["scenes"][0]["nodes"].size(), 5u);
  // The same with no story elements at all.
  SceneGeometry bare = still->geometry();
  bare.story = {};
  ASSERT_TRUE(export_scene_glb(dir / "bare.glb", still->doc, bare));
  EXPECT_EQ(gltf_test::read_bytes(dir / "still.glb"), gltf_test::read_bytes(dir / "bare.glb"));
}

TEST(StoryExport, TwoExportsOfOneStoryAreTheSameBytes) {
  ScratchDir dir("story_bytes");
  const auto a = gltf_test::make_hand_story();
  const auto b = gltf_test::make_hand_story();
  ASSERT_TRUE(export_scene_glb(dir / "a.glb", a->doc, a->geometry()));
  ASSERT_TRUE(export_scene_glb(dir / "a2.glb", a->doc, a->geometry()));
  ASSERT_TRUE(export_scene_glb(dir / "b.glb", b->doc, b->geometry()));
  const auto bytes = gltf_test::read_bytes(dir / "a.glb");
  EXPECT_EQ(bytes, gltf_test::read_bytes(dir / "a2.glb"));
  EXPECT_EQ(bytes, gltf_test::read_bytes(dir / "b.glb"));
}

TEST(StoryExport, ManyElementsAreSampledInBatchesWithTheSameBitsAsOnePlayer) {
  // More elements than one sampling batch: each still gets exactly the player's states
  // (checked at the keys, where the file holds the sampled values themselves).
  Document doc;
  RandomMotion m;
  m.id = 1;
  m.shape = 1;
  m.seed = 3;
  doc.motions.push_back(m);
  std::vector<anim::SimElement> els;
  for (std::uint32_t k = 0; k < 150; ++k) {
    anim::SimElement e;
    e.ref = {1, 1, k};
    e.rest_centre = {float(k % 10) * 8.0f, float(k / 10) * 8.0f, 0.0f};
    e.radius = 2.0f;
    e.motion = &doc.motions[0];
    els.push_back(e);
  }
  const StoryAnimation anim = sample_story_animation(els, doc.events);
  ASSERT_EQ(anim.elements.size(), els.size());
  StoryPlayer player(kSimStep);
  player.set_scene(els, doc.events, 0);
  std::size_t checked = 0;
  for (std::int64_t k = 0; k <= anim.steps; ++k) {
    const StoryState& s = player.state_at(k);
    for (std::size_t i = 0; i < els.size(); i += 37) {
      const ElementTrack& t = anim.elements[i];
      ASSERT_EQ(t.ref, els[i].ref);
      auto it = std::find(t.translation_times.begin(), t.translation_times.end(), float(double(k) * kSimStep));
      if (it == t.translation_times.end()) continue;
      EXPECT_EQ(t.translations[std::size_t(it - t.translation_times.begin())], els[i].rest_centre + s.elements[i].second.offset);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(StoryExport, BadStoryValuesAreRefusedWithAMessage) {
  ScratchDir dir("story_bad");
  // An arrow that goes to infinity, a recorded state that is not a number: what reaches
  // the file's values is refused, with the animation and channel named, and no file.
  auto far = gltf_test::make_hand_story();
  far->doc.trajectories[0].samples[1].d.x = std::numeric_limits<float>::infinity();
  auto nan = gltf_test::make_hand_story();
  nan->doc.events[0].recorded.elements[0].second.scale = std::numeric_limits<float>::quiet_NaN();
  for (const auto* story : {far.get(), nan.get()}) {
    const auto r = export_scene_glb(dir / "bad.glb", story->doc, story->geometry());
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find("animation 'story' (animations[0]) channel"), std::string::npos) << r.error();
    EXPECT_NE(r.error().find("non-finite value"), std::string::npos) << r.error();
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.glb"));
  }
}

// ---- the editor's story, end to end -----------------------------------------------------

TEST(StoryExport, TheEditorsStoryExportsAsItPlaysOnScreen) {
  ScratchDir dir("story_editor");
  Editor ed;
  gltf_test::build_editor_story(ed);
  const Document& doc = ed.document();
  ASSERT_EQ(doc.trajectories.size(), 1u);
  ASSERT_EQ(doc.motions.size(), 3u) << "three bacteria wander";
  ASSERT_EQ(ed.fill_geometry().size(), 1u);
  const std::size_t clones = ed.fill_geometry()[0].clones.size();
  ASSERT_GE(clones, 2u) << ed.fill_geometry()[0].note;
  ASSERT_TRUE(ed.export_gltf((dir / "story.glb").string()));
  const auto bytes = gltf_test::read_bytes(dir / "story.glb");
  const gltf_test::Glb glb = gltf_test::unpack(bytes);
  const AnimationReader r(glb);

  const std::vector<anim::SimElement> elements = ed.story_elements();
  const auto checks = checks_of(doc, elements, ed.fill_geometry());
  std::size_t moving = 0, clone_movers = 0;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const anim::SimElement& e = elements[i];
    const bool behaves = e.motion || !e.trajectories.empty();
    const int n = r.node(checks[i].name);
    ASSERT_GE(n, 0) << checks[i].name;
    EXPECT_EQ(r.drives(n), behaves) << checks[i].name;
    EXPECT_EQ(r.node(checks[i].name + " mesh") >= 0, behaves) << checks[i].name;
    moving += behaves;
    clone_movers += behaves && e.ref.is_clone();
  }
  EXPECT_EQ(clone_movers, clones) << "every clone of the bacteria wanders, each on its own node";
  EXPECT_EQ(moving, 1 + 2 + 1 + clones);  // the cell, the painted bacteria, the lone one, the clones
  // The vessel holds still.
  const int vessel = r.node(element_name(doc, {doc.shapes[0].id, 0, 0}));
  EXPECT_FALSE(r.drives(vessel));

  // What plays on screen at a few moments (the editor's own player, seeked) is what a
  // viewer of the file shows then.
  const double tolerance = kKeyTolerance * scene_size(elements) + 2e-6 * scene_size(elements);
  for (double seconds : {0.0, 0.35, 1.0, 1.5, 4.2, 9.9}) {
    ASSERT_TRUE(ed.apply(ActionEvent{"timeline.seek", std::to_string(seconds), 0.0}));
    const StoryState& state = ed.story_state();
    const double t = double(float(double(state.step) * kSimStep));
    for (std::size_t i = 0; i < elements.size(); ++i) {
      const glm::mat4 want = element_motion(state.elements[i].second, elements[i].rest_centre) * checks[i].placement;
      const glm::dmat4 got = r.world(mesh_node(r, checks[i].name), t);
      const glm::vec3 q = glm::vec3(glm::inverse(checks[i].placement) * glm::vec4(elements[i].rest_centre, 1.0f));
      const glm::dvec3 w(want * glm::vec4(q, 1.0f));
      const glm::dvec3 g = glm::dvec3(got * glm::dvec4(glm::dvec3(q) * kSceneUnitToMetres, 1.0)) / kSceneUnitToMetres;
      EXPECT_LE(glm::length(g - w), tolerance) << checks[i].name << " at " << seconds << " s";
    }
  }
  // The arrowed cell moved (the check above is not about things at rest).
  auto white = std::find_if(doc.shapes.begin(), doc.shapes.end(),
                            [](const Shape& s) { return s.category == ShapeCategory::white_cell; });
  ASSERT_NE(white, doc.shapes.end());
  const ElementState* cell = ed.story_state().find({white->id, 0, 0});
  ASSERT_NE(cell, nullptr);
  EXPECT_GT(glm::length(cell->offset), 1.0f);

  // Every step, not only those moments: the same bound against a player of its own.
  StoryPlayer player(kSimStep);
  player.set_scene(elements, doc.events, 0);
  for (const auto& [ref, m] : compare(r, checks, elements, player, story_export_steps(elements, doc.events))) {
    EXPECT_LE(m.at_keys, 2e-6 * scene_size(elements));
    EXPECT_LE(m.elsewhere, tolerance);
  }

  // The same bytes again, and from a second table that made the same story.
  ASSERT_TRUE(ed.export_gltf((dir / "again.glb").string()));
  EXPECT_EQ(bytes, gltf_test::read_bytes(dir / "again.glb"));
  Editor other;
  gltf_test::build_editor_story(other);
  ASSERT_TRUE(other.export_gltf((dir / "other.glb").string()));
  EXPECT_EQ(bytes, gltf_test::read_bytes(dir / "other.glb"));
  // Importers that ignore animation see the story's first moment.
  auto back = import_gltf(dir / "story.glb");
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->meshes.size(), doc.shapes.size() + clones);
}

}  // namespace
}  // namespace bs
