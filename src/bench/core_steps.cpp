// The GL-free benchmark steps. Each step prepares its bundled input outside the timed body.
#include "bench/bench.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include "core/paths.hpp"
#include "core/sim_clock.hpp"
#include "edit/action_vocabulary.hpp"
#include "input/palm_filter.hpp"
#include "story/story_player.hpp"
#include "input/trace_player.hpp"
#include "core/job_pool.hpp"
#include "edit/editor.hpp"
#include "io/story_animation.hpp"
#include "io/scene_file.hpp"
#include "io/trace_file.hpp"
#include "derive/fibre_service.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "anim/flow_placement.hpp"
#include "anim/flow_system.hpp"
#include "edit/shape_flow_skeleton.hpp"
#include "implicit/field.hpp"

namespace bs::bench {

namespace {

// The core half of a replay: the trace on the simulation clock through palm rejection
// into the editor, as the app does minus the UI and drawing.
void replay_in_core(const Trace& trace) {
  TracePlayer player(trace);
  PalmFilter palm;
  Editor editor;
  SimClock clock;
  while (!player.finished()) {
    for (const auto& e : player.due(clock.now())) {
      if (auto* p = std::get_if<PointerEvent>(&e)) {
        for (const auto& q : palm.process(*p)) editor.apply(q);
      } else {
        editor.apply(std::get<ActionEvent>(e));
      }
    }
    editor.step(clock.now(), kSimStep);
    clock.advance();
  }
}

Trace load_bundled(const char* rel) {
  auto t = load_trace(content_path(rel), builtin_actions());
  if (!t) throw std::runtime_error(t.error().message());
  return std::move(*t);
}

// The bundled case study replayed into `editor`.
void replay_case_study(Editor& editor) {
  TracePlayer player(load_bundled("traces/case_study.json"));
  SimClock clock;
  while (!player.finished() || clock.now() < player.end_time() + 1.0) {
    for (const auto& e : player.due(clock.now())) {
      if (auto* p = std::get_if<PointerEvent>(&e))
        editor.apply(*p);
      else
        editor.apply(std::get<ActionEvent>(e));
    }
    editor.step(clock.now(), kSimStep);
    clock.advance();
  }
}

// The bundled case study's document, as the person made it: regions placed in 3D,
// exemplars, fills (user input; no skeleton, mesh or synthesized stroke is kept).
Document case_study_document() {
  Editor editor;
  replay_case_study(editor);
  return editor.document();
}

// The case study's story: its elements (shapes and clones, with their motions) from an
// editor kept alive for the elements' pointers into its document and fields.
struct StoryInput {
  Editor editor;
  std::vector<anim::SimElement> elements;
  StoryInput() {
    replay_case_study(editor);
    elements = editor.story_elements();
    std::size_t moving = 0;
    for (const auto& e : elements) moving += e.motion || !e.trajectories.empty();
    if (moving == 0) throw std::runtime_error("the case study's story moves nothing");
  }
};

// A flow of `elements` in a long winding vessel made for the bench: four half turns in the
// plane z = 0, radius 6, with a side branch (radius 4) leaving the second straight along
// +z, a SCALIS field of capped segment primitives; elements of radius 1.2 placed on a
// lattice (anim/flow_placement.hpp), flowing at 10 units/s with a parabolic profile, one
// in five swimming (random motion), collisions on. Stepped for a simulated second first
// so the bench times a stream in motion.
struct SyntheticFlow {
  Field field;
  std::unique_ptr<anim::FlowSystem> system;
  std::vector<anim::FlowElement> elements;
  std::vector<anim::FlowBody> bodies;
  RandomMotion swim;
  std::int64_t step = 0;
  std::unique_ptr<JobPool> pool;

