#include "input/trace.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "edit/action_vocabulary.hpp"

#include "core/rng.hpp"
#include "core/number_text.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;

const fs::path kTraces = fs::path(BIOSKETCH_TEST_DATA) / "traces";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fixture's text parsed under its own name, as io/trace_file.hpp load_trace would.
std::expected<Trace, JsonError> parse_fixture(const std::string& name) {
  return parse_trace(read_text(kTraces / name), name, builtin_actions());
}

// Message of a trace that must be refused.
std::string refusal(std::string_view text) {
  auto t = parse_trace(text, "t.json", builtin_actions());
  if (t) return "(accepted)";
  return t.error().message();
}

std::string with_events(std::string_view events) {
  return std::string(R"({"version":1,"view":[1280,800],"events":[)") + std::string(events) + "]}";
}

bool same(const InputEvent& a, const InputEvent& b) {
  if (a.index() != b.index()) return false;
  if (const auto* p = std::get_if<PointerEvent>(&a)) {
    const auto& q = std::get<PointerEvent>(b);
    // Bit patterns, not tolerances: a trace must round-trip exactly.
    return p->id == q.id && p->source == q.source && p->phase == q.phase &&
           std::memcmp(&p->pos, &q.pos, sizeof p->pos) == 0 &&
           std::memcmp(&p->pressure, &q.pressure, sizeof(float)) == 0 &&
           std::memcmp(&p->time, &q.time, sizeof(double)) == 0 &&
           std::memcmp(&p->tilt, &q.tilt, sizeof p->tilt) == 0 && p->eraser == q.eraser &&
           std::memcmp(&p->size, &q.size, sizeof(float)) == 0 && p->buttons == q.buttons &&
           p->modifiers == q.modifiers;
  }
  const auto& x = std::get<ActionEvent>(a);
  const auto& y = std::get<ActionEvent>(b);
  return x.name == y.name && x.value == y.value &&
         std::memcmp(&x.time, &y.time, sizeof(double)) == 0;
}

void expect_same(const Trace& a, const Trace& b) {
  EXPECT_EQ(a.version, b.version);
  EXPECT_EQ(a.view, b.view);
  EXPECT_EQ(a.seed, b.seed);
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i)
    EXPECT_TRUE(same(a.events[i], b.events[i])) << "event " << i;
}

TEST(Trace, ParsesTheGoodLine) {
  auto t = parse_fixture("good_line.json");
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->version, 1);
  EXPECT_EQ(t->view, glm::ivec2(1280, 800));
  EXPECT_EQ(t->seed, 1u);
  ASSERT_EQ(t->events.size(), 61u);
  const auto& first = std::get<PointerEvent>(t->events.front());
  const auto& last = std::get<PointerEvent>(t->events.back());
  EXPECT_EQ(first.phase, PointerPhase::down);
  EXPECT_EQ(last.phase, PointerPhase::up);
  EXPECT_EQ(first.source, PointerSource::pen);
  EXPECT_EQ(first.id, 0);
  // A diagonal through the middle of the view, about one second, pressure rising then falling.
  EXPECT_FLOAT_EQ(first.pos.x, 0.25f);
  EXPECT_FLOAT_EQ(last.pos.y, 0.75f);
  EXPECT_DOUBLE_EQ(last.time, 1.0);
  float max_p = 0.0f;
  for (const auto& e : t->events) {
    const auto& p = std::get<PointerEvent>(e);
    EXPECT_FLOAT_EQ(p.pos.x, p.pos.y);
    max_p = std::max(max_p, p.pressure);
  }
  EXPECT_GT(max_p, first.pressure + 0.5f);
}

