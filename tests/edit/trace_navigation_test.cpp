// Mouse navigation through traces: tests/replay/traces/mouse_navigation.json (trace format
// version 2, made by make_mouse_navigation.py next to it) replayed through the core as the
// app's session does it - the trace player on the simulation clock, palm rejection,
// gestures, the editor - without the UI or drawing (its last frame is a replay golden,
// tests/replay/golden/mouse_navigation.png).
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "core/sim_clock.hpp"
#include "edit/action_vocabulary.hpp"
#include "edit/editor.hpp"
#include "input/gestures.hpp"
#include "input/palm_filter.hpp"
#include "input/trace_player.hpp"
#include "input/view_units.hpp"
#include "io/scene_file.hpp"
#include "io/trace_file.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;

// Simulated seconds after the last event, as app::Session::kReplayTail: what the last
// events started (a brush region's commit) has happened.
constexpr double kTail = 1.0;

Trace must_load(const fs::path& p) {
  auto t = load_trace(p, builtin_actions());
  EXPECT_TRUE(t) << (t ? "" : t.error().message());
  return t ? std::move(*t) : Trace{};
}

Trace must_parse(const std::string& text) {
  auto t = parse_trace(text, "test.json", builtin_actions());
  EXPECT_TRUE(t) << (t ? "" : t.error().message());
  return t ? std::move(*t) : Trace{};
}

Trace navigation_trace() { return must_load(fs::path(BIOSKETCH_REPLAY_TRACES) / "mouse_navigation.json"); }

// The core half of app::Session replaying `trace` (session.cpp: step, route_pointer).
std::unique_ptr<Editor> replay(const Trace& trace, unsigned threads = 0) {
  auto editor = std::make_unique<Editor>(true, builtin_tools(), threads);
  const float aspect = float(trace.view.x) / float(trace.view.y);
  editor->set_view_aspect(aspect);
  editor->set_view_height_px(float(trace.view.y));
  PalmFilterSettings ps;
  ps.view_aspect = aspect;
  PalmFilter palm(ps);
  GestureSettings gs;
  gs.view_aspect = aspect;
  GestureRecognizer gestures(gs);
  TracePlayer player(trace);
  SimClock clock;
  while (!player.finished() || clock.now() < player.end_time() + kTail) {
    for (const InputEvent& e : player.due(clock.now())) {
      if (const auto* p = std::get_if<PointerEvent>(&e)) {
        for (const PointerEvent& q : palm.process(*p)) {
          editor->apply(q);
          if (q.source == PointerSource::touch)
            for (const ActionEvent& a : gestures.process(q)) editor->apply(a);
        }
      } else {
        editor->apply(std::get<ActionEvent>(e));
      }
    }
    editor->step(clock.now(), kSimStep);
    clock.advance();
  }
  return editor;
}

bool same_camera(const Camera& a, const Camera& b) {
  return a.view_matrix() == b.view_matrix() && a.projection_matrix() == b.projection_matrix();
}

// The navigation in mouse_navigation.json, as make_mouse_navigation.py's NAVIGATION
// writes it (keep the two the same): drags of 16 moves, or wheel zooms.
enum class Move { orbit, pan, zoom };
struct NavigationStep {
  Move move;
  glm::vec2 from{0.0f}, to{0.0f};
  float zoom = 1.0f;
};
const NavigationStep kNavigation[] = {
    {Move::orbit, {0.4375f, 0.5f}, {0.5625f, 0.4375f}},          // right drag, ink tool
    {Move::pan, {0.5f, 0.5f}, {0.46875f, 0.53125f}},             // middle drag, ink tool
    {Move::zoom, {}, {}, float(1.1)},                            // one wheel notch
    {Move::zoom, {}, {}, float(1.21)},                           // two notches in one event
    {Move::pan, {0.625f, 0.625f}, {0.5859375f, 0.6015625f}},     // Shift + left, navigate tool
};
constexpr int kDragMoves = 16;

// The camera those steps give applied directly, per move in view widths as camera.orbit
// and camera.pan take them (input/view_units.hpp).
Camera camera_after_navigation(float aspect) {
  Camera c;
  c.aspect = aspect;
  for (const NavigationStep& s : kNavigation) {
    if (s.move == Move::zoom) {
      c.zoom(s.zoom);
      continue;
    }
    glm::vec2 last = s.from;
    for (int i = 1; i <= kDragMoves; ++i) {
      const glm::vec2 p = s.from + (s.to - s.from) * (float(i) / kDragMoves);
      const glm::vec2 d = to_view_widths(p - last, aspect);
      if (s.move == Move::pan) c.pan(d);
      else c.orbit(d);
      last = p;
    }
  }
  return c;
}