  explicit SyntheticFlow(std::size_t count) {
    anim::FlowSkeleton trunk, side;
    std::vector<glm::vec3> pts;
    const float r = 6.0f, bend = 25.0f, leg = 150.0f;
    for (int k = 0; k < 5; ++k) {
      const float y = 2.0f * bend * float(k);
      const float x0 = k % 2 == 0 ? 0.0f : leg, x1 = k % 2 == 0 ? leg : 0.0f;
      for (int i = k == 0 ? 0 : 1; i <= 15; ++i) pts.push_back({x0 + (x1 - x0) * float(i) / 15.0f, y, 0.0f});
      if (k == 4) break;
      const glm::vec3 c(x1, y + bend, 0.0f);
      const float sx = k % 2 == 0 ? 1.0f : -1.0f;
      for (int i = 1; i < 16; ++i) {
        const float a = 3.14159265f * float(i) / 16.0f;
        pts.push_back(c + bend * glm::vec3(sx * std::sin(a), -std::cos(a), 0.0f));
      }
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      trunk.points.push_back(pts[i]);
      trunk.radii.push_back(r);
      if (i > 0) trunk.segments.push_back({std::uint32_t(i - 1), std::uint32_t(i)});
    }
    for (int i = 0; i <= 6; ++i) {
      side.points.push_back({75.0f, 2.0f * bend, 1.0f + 12.0f * float(i)});
      side.radii.push_back(4.0f);
      if (i > 0) side.segments.push_back({std::uint32_t(i - 1), std::uint32_t(i)});
    }
    for (const anim::FlowSkeleton* piece : {&trunk, &side}) {
      std::vector<std::pair<std::uint32_t, std::uint32_t>> segs;
      for (const auto& sg : piece->segments) segs.push_back({sg[0], sg[1]});
      field.add_skeleton(piece->points, piece->radii, segs, 1.0f, true);
    }
    const anim::FlowSkeleton skeleton = anim::join_pieces(std::vector<anim::FlowSkeleton>{trunk, side});
    auto vessel = std::make_shared<const anim::VesselCoordinates>(skeleton, &field, 1.0f);
    anim::FlowSketch sketch;
    sketch.point = {75.0f, 0.0f, 0.0f};
    sketch.direction = {1.0f, 0.0f, 0.0f};
    sketch.max_speed = 10.0f;
    sketch.profile = anim::SpeedProfile::parabolic(0.3f);
    system = std::make_unique<anim::FlowSystem>(vessel, sketch);
    swim.speed = 2.0f;
    const std::vector<glm::vec3> at = anim::place_in_container(field, 1.0f, count, 1.2f, 3);
    if (at.size() < count) throw std::runtime_error("the bench's vessel holds too few elements");
    for (std::size_t i = 0; i < at.size(); ++i) {
      elements.push_back({ElementRef{1, 1, std::uint32_t(i)}, 1.2f, i % 5 == 0 ? &swim : nullptr, false});
      bodies.push_back(system->body_at(at[i], 1.2f));
    }
    pool = std::make_unique<JobPool>(JobPool::default_threads());
    for (int k = 0; k < 60; ++k) advance();
  }
  void advance() { system->step(elements, bodies, step++, kSimStep, pool.get()); }
};

// The case study's vessel with the clones its filling keeps inside it, streaming: the
// vessel's flow skeleton (edit/shape_flow_skeleton.hpp) and field, a stand-in for the flow
// tool's sketch (the middle of the vessel's longest branch, along it, 10 units/s, a
// parabolic profile), stepped for a second first. On the calling thread: a step of a few
// dozen elements is shorter than handing work to the pool.
struct CaseStudyFlow {
  StoryInput story;
  std::unique_ptr<anim::FlowSystem> system;
  std::vector<anim::FlowElement> elements;
  std::vector<anim::FlowBody> bodies;
  std::int64_t step = 0;