TEST(Trace, ParsesEveryField) {
  auto t = parse_fixture("good_all_fields.json");
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->view, glm::ivec2(1920, 1080));
  EXPECT_EQ(t->seed, 18446744073709551615ull);
  ASSERT_EQ(t->events.size(), 21u);
  const auto& scenario = std::get<ActionEvent>(t->events[0]);
  EXPECT_EQ(scenario.name, "kiosk.scenario");
  EXPECT_EQ(scenario.value, "infection");
  const auto& hover = std::get<PointerEvent>(t->events[2]);
  EXPECT_EQ(hover.phase, PointerPhase::move);  // "hover": a move with the pen up
  EXPECT_EQ(hover.id, 1);
  EXPECT_EQ(hover.pressure, 0.0f);
  EXPECT_EQ(hover.tilt, glm::vec2(10.5f, -20.0f));
  const auto& touch = std::get<PointerEvent>(t->events[4]);
  EXPECT_EQ(touch.source, PointerSource::touch);
  EXPECT_EQ(touch.id, 1048577);
  EXPECT_FLOAT_EQ(touch.size, 0.01f);
  EXPECT_EQ(touch.pressure, 1.0f);  // default
  EXPECT_EQ(std::get<PointerEvent>(t->events[8]).phase, PointerPhase::cancel);
  EXPECT_TRUE(std::get<PointerEvent>(t->events[9]).eraser);
  EXPECT_EQ(std::get<PointerEvent>(t->events[11]).source, PointerSource::mouse);
  EXPECT_EQ(std::get<ActionEvent>(t->events[15]).value, "1.5");
  EXPECT_EQ(std::get<ActionEvent>(t->events[16]).value, "2");
  EXPECT_EQ(std::get<ActionEvent>(t->events[17]).value, "0.125 -0.5");
  EXPECT_EQ(std::get<ActionEvent>(t->events[19]).value, "");
  EXPECT_EQ(std::get<ActionEvent>(t->events[20]).value, "/tmp/sc\xc3\xa8ne.gltf");
}

const PointerEvent& pointer_at(const Trace& t, std::size_t i) { return std::get<PointerEvent>(t.events.at(i)); }

TEST(Trace, ParsesButtonsAndModifiers) {
  auto t = parse_fixture("good_buttons.json");
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->version, 2);
  ASSERT_EQ(t->events.size(), 14u);
  // Written or implied: a hover holds nothing, a contact the primary unless it says.
  const std::uint8_t buttons[] = {0, 0, 2, 2, 3, 1, 1, 0, 4, 4, 2, 2, 1, 1};
  const std::uint8_t modifiers[] = {0, 0, 0, 0, 0, 0, 0, kModShift, kModShift, kModShift | kModCtrl, 0, kAllModifiers,
                                    kModCtrl, kModAlt};
  for (std::size_t i = 1; i < t->events.size(); ++i) {
    EXPECT_EQ(pointer_at(*t, i).buttons, buttons[i]) << "event " << i;
    EXPECT_EQ(pointer_at(*t, i).modifiers, modifiers[i]) << "event " << i;
  }
  EXPECT_EQ(pointer_at(*t, 9).phase, PointerPhase::cancel);
  EXPECT_EQ(pointer_at(*t, 10).source, PointerSource::pen);
}

// A version 1 file means what it meant: the primary button while a contact is down, none
// while a pen or mouse hovers, no modifiers. It stays version 1 when written again.
TEST(Trace, Version1EventsGetTheButtonsTheyMeant) {
  auto t = parse_fixture("good_all_fields.json");
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->version, 1);
  std::size_t hovers = 0, pressed = 0;
  std::set<std::int32_t> down;
  for (const InputEvent& e : t->events) {
    const auto* p = std::get_if<PointerEvent>(&e);
    if (!p) continue;
    const bool hover = p->phase == PointerPhase::move && !down.count(p->id);
    if (p->phase == PointerPhase::down) down.insert(p->id);
    if (p->phase == PointerPhase::up || p->phase == PointerPhase::cancel) down.erase(p->id);
    EXPECT_EQ(p->buttons, hover ? 0 : kButtonPrimary);
    EXPECT_EQ(p->modifiers, 0);
    (hover ? hovers : pressed) += 1;
  }
  EXPECT_EQ(hovers, 2u);  // a pen's and a mouse's
  EXPECT_EQ(pressed, 10u);
  const std::string text = serialize_trace(*t, builtin_actions());
  EXPECT_TRUE(text.starts_with("{\"version\":1,")) << text;
  EXPECT_EQ(text.find("buttons"), std::string::npos);
  auto back = parse_trace(text, "v1.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  expect_same(*t, *back);
}