// The mouse contacts of `trace`, each as the list of its events from down to up.
std::vector<std::vector<PointerEvent>> mouse_contacts(const Trace& trace) {
  std::vector<std::vector<PointerEvent>> out;
  bool open = false;
  for (const InputEvent& e : trace.events) {
    const auto* p = std::get_if<PointerEvent>(&e);
    if (!p || p->source != PointerSource::mouse) continue;
    if (p->phase == PointerPhase::down) {
      out.emplace_back();
      open = true;
    }
    if (open) out.back().push_back(*p);
    if (p->phase == PointerPhase::up || p->phase == PointerPhase::cancel) open = false;
  }
  return out;
}

TEST(TraceNavigation, TheBundledTraceIsAVersion2MouseSession) {
  const Trace t = navigation_trace();
  EXPECT_EQ(t.version, 2);
  const auto contacts = mouse_contacts(t);
  ASSERT_FALSE(contacts.empty());
  std::size_t right = 0, middle = 0, shifted = 0, zooms = 0;
  for (const auto& c : contacts) {
    right += c.front().buttons == kButtonSecondary;
    middle += c.front().buttons == kButtonMiddle;
    shifted += (c.front().modifiers & kModShift) != 0;
  }
  for (const InputEvent& e : t.events)
    if (const auto* a = std::get_if<ActionEvent>(&e)) zooms += a->name == "camera.zoom";
  EXPECT_EQ(right, 1u);
  EXPECT_EQ(middle, 1u);
  EXPECT_EQ(shifted, 1u);
  EXPECT_EQ(zooms, 2u);
}

// (a) The same trace replays to the same document and camera, on 1 worker thread as on 4.
TEST(TraceNavigation, ReplaysDeterministically) {
  const Trace t = navigation_trace();
  const auto a = replay(t, 1), b = replay(t, 4);
  EXPECT_EQ(serialize_document(a->document()), serialize_document(b->document()));
  EXPECT_TRUE(same_camera(a->camera(), b->camera()));
  EXPECT_EQ(a->camera().target, b->camera().target);
  EXPECT_EQ(a->camera().distance, b->camera().distance);
}

// (b) The camera after the replay is the navigation applied directly, bit for bit: the
// right drag orbited, the middle drag and the navigate tool's Shift-drag panned, the two
// wheel events zoomed, and nothing else moved it (not the painting, not the ink).
TEST(TraceNavigation, TheCameraIsTheNavigationAppliedDirectly) {
  const Trace t = navigation_trace();
  const auto ed = replay(t);
  const float aspect = float(t.view.x) / float(t.view.y);
  const Camera want = camera_after_navigation(aspect);
  Camera home;
  home.aspect = aspect;
  ASSERT_FALSE(same_camera(want, home));
  EXPECT_TRUE(same_camera(ed->camera(), want)) << "yaw " << ed->camera().yaw << " vs " << want.yaw << ", pitch "
                                               << ed->camera().pitch << " vs " << want.pitch << ", distance "
                                               << ed->camera().distance << " vs " << want.distance;
}