  CaseStudyFlow() {
    const Document& doc = story.editor.document();
    const ShapeField* vessel_field = nullptr;
    for (const Shape& s : doc.shapes)
      if (s.category == ShapeCategory::vessel) {
        vessel_field = story.editor.geometry().shape_field(s.id);
        break;
      }
    if (!vessel_field) throw std::runtime_error("the case study has no vessel field");
    auto vessel = std::make_shared<const anim::VesselCoordinates>(shape_flow_skeleton(*vessel_field),
                                                                  &vessel_field->field, 1.0f);
    if (vessel->empty()) throw std::runtime_error("the case study's vessel has no flow skeleton");
    std::uint32_t longest = 0;
    const auto& branches = vessel->graph().branches();
    for (std::uint32_t b = 1; b < branches.size(); ++b)
      if (branches[b].length() > branches[longest].length()) longest = b;
    anim::FlowSketch sketch;
    sketch.point = vessel->graph().point_at(longest, 0.5f * branches[longest].length());
    sketch.direction = vessel->frame_at(longest, 0.5f * branches[longest].length()).tangent;
    sketch.max_speed = 10.0f;
    sketch.profile = anim::SpeedProfile::parabolic(0.3f);
    system = std::make_unique<anim::FlowSystem>(vessel, sketch);
    for (const anim::SimElement& e : story.elements) {
      if (e.container != &vessel_field->field) continue;
      elements.push_back(anim::flow_element(e));
      bodies.push_back(system->body_at(e.rest_centre, e.radius));
    }
    if (elements.empty()) throw std::runtime_error("nothing of the case study is inside its vessel");
    for (int k = 0; k < 60; ++k) advance();
  }
  void advance() { system->step(elements, bodies, step++, kSimStep); }
};

std::vector<Shape> case_study_shapes() { return case_study_document().shapes; }

// The case study's cell distribution from scratch: the fields of the vessel and of the
// cells exist (the modelling steps made them), the fill runs to completion.
struct FillInput {
  Document doc;
  JobPool pool{JobPool::default_threads()};  // as the editor's
  GeometryService geometry{pool};
};

std::size_t fill_once(FillInput& in) {
  FillService fills(in.pool);
  fills.sync(in.doc.fills, in.doc.shapes, in.geometry);
  fills.wait_idle();
  fills.collect();
  std::size_t n = 0;
  for (const auto& f : fills.fills()) n += f.clones.size();
  if (n == 0) throw std::runtime_error("the case study's fill made no clone");
  return n;
}

Shape first_of(const std::vector<Shape>& shapes, ShapeCategory c) {
  for (const auto& s : shapes)
    if (s.category == c) return s;
  throw std::runtime_error(std::string("the case study has no ") + category_info(c).name);
}

// Region -> skeleton -> SCALIS field -> mesh for one shape, through a fresh geometry
// service (so nothing is reused from an earlier run), as the app does after a commit: on a
// pool like the editor's, started once (the app's lives as long as the app). Returns the
// mesh's triangle count.
std::size_t create_shape(JobPool& pool, const Shape& shape) {
  GeometryService service(pool);
  service.sync({shape});
  service.wait_idle();
  service.collect();
  if (!service.mesh(shape.id) || service.mesh(shape.id)->empty()) throw std::runtime_error("no mesh");
  return service.mesh(shape.id)->triangle_count();
}

// A shape-creation step that notes the triangles of the mesh it made.
Step creation_step(std::string name, std::string description, ShapeCategory category, int runs) {
  auto triangles = std::make_shared<std::size_t>(0);
  return {std::move(name), std::move(description),
          [category, triangles] {
            auto shape = std::make_shared<Shape>(first_of(case_study_shapes(), category));
            auto pool = std::make_shared<JobPool>(JobPool::default_threads());
            return std::function<void()>([shape, pool, triangles] { *triangles = create_shape(*pool, *shape); });
          },
          runs, [triangles] { return std::to_string(*triangles) + " triangles"; }};
}

}  // namespace

void register_core_steps(Registry& registry) {
  registry.add({"trace load (demo)", "parse and validate content/traces/demo.json",
                [] {
                  return std::function<void()>([] { (void)load_bundled("traces/demo.json"); });
                }});
  registry.add(creation_step("vessel creation",
                             "the case study's branching vessel (3 passes + a branch + a stub painted from a side "
                             "view): skeletons, SCALIS field, mesh",
                             ShapeCategory::vessel, 9));
  registry.add(creation_step("cell creation (per cell)", "one red blood cell of the case study: skeleton, field, mesh",
                             ShapeCategory::red_cell, 21));
  registry.add({"3D field of fibres",
                "the case study's collagen exemplar: 2D synthesis over 4 x 4 frames, 3D lift into depth",
                [] {
                  const Document doc = case_study_document();
                  if (doc.fibres.empty()) throw std::runtime_error("the case study has no fibre field");
                  auto field = std::make_shared<FibreField>(doc.fibres.front());
                  return std::function<void()>([field] {
                    if (build_fibre_geometry(*field).strokes.empty()) throw std::runtime_error("no fibres");
                  });
                },
                21});
  registry.add({"cell distribution",
                "the case study's vessel filled from its six painted cells (iso-line analysis and synthesis)",
                [] {
                  auto in = std::make_shared<FillInput>();
                  in->doc = case_study_document();
                  if (in->doc.fills.empty()) throw std::runtime_error("the case study has no fill");
                  in->geometry.sync(in->doc.shapes);
                  in->geometry.wait_idle();
                  in->geometry.collect();
                  return std::function<void()>([in] { (void)fill_once(*in); });
                }});
  registry.add({"story step",
                "one simulation step of the case study's story: every element (shapes and clones), bacteria "
                "wandering, the white cell on its arrow",
                [] {
                  auto in = std::make_shared<StoryInput>();
                  auto player = std::make_shared<StoryPlayer>(kSimStep);
                  player->set_scene(in->elements, in->editor.document().events, 1);
                  return std::function<void()>([in, player] { player->state_at(player->current().step + 1); });
                },
                101});
  registry.add({"seek (60 s story, cold)",
                "the case study's story from rest to 60 s, no snapshot yet (what seeking far costs the first time)",
                [] {
                  auto in = std::make_shared<StoryInput>();
                  return std::function<void()>([in] {
                    StoryPlayer player(kSimStep);
                    player.set_scene(in->elements, in->editor.document().events, 1);
                    player.state_at(std::int64_t(60 * kSimHz));
                  });
                }});
  registry.add({"seek (60 s story, back)",
                "a seek back to 33.3 s in a 60 s story already played: from the nearest snapshot",
                [] {
                  auto in = std::make_shared<StoryInput>();
                  auto player = std::make_shared<StoryPlayer>(kSimStep);
                  player->set_scene(in->elements, in->editor.document().events, 1);
                  player->state_at(std::int64_t(60 * kSimHz));
                  return std::function<void()>([player] {
                    player->state_at(std::int64_t(60 * kSimHz));
                    player->state_at(std::int64_t(33.3 * kSimHz));
                  });
                }});
  auto export_keys = std::make_shared<std::string>();  // what the last run kept, for the note
  registry.add({"story for export (case study)",
                "the case study's story sampled at every step over its exported length through a story player, "
                "and its keys reduced (io/story_animation.hpp; no file written)",
                [export_keys] {
                  auto in = std::make_shared<StoryInput>();
                  return std::function<void()>([in, keys = export_keys] {
                    const StoryAnimation a = sample_story_animation(in->elements, in->editor.document().events);
                    std::size_t n = 0, channels = 0;
                    for (const ElementTrack& t : a.elements) {
                      n += t.translation_times.size() + t.rotation_times.size() + t.scale_times.size();
                      channels += !t.translation_times.empty() + !t.rotation_times.empty() + !t.scale_times.empty();
                    }
                    if (channels == 0) throw std::runtime_error("the case study's story exports no channel");
                    *keys = std::to_string(a.elements.size()) + " of " + std::to_string(in->elements.size()) +
                            " elements animated, " + std::to_string(a.steps + 1) + " samples each, " +
                            std::to_string(n) + " keys in " + std::to_string(channels) + " channels";
                  });
                },
                9,
                [export_keys] { return *export_keys; }});
  registry.add({"scene file (case study)",
                "the case study's document, story included, written as scene-file text and read back with "
                "every check (what scene.save and scene.load cost, minus the disk)",
                [] {
                  auto in = std::make_shared<StoryInput>();
                  auto doc = std::make_shared<Document>(in->editor.document());
                  return std::function<void()>([doc] {
                    auto back = parse_document(serialize_document(*doc), "case study");
                    if (!back) throw std::runtime_error(back.error());
                  });
                },
                21});
  auto count = std::make_shared<std::size_t>(0);
  registry.add({"flow (case study vessel)",
                "one flow step of the case study's vessel with the clones inside it streaming, collisions on",
                [count] {
                  auto in = std::make_shared<CaseStudyFlow>();
                  *count = in->elements.size();
                  return std::function<void()>([in] { in->advance(); });
                },
                101, [count] { return std::to_string(*count) + " elements"; }});
  registry.add({"flow (1000 elements)",
                "one flow step of 1000 elements in a winding vessel with a side branch, collisions on, on the pool",
                [] {
                  auto in = std::make_shared<SyntheticFlow>(1000);
                  return std::function<void()>([in] { in->advance(); });
                },
                41});
  registry.add({"trace replay (demo, core)",
                "replay the demo trace's events through palm rejection and the editor, no drawing",
                [] {
                  auto trace = std::make_shared<Trace>(load_bundled("traces/demo.json"));
                  return std::function<void()>([trace] { replay_in_core(*trace); });
                }});
}

}  // namespace bs::bench