TEST(Trace, RefusesBadButtonsAndModifiers) {
  auto v2 = [](std::string_view events) {
    return std::string(R"({"version":2,"view":[1280,800],"events":[)") + std::string(events) + "]}";
  };
  const std::string down = R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":2},)";
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":9})")),
            "t.json: events[0].buttons: 9 has a bit that is not a button (1 primary, 2 secondary, 4 middle)");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"modifiers":8})")),
            "t.json: events[0].modifiers: 8 has a bit that is not a modifier (1 Shift, 2 Ctrl, 4 Alt)");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":256})")),
            "t.json: events[0].buttons: 256 is outside [0,255]");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":-1})")),
            "t.json: events[0].buttons: -1 is outside [0,255]");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":1.5})")),
            "t.json: events[0].buttons: expected an integer, got number 1.5");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"modifiers":"shift"})")),
            "t.json: events[0].modifiers: expected an integer, got string \"shift\"");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":0})")),
            "t.json: events[0].buttons: 0, but a contact holds at least one button from its \"down\" to its "
            "\"up\" or \"cancel\" (which carry those it held)");
  EXPECT_EQ(refusal(v2(down + R"({"t":0.1,"type":"mouse","phase":"up","x":0.5,"y":0.5,"buttons":0})")),
            "t.json: events[1].buttons: 0, but a contact holds at least one button from its \"down\" to its "
            "\"up\" or \"cancel\" (which carry those it held)");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"pen","phase":"hover","x":0.5,"y":0.5,"buttons":2})")),
            "t.json: events[0].buttons: 2, but a hover holds no button (pressing one starts a contact: \"down\")");
  EXPECT_EQ(refusal(v2(R"({"t":0,"type":"touch","phase":"down","x":0.5,"y":0.5,"buttons":2})")),
            "t.json: events[0].buttons: 2, but a touch holds only the primary button (1)");
  // Version 1 has neither field, wherever the header is and whatever follows.
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"mouse","phase":"hover","x":0.5,"y":0.5,"modifiers":1})")),
            "t.json: events[0].modifiers: not in version 1 (modifiers came with version 2)");
  EXPECT_EQ(refusal(R"({"events":[{"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":2},)"
                    R"({"t":-1,"type":"mouse","phase":"up","x":0.5,"y":0.5}],"view":[9,9],"version":1})"),
            "t.json: events[0].buttons: not in version 1 (buttons came with version 2)");
  // ... but an earlier problem comes first.
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"mouse","phase":"down","x":2,"y":0.5},)"
                                R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":2})")),
            "t.json: events[0].x: 2 is outside [0,1]");
}

// What the writer leaves out is what the reader implies; everything else is written, and
// any mix of buttons and modifiers comes back bit for bit.
TEST(Trace, ButtonsAndModifiersRoundTrip) {
  Trace trace;
  PointerEvent e;
  e.source = PointerSource::mouse;
  e.pos = {0.5f, 0.5f};
  e.phase = PointerPhase::move;
  e.buttons = 0;
  trace.events.push_back(e);  // a hover: no buttons field
  e.phase = PointerPhase::down;
  e.buttons = kButtonSecondary;
  e.modifiers = kModShift;
  trace.events.push_back(e);
  e.phase = PointerPhase::up;
  e.buttons = kButtonPrimary;  // implied: no buttons field
  e.modifiers = 0;
  trace.events.push_back(e);
  EXPECT_EQ(serialize_trace(trace, builtin_actions()),
            "{\"version\":2,\"view\":[1280,800],\"seed\":0,\"events\":[\n"
            "{\"t\":0,\"type\":\"mouse\",\"phase\":\"hover\",\"x\":0.5,\"y\":0.5},\n"
            "{\"t\":0,\"type\":\"mouse\",\"phase\":\"down\",\"x\":0.5,\"y\":0.5,\"buttons\":2,\"modifiers\":1},\n"
            "{\"t\":0,\"type\":\"mouse\",\"phase\":\"up\",\"x\":0.5,\"y\":0.5}\n]}\n");

  Rng rng(77);
  Trace random;
  double t = 0.0;
  for (int contact = 0; contact < 300; ++contact) {
    PointerEvent p;
    p.source = contact % 3 == 0 ? PointerSource::pen : PointerSource::mouse;
    p.id = contact % 5;
    const int moves = int(rng.uniform(0.0, 4.0));
    for (int k = -1; k <= moves + 1; ++k) {
      // A hover first, then down, moves with buttons changing, up.
      p.phase = k < 0 ? PointerPhase::move : k == 0 ? PointerPhase::down : k <= moves ? PointerPhase::move
                                                                                  : PointerPhase::up;
      p.buttons = k < 0 ? 0 : std::uint8_t(1 + rng.uniform(0.0, 7.0));  // 1..7
      p.modifiers = std::uint8_t(rng.uniform(0.0, 8.0));              // 0..7
      p.pos = glm::vec2(float(rng.uniform()), float(rng.uniform()));
      p.time = t += 0.01;
      random.events.push_back(p);
    }
  }
  const std::string text = serialize_trace(random, builtin_actions());
  auto back = parse_trace(text, "random.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  expect_same(random, *back);
  EXPECT_EQ(serialize_trace(*back, builtin_actions()), text);
}

// The example in docs/trace-format.md must stay a valid trace.
TEST(Trace, DocumentationExampleParses) {
  const std::string doc = read_text(fs::path(BIOSKETCH_DOCS) / "trace-format.md");
  const std::size_t start = doc.find("```json\n");
  ASSERT_NE(start, std::string::npos);
  const std::size_t end = doc.find("```", start + 8);
  ASSERT_NE(end, std::string::npos);
  auto t = parse_trace(std::string_view(doc).substr(start + 8, end - start - 8), "trace-format.md", builtin_actions());
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->seed, 42u);
  EXPECT_EQ(t->events.size(), 15u);
}