// (c) The navigation drags leave nothing in the document: one shape (the painted L), one
// ink stroke (the last left drag, exactly where it went), and the same document as the
// trace with every navigation event taken out.
TEST(TraceNavigation, NavigationLeavesNoInk) {
  const Trace t = navigation_trace();
  const auto ed = replay(t);
  const Document& doc = ed->document();
  EXPECT_EQ(doc.shapes.size(), 1u);
  ASSERT_EQ(doc.ink.size(), 1u);
  const auto contacts = mouse_contacts(t);
  const std::vector<PointerEvent>& last = contacts.back();
  ASSERT_EQ(doc.ink[0].samples.size(), last.size());
  for (std::size_t i = 0; i < last.size(); ++i) EXPECT_EQ(doc.ink[0].samples[i].pos, last[i].pos) << i;

  // Without navigation: no non-primary or modified contact, no zoom, no navigate tool
  // (its drag is the only contact made while it is selected).
  Trace still = t;
  still.events.clear();
  bool navigate_tool = false, skipping = false;
  for (const InputEvent& e : t.events) {
    if (const auto* a = std::get_if<ActionEvent>(&e)) {
      if (a->name.starts_with("tool.")) navigate_tool = a->name == "tool.navigate";
      if (a->name == "camera.zoom" || a->name == "tool.navigate") continue;
    } else {
      const auto& p = std::get<PointerEvent>(e);
      if (p.phase == PointerPhase::down) skipping = navigate_tool || p.buttons != kButtonPrimary || p.modifiers != 0;
      const bool skip = skipping;
      if (p.phase == PointerPhase::up) skipping = false;
      if (skip || (p.phase == PointerPhase::move && p.buttons == 0)) continue;  // and every hover
    }
    still.events.push_back(e);
  }
  ASSERT_LT(still.events.size(), t.events.size());
  const auto plain = replay(still);
  EXPECT_EQ(serialize_document(plain->document()), serialize_document(doc));
  EXPECT_TRUE(same_camera(plain->camera(), Camera{}));
}

// Without its buttons and modifiers (as version 1 would have stored it) the same session
// replays as a left-button one: the right and middle drags draw ink, and the camera
// moves only by the zooms and the navigate tool's drag, now an orbit. This is what
// version 2 fixes, and it shows the tests above can fail.
TEST(TraceNavigation, WithoutButtonsTheNavigationDragsWouldDraw) {
  Trace t = navigation_trace();
  for (InputEvent& e : t.events)
    if (auto* p = std::get_if<PointerEvent>(&e)) {
      if (p->buttons != 0) p->buttons = kButtonPrimary;
      p->modifiers = 0;
    }
  t.version = 1;
  // Written and read again as a version 1 file.
  const std::string text = serialize_trace(t, builtin_actions());
  ASSERT_EQ(text.find("buttons"), std::string::npos);
  const auto ed = replay(must_parse(text));
  EXPECT_EQ(ed->document().ink.size(), 3u);
  EXPECT_FALSE(same_camera(ed->camera(), camera_after_navigation(float(t.view.x) / float(t.view.y))));
}

// (e) A version 1 trace with mouse events replays as it always did: its drags are left
// drags (they draw, the brush paints), its hovers do nothing, the camera stays home; and
// the same events under version 2 replay identically.
TEST(TraceNavigation, AVersion1MouseTraceReplaysAsBefore) {
  const std::string events = R"(
{"t":0.1,"type":"action","name":"tool.brush"},
{"t":0.2,"type":"mouse","phase":"hover","x":0.3,"y":0.5},
{"t":0.3,"type":"mouse","phase":"down","x":0.3,"y":0.5},
{"t":0.35,"type":"mouse","phase":"move","x":0.4,"y":0.52},
{"t":0.4,"type":"mouse","phase":"move","x":0.5,"y":0.5},
{"t":0.45,"type":"mouse","phase":"up","x":0.6,"y":0.48},
{"t":1.5,"type":"action","name":"tool.ink"},
{"t":1.6,"type":"mouse","phase":"hover","x":0.2,"y":0.2},
{"t":1.7,"type":"mouse","phase":"down","x":0.2,"y":0.2},
{"t":1.75,"type":"mouse","phase":"move","x":0.3,"y":0.25},
{"t":1.8,"type":"mouse","phase":"up","x":0.4,"y":0.2},
{"t":1.9,"type":"mouse","phase":"hover","x":0.7,"y":0.7},
{"t":2.0,"type":"mouse","phase":"down","x":0.7,"y":0.7},
{"t":2.1,"type":"mouse","phase":"up","x":0.8,"y":0.8}]})";
  const Trace v1 = must_parse(R"({"version":1,"view":[1280,800],"events":[)" + events);
  const Trace v2 = must_parse(R"({"version":2,"view":[1280,800],"events":[)" + events);
  EXPECT_EQ(v1.version, 1);
  const auto a = replay(v1), b = replay(v2);
  EXPECT_EQ(a->document().shapes.size(), 1u);
  EXPECT_EQ(a->document().ink.size(), 2u);
  EXPECT_TRUE(same_camera(a->camera(), Camera{}));
  EXPECT_EQ(serialize_document(a->document()), serialize_document(b->document()));
  EXPECT_TRUE(same_camera(a->camera(), b->camera()));
}

}  // namespace
}  // namespace bs