TEST(Trace, SeedIsOptional) {
  auto t = parse_trace(with_events(""), "t.json", builtin_actions());
  ASSERT_TRUE(t) << t.error().message();
  EXPECT_EQ(t->seed, 0u);
  EXPECT_TRUE(t->events.empty());
}

// The fixtures also drive the app's exit-status-2 tests; each must fail for its reason.
TEST(Trace, BadFixturesGiveTheirMessages) {
  const std::map<std::string, std::string> expected = {
      {"bad_malformed.json",
       "bad_malformed.json: malformed JSON at line 3, column 1 (byte 95): syntax error while "
       "parsing array - unexpected '{'; expected ']'"},
      {"bad_version.json",
       "bad_version.json: version: version 3 is not supported (this build reads versions 1 to 2)"},
      {"bad_buttons_in_version_1.json",
       "bad_buttons_in_version_1.json: events[2].buttons: not in version 1 (buttons came with version 2)"},
      {"bad_button_bits.json",
       "bad_button_bits.json: events[0].buttons: 8 has a bit that is not a button (1 primary, 2 secondary, "
       "4 middle)"},
      {"bad_nan.json", "bad_nan.json: events[0].x: expected a number, got string \"NaN\""},
      {"bad_huge_number.json",
       "bad_huge_number.json: events[1].p: the number 1e999 is too large for a double"},
      {"bad_x_range.json", "bad_x_range.json: events[3].x: 1.7 is outside [0,1]"},
      {"bad_time_backwards.json",
       "bad_time_backwards.json: events[2].t: 1.2 is earlier than the previous event's 1.5"},
      {"bad_unknown_type.json",
       "bad_unknown_type.json: events[0].type: \"stylus\" is not one of pen|touch|mouse|action"},
      {"bad_unknown_action.json",
       "bad_unknown_action.json: events[1].name: \"tool.hammer\" is not a known action "
       "(docs/actions.md)"},
      {"bad_missing_field.json", "bad_missing_field.json: events[0].y: missing"},
      {"bad_move_without_down.json",
       "bad_move_without_down.json: events[2].phase: \"move\" for id 1, which is not down"},
      {"bad_unknown_phase.json",
       "bad_unknown_phase.json: events[0].phase: \"press\" is not one of "
       "down|move|hover|up|cancel"},
      {"bad_action_value.json",
       "bad_action_value.json: events[0].value: expected a number, got string \"soon\""},
      {"bad_missing_value.json",
       "bad_missing_value.json: events[0].value: missing; camera.preset needs one of "
       "front|top|side"},
      {"bad_view.json", "bad_view.json: view[1]: 0 is outside [1,16384]"},
      {"bad_negative_time.json", "bad_negative_time.json: events[0].t: -0.5 is negative"},
      {"bad_not_json_object.json", "bad_not_json_object.json: expected a JSON object, got an array of 3"},
  };
  std::set<std::string> on_disk;
  for (const auto& entry : fs::directory_iterator(kTraces)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("bad_", 0) == 0 && entry.path().extension() == ".json") on_disk.insert(name);
  }
  for (const std::string& name : on_disk) {
    ASSERT_TRUE(expected.count(name)) << name << " has no expected message in this test";
    auto t = parse_fixture(name);
    ASSERT_FALSE(t) << name << " was accepted";
    EXPECT_EQ(t.error().message(), expected.at(name));
    EXPECT_EQ(t.error().file, name);
  }
  EXPECT_EQ(on_disk.size(), expected.size());
}

TEST(Trace, ErrorFieldsAreStructured) {
  auto t = parse_fixture("bad_x_range.json");
  ASSERT_FALSE(t);
  EXPECT_EQ(t.error().file, "bad_x_range.json");
  EXPECT_EQ(t.error().place, "events[3].x");
  EXPECT_EQ(t.error().reason, "1.7 is outside [0,1]");
  auto v = parse_fixture("bad_version.json");
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().place, "version");
  // Outside any value: no place, and the message is "file: reason".
  auto m = parse_fixture("bad_malformed.json");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().place, "");
  EXPECT_EQ(m.error().message().rfind("bad_malformed.json: malformed JSON", 0), 0u);
}

TEST(Trace, RefusesTopLevelProblems) {
  EXPECT_EQ(refusal(""), "t.json: malformed JSON at line 1, column 1 (byte 1): syntax error while "
                         "parsing value - unexpected end of input; expected '[', '{', or a literal");
  EXPECT_EQ(refusal(R"({"view":[1,1],"events":[]})"), "t.json: version: missing");
  EXPECT_EQ(refusal(R"({"version":"1","view":[1,1],"events":[]})"),
            "t.json: version: expected an integer, got string \"1\"");
  EXPECT_EQ(refusal(R"({"version":1.0,"view":[1,1],"events":[]})"),
            "t.json: version: expected an integer, got number 1");
  EXPECT_EQ(refusal(R"({"version":1,"events":[]})"), "t.json: view: missing");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280],"events":[]})"),
            "t.json: view: expected [width,height] in pixels, got an array of 1");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800.5],"events":[]})"),
            "t.json: view[1]: expected an integer, got number 800.5");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,-800],"events":[]})"),
            "t.json: view[1]: -800 is outside [1,16384]");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800],"seed":-3,"events":[]})"),
            "t.json: seed: -3 is negative");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800],"seed":1.5,"events":[]})"),
            "t.json: seed: expected a non-negative integer, got number 1.5");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800]})"), "t.json: events: missing");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800],"events":{}})"),
            "t.json: events: expected an array, got an object");
  EXPECT_EQ(refusal(R"({"version":1,"view":[1280,800],"events":[],"colour":3})"),
            "t.json: colour: unknown field (a trace has version, view, seed, events)");
  EXPECT_EQ(refusal(R"({"version":1,"version":1,"view":[1280,800],"events":[]})"),
            "t.json: version: appears twice");
  // The version is reported before event problems: a newer file fails for the right reason.
  EXPECT_EQ(refusal(R"({"events":[{"t":0,"type":"hologram"}],"version":3,"view":[1,1]})"),
            "t.json: version: version 3 is not supported (this build reads versions 1 to 2)");
  EXPECT_EQ(refusal(R"({"version":0,"view":[1,1],"events":[]})"),
            "t.json: version: version 0 is not supported (this build reads versions 1 to 2)");
}

TEST(Trace, RefusesBadEvents) {
  const std::string down = R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5},)";
  EXPECT_EQ(refusal(with_events("3")), "t.json: events[0]: expected an object, got number 3");
  EXPECT_EQ(refusal(with_events("[]")), "t.json: events[0]: expected an object, got an array of 0");
  EXPECT_EQ(refusal(with_events(R"({"type":"pen"})")), "t.json: events[0].t: missing");
  EXPECT_EQ(refusal(with_events(R"({"t":"0","type":"pen"})")),
            "t.json: events[0].t: expected a number, got string \"0\"");
  EXPECT_EQ(refusal(with_events(R"({"t":0})")), "t.json: events[0].type: missing");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"pressure":1})")),
            "t.json: events[0].pressure: unknown field for a pointer event");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"x":0.6,"y":0.5})")),
            "t.json: events[0].x: appears twice");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":-0.01})")),
            "t.json: events[0].y: -0.01 is outside [0,1]");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"p":1.5})")),
            "t.json: events[0].p: 1.5 is outside [0,1]");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"p":null})")),
            "t.json: events[0].p: expected a number, got null");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":-1e400,"y":0.5})")),
            "t.json: events[0].x: the number -1e400 is too large for a double");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"id":-1})")),
            "t.json: events[0].id: -1 is outside [0,2147483647]");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"id":2.5})")),
            "t.json: events[0].id: expected an integer, got number 2.5");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"id":4294967296})")),
            "t.json: events[0].id: 4294967296 is outside [0,2147483647]");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"tilt":[1]})")),
            "t.json: events[0].tilt: expected an array of two numbers [tx,ty], got an array of 1");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"tilt":[0,95]})")),
            "t.json: events[0].tilt[1]: 95 is outside [-90,90]");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"touch","phase":"down","x":0.5,"y":0.5,"tilt":[1,2]})")),
            "t.json: events[0].tilt: only a pen has a tilt");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"eraser":true})")),
            "t.json: events[0].eraser: only a pen has an eraser");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"eraser":1})")),
            "t.json: events[0].eraser: expected true or false, got number 1");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"touch","phase":"down","x":0.5,"y":0.5,"size":2})")),
            "t.json: events[0].size: 2 is outside [0,1]");
  // Phase sequences.
  EXPECT_EQ(refusal(with_events(down + R"({"t":0.1,"type":"pen","phase":"down","x":0.5,"y":0.5})")),
            "t.json: events[1].phase: \"down\" for id 0, which is already down");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"up","x":0.5,"y":0.5})")),
            "t.json: events[0].phase: \"up\" for id 0, which is not down");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"touch","phase":"cancel","x":0.5,"y":0.5,"id":4})")),
            "t.json: events[0].phase: \"cancel\" for id 4, which is not down");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"move","x":0.5,"y":0.5})")),
            "t.json: events[0].phase: \"move\" for id 0, which is not down (a pen or "
            "mouse moving with nothing pressed is \"hover\")");
  EXPECT_EQ(refusal(with_events(down + R"({"t":0.1,"type":"pen","phase":"hover","x":0.5,"y":0.5})")),
            "t.json: events[1].phase: \"hover\" for id 0, which is down");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"touch","phase":"hover","x":0.5,"y":0.5})")),
            "t.json: events[0].phase: a touch cannot hover");
  EXPECT_EQ(refusal(with_events(down + R"({"t":0.1,"type":"touch","phase":"move","x":0.5,"y":0.5})")),
            "t.json: events[1].type: id 0 is down as a pen, not a touch");
  EXPECT_EQ(refusal(with_events(down + R"({"t":0.1,"type":"touch","phase":"down","x":0.5,"y":0.5})")),
            "t.json: events[1].type: id 0 is down as a pen, not a touch");
  // Actions.
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action"})")), "t.json: events[0].name: missing");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":7})")),
            "t.json: events[0].name: expected a string, got number 7");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"edit.undo","value":"x"})")),
            "t.json: events[0].value: edit.undo takes no value");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"timeline.seek"})")),
            "t.json: events[0].value: missing; timeline.seek needs a number >= 0");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"timeline.seek","value":-2})")),
            "t.json: events[0].value: timeline.seek: -2 must be >= 0");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"camera.zoom","value":0})")),
            "t.json: events[0].value: camera.zoom: 0 must be > 0");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"camera.pan","value":[1,2]})")),
            "t.json: events[0].value: expected a string, got an array of 2");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"camera.pan","value":"1,2"})")),
            "t.json: events[0].value: camera.pan: \"1,2\" is not two numbers \"dx dy\"");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"kiosk.scenario","value":""})")),
            "t.json: events[0].value: empty; kiosk.scenario needs a text value");
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"tool.ink","x":1})")),
            "t.json: events[0].x: unknown field for an action");
  // Only the first bad event is reported.
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"action","name":"tool.ink"},{"t":1,"type":"x"},{"t":2,"type":"y"})")),
            "t.json: events[1].type: \"x\" is not one of pen|touch|mouse|action");
}

TEST(Trace, StringsLikeNanAndInfinityAreWrongTypes) {
  for (const char* v : {"\"NaN\"", "\"nan\"", "\"Infinity\"", "\"-inf\""}) {
    const std::string e = std::string(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":)") + v + "}";
    EXPECT_NE(refusal(with_events(e)).find("events[0].y: expected a number, got string"), std::string::npos) << v;
  }
  // JSON itself has no NaN literal.
  EXPECT_NE(refusal(with_events(R"({"t":NaN,"type":"pen"})")).find("malformed JSON at line 1"),
            std::string::npos);
}

TEST(Trace, RefusesTooManyEvents) {
  // After the first bad event the rest are only counted, so this is cheap to parse.
  std::string events;
  events.reserve(2 * (kMaxTraceEvents + 1));
  for (std::size_t i = 0; i <= kMaxTraceEvents; ++i) events += i ? ",0" : "0";
  EXPECT_EQ(refusal(with_events(events)), "t.json: events: more than 2000000 events");
}

TEST(Trace, RefusesHugeInput) {
  const std::string huge(std::size_t(kMaxTraceBytes) + 1, ' ');
  EXPECT_EQ(refusal(huge), "t.json: the trace is 67108865 bytes, more than the 64 MiB limit");
}

// The place counts every event the streaming reader went past, deep into a long trace.
TEST(Trace, PlaceOfAnEventDeepInALongTrace) {
  std::string events;
  for (int i = 0; i < 100000; ++i) {
    const char* x = i == 77777 ? "1.25" : "0.5";
    events += std::string(i ? "," : "") + R"({"t":)" + std::to_string(i) + R"(,"type":"mouse","phase":"hover","x":)" +
              x + R"(,"y":0.5})";
  }
  EXPECT_EQ(refusal(with_events(events)), "t.json: events[77777].x: 1.25 is outside [0,1]");
  // An element that is itself nested: the place goes on inside it.
  EXPECT_EQ(refusal(with_events(R"({"t":0,"type":"pen","phase":"down","x":0.5,"y":0.5,"tilt":[0,"up"]})")),
            "t.json: events[0].tilt[1]: expected a number, got string \"up\"");
}

TEST(Trace, RoundTripIsExact) {
  auto t = parse_fixture("good_all_fields.json");
  ASSERT_TRUE(t) << t.error().message();
  const std::string text = serialize_trace(*t, builtin_actions());
  auto back = parse_trace(text, "round.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message() << "\n" << text;
  expect_same(*t, *back);
  EXPECT_EQ(serialize_trace(*back, builtin_actions()), text);
}

TEST(Trace, RoundTripIsExactForArbitraryNumbers) {
  Rng rng(12345);
  Trace trace;
  trace.view = {1024, 768};
  trace.seed = rng.next_u64();
  double t = 0.0;
  for (int i = 0; i < 2000; ++i) {
    t += rng.uniform() * 0.1;  // full 53-bit doubles
    PointerEvent e;
    e.source = PointerSource::pen;
    e.id = 7;
    e.phase = i == 0 ? PointerPhase::down : PointerPhase::move;
    e.pos = glm::vec2(float(rng.uniform()), float(rng.uniform()));
    e.pressure = float(rng.uniform());
    e.tilt = glm::vec2(float(rng.uniform(-90.0, 90.0)), float(rng.uniform(-90.0, 90.0)));
    e.size = float(rng.uniform() * 1e-6);  // tiny values need exponents
    e.time = t;
    trace.events.push_back(e);
    if (i % 100 == 50)
      trace.events.push_back(ActionEvent{"timeline.seek", format_double(rng.uniform() * 1e6), t});
  }
  auto back = parse_trace(serialize_trace(trace, builtin_actions()), "random.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  expect_same(trace, *back);
}

TEST(Trace, SerializedHoverAndDefaults) {
  Trace trace;
  PointerEvent hover;
  hover.source = PointerSource::mouse;
  hover.phase = PointerPhase::move;
  hover.pos = {0.5f, 0.25f};
  hover.buttons = 0;  // as every backend sends a hover
  trace.events.push_back(hover);
  const std::string text = serialize_trace(trace, builtin_actions());
  EXPECT_EQ(text,
            "{\"version\":2,\"view\":[1280,800],\"seed\":0,\"events\":[\n"
            "{\"t\":0,\"type\":\"mouse\",\"phase\":\"hover\",\"x\":0.5,\"y\":0.25}\n]}\n");
  EXPECT_EQ(serialize_trace(Trace{}, builtin_actions()), "{\"version\":2,\"view\":[1280,800],\"seed\":0,\"events\":[]}\n");
  // Written as given: a hover holding a button is written so, and refused when read.
  trace.events[0] = [&] {
    PointerEvent p = hover;
    p.buttons = kButtonPrimary;
    return p;
  }();
  const std::string odd = serialize_trace(trace, builtin_actions());
  EXPECT_NE(odd.find("\"phase\":\"hover\",\"x\":0.5,\"y\":0.25,\"buttons\":1}"), std::string::npos) << odd;
  EXPECT_FALSE(parse_trace(odd, "odd.json", builtin_actions()));
}

}  // namespace
}  // namespace bs
