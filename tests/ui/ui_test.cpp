#include "ui/ui.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace bs::ui {
namespace {

PointerEvent ev(std::int32_t id, PointerPhase phase, glm::vec2 px, glm::ivec2 view) {
  PointerEvent e;
  e.id = id;
  e.phase = phase;
  e.source = PointerSource::touch;
  e.pos = px / glm::vec2(view);
  return e;
}

glm::vec2 centre(const ButtonView& b) { return 0.5f * (b.min + b.max); }

// A tap: down, up at the same place; returns what the UI emitted on up.
std::optional<ActionEvent> tap(Ui& ui, glm::vec2 px, glm::ivec2 view, std::int32_t id = 1) {
  const auto down = ev(id, PointerPhase::down, px, view);
  if (!ui.wants(down)) return std::nullopt;
  EXPECT_FALSE(ui.handle(down).has_value());
  const auto up = ev(id, PointerPhase::up, px, view);
  EXPECT_TRUE(ui.wants(up));
  return ui.handle(up);
}

bool overlap(glm::vec2 a0, glm::vec2 a1, glm::vec2 b0, glm::vec2 b1) {
  return a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y;
}

void expect_sane_layout(const Ui& ui, glm::ivec2 view) {
  EXPECT_TRUE(ui.fits()) << view.x << "x" << view.y;
  const float mm = ui.px_per_mm();
  auto all = ui.buttons();
  all.push_back(ui.play_button());
  for (std::size_t i = 0; i < all.size(); ++i) {
    const ButtonView& b = all[i];
    EXPECT_GE((b.max.x - b.min.x) / mm, 10.0f - 1e-4f) << b.action << " " << b.value;
    EXPECT_GE((b.max.y - b.min.y) / mm, 10.0f - 1e-4f) << b.action << " " << b.value;
    EXPECT_GE(b.min.x, 0.0f);
    EXPECT_GE(b.min.y, 0.0f);
    EXPECT_LE(b.max.x, float(view.x));
    EXPECT_LE(b.max.y, float(view.y));
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(overlap(b.min, b.max, all[j].min, all[j].max)) << b.action;
  }
  // The track is a touch target too: at least 10 mm tall.
  EXPECT_GE((ui.track_max().y - ui.track_min().y) / mm, 10.0f - 1e-4f);
  EXPECT_GT(ui.track_max().x - ui.track_min().x, 100.0f * mm);
}

TEST(Ui, ButtonsAreAtLeastTenMillimetresAndTheLayoutFits) {
  for (glm::ivec2 view : {glm::ivec2{1920, 1080}, glm::ivec2{1280, 800}, glm::ivec2{3840, 2160}}) {
    Ui ui;
    ui.layout(view);
    EXPECT_NEAR(ui.px_per_mm(), float(view.x) / 531.4f, 1e-4f);
    expect_sane_layout(ui, view);
  }
}

TEST(Ui, ToolboxGainsColumnsInsteadOfShrinking) {
  Ui ui;
  const glm::ivec2 wide{1920, 560};  // a letterbox window: too short for two columns
  ui.layout(wide);
  expect_sane_layout(ui, wide);
  std::set<float> columns;
  for (const auto& b : ui.buttons()) columns.insert(b.min.x);
  EXPECT_GT(columns.size(), 2u);
}

TEST(Ui, EveryButtonCentreTapsItsAction) {
  const glm::ivec2 view{1920, 1080};
  Ui ui;
  ui.layout(view);
  std::set<std::string> tools;
  ASSERT_GE(ui.buttons().size(), 19u);
  for (const ButtonView& b : ui.buttons()) {
    const auto a = tap(ui, centre(b), view);
    ASSERT_TRUE(a.has_value()) << b.action;
    EXPECT_EQ(a->name, b.action);
    EXPECT_EQ(a->value, b.value);
    if (b.action.starts_with("tool.")) tools.insert(b.action);
  }
  EXPECT_EQ(tools.size(), 11u);
  const auto play = tap(ui, centre(ui.play_button()), view);
  ASSERT_TRUE(play.has_value());
  EXPECT_EQ(play->name, "timeline.toggle");
}

TEST(Ui, CaptureKeepsADragThatStartedOnAWidget) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  const ButtonView b = ui.buttons()[3];
  const glm::vec2 canvas{900.0f, 300.0f};
  // Down on a button, slide onto the canvas: the moves stay the UI's, and lifting
  // outside the button aborts the tap.
  ASSERT_TRUE(ui.wants(ev(7, PointerPhase::down, centre(b), view)));
  EXPECT_FALSE(ui.handle(ev(7, PointerPhase::down, centre(b), view)));
  EXPECT_TRUE(ui.wants(ev(7, PointerPhase::move, canvas, view)));
  EXPECT_FALSE(ui.handle(ev(7, PointerPhase::move, canvas, view)));
  EXPECT_TRUE(ui.wants(ev(7, PointerPhase::up, canvas, view)));
  EXPECT_FALSE(ui.handle(ev(7, PointerPhase::up, canvas, view)));
  // Released: the same id is free again, and a canvas down is not the UI's.
  EXPECT_FALSE(ui.wants(ev(7, PointerPhase::move, canvas, view)));
  EXPECT_FALSE(ui.wants(ev(8, PointerPhase::down, canvas, view)));
  EXPECT_FALSE(ui.wants(ev(8, PointerPhase::move, centre(b), view)));  // a canvas stroke passing over
  EXPECT_FALSE(ui.wants(ev(8, PointerPhase::up, centre(b), view)));
  // Down on the toolbox panel between buttons: swallowed, no action.
  const glm::vec2 gap{0.5f * (ui.buttons()[0].max.x + ui.buttons()[1].min.x), centre(ui.buttons()[0]).y};
  ASSERT_TRUE(ui.wants(ev(9, PointerPhase::down, gap, view)));
  EXPECT_FALSE(ui.handle(ev(9, PointerPhase::down, gap, view)));
  EXPECT_FALSE(ui.handle(ev(9, PointerPhase::up, gap, view)));
  // Cancel aborts a tap.
  ASSERT_TRUE(ui.wants(ev(10, PointerPhase::down, centre(b), view)));
  EXPECT_FALSE(ui.handle(ev(10, PointerPhase::cancel, centre(b), view)));
  EXPECT_FALSE(ui.wants(ev(10, PointerPhase::up, centre(b), view)));
}

TEST(Ui, TwoFingersTapTwoButtons) {
  const glm::ivec2 view{1920, 1080};
  Ui ui;
  ui.layout(view);
  const ButtonView a = ui.buttons()[0], b = ui.buttons()[12];
  ASSERT_TRUE(ui.wants(ev(1, PointerPhase::down, centre(a), view)));
  ui.handle(ev(1, PointerPhase::down, centre(a), view));
  ASSERT_TRUE(ui.wants(ev(2, PointerPhase::down, centre(b), view)));
  ui.handle(ev(2, PointerPhase::down, centre(b), view));
  auto rb = ui.handle(ev(2, PointerPhase::up, centre(b), view));
  auto ra = ui.handle(ev(1, PointerPhase::up, centre(a), view));
  ASSERT_TRUE(ra && rb);
  EXPECT_EQ(ra->name, a.action);
  EXPECT_EQ(rb->name, b.action);
  EXPECT_EQ(rb->value, b.value);
}

TEST(Ui, TrackDragSeeksToTheTimeUnderTheFinger) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  UiState s;
  s.duration = 40.0;
  ui.set_state(s);
  const float x0 = ui.track_min().x, x1 = ui.track_max().x;
  const float y = 0.5f * (ui.track_min().y + ui.track_max().y);
  auto at = [&](float f) { return glm::vec2(x0 + f * (x1 - x0), y); };
  ASSERT_TRUE(ui.wants(ev(3, PointerPhase::down, at(0.25f), view)));
  auto d = ui.handle(ev(3, PointerPhase::down, at(0.25f), view));
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->name, "timeline.seek");
  EXPECT_NEAR(std::stod(d->value), 10.0, 0.01);
  auto m = ui.handle(ev(3, PointerPhase::move, at(0.5f), view));
  ASSERT_TRUE(m.has_value());
  EXPECT_NEAR(std::stod(m->value), 20.0, 0.01);
  // Dragging past the end (even off the bar) clamps.
  auto past = ui.handle(ev(3, PointerPhase::move, {x1 + 300.0f, 100.0f}, view));
  ASSERT_TRUE(past.has_value());
  EXPECT_EQ(past->value, "40");
  auto before = ui.handle(ev(3, PointerPhase::move, {x0 - 50.0f, y}, view));
  ASSERT_TRUE(before.has_value());
  EXPECT_EQ(before->value, "0");
  EXPECT_FALSE(ui.handle(ev(3, PointerPhase::up, at(0.1f), view)).has_value());
  // The time marker is drawn where the time is.
  s.time = 30.0;
  ui.set_state(s);
  EXPECT_NEAR(ui.x_at(30.0), x0 + 0.75f * (x1 - x0), 1e-3f);
  EXPECT_NEAR(ui.time_at(ui.x_at(12.5)), 12.5, 1e-3);
}

TEST(Ui, UnimplementedToolsAreGreyedAndInert) {
  const glm::ivec2 view{1920, 1080};
  Ui ui;
  ui.layout(view);
  UiState s;
  s.active_tool = "tool.ink";
  s.implemented_tools = {"tool.ink", "tool.brush"};
  ui.set_state(s);
  int disabled = 0;
  for (const ButtonView& b : ui.buttons()) {
    if (b.action == "tool.ink") {
      EXPECT_TRUE(b.active);
    }
    if (b.action == "tool.cut") {
      EXPECT_FALSE(b.enabled);
      EXPECT_FALSE(tap(ui, centre(b), view).has_value());
    }
    if (b.action == "edit.undo") {
      EXPECT_TRUE(b.enabled);
    }
    disabled += !b.enabled;
  }
  EXPECT_EQ(disabled, 9);  // 11 tools, 2 implemented here
  // The greyed look reaches the draw list: icon lines in the disabled colour.
  const glm::vec4 grey = builtin_theme().color("icon_disabled");
  int grey_lines = 0;
  for (const DrawPolyline& l : ui.draw_list().lines) grey_lines += l.color == grey;
  EXPECT_GE(grey_lines, 8);
}

TEST(Ui, DrawListChangesOnlyWithTheState) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  const std::uint64_t r0 = ui.draw_list().revision;
  UiState s;
  ui.set_state(s);
  EXPECT_EQ(ui.draw_list().revision, r0);
  s.playing = true;
  s.events = {{1, 1.0}, {2, 2.0}, {3, 3.0}};
  ui.set_state(s);
  const DrawList& d = ui.draw_list();
  EXPECT_GT(d.revision, r0);
  EXPECT_EQ(ui.play_button().icon, "pause");
  EXPECT_GE(d.rects.size(), ui.buttons().size() + 3);
  int markers = 0;
  for (const DrawPolyline& l : d.lines) {
    for (glm::vec2 p : l.points) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
    markers += l.points.size() == 1 && l.color == builtin_theme().color("event_marker");
  }
  EXPECT_EQ(markers, 3);
}

// Event markers: a tap goes to the event, a drag moves it; the event button adds an event
// at the playhead or removes the one there.
TEST(Ui, EventMarkersAreTappedAndDraggedAndTheEventButtonFollowsThePlayhead) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  UiState s;
  s.duration = 10.0;
  s.events = {{4, 2.0}, {9, 6.0}};
  s.time = 1.0;
  ui.set_state(s);
  const float cy = 0.5f * (ui.track_min().y + ui.track_max().y);
  // A tap on (near) the second marker.
  auto a = tap(ui, {ui.x_at(6.0) + 3.0f, cy}, view);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->name, "timeline.goto_event");
  EXPECT_EQ(a->value, "9");
  // A drag of the first marker to 3.5 s.
  const auto down = ev(2, PointerPhase::down, {ui.x_at(2.0), cy}, view);
  ASSERT_TRUE(ui.wants(down));
  EXPECT_FALSE(ui.handle(down));
  EXPECT_FALSE(ui.handle(ev(2, PointerPhase::move, {ui.x_at(3.0), cy}, view)));
  auto moved = ui.handle(ev(2, PointerPhase::up, {ui.x_at(3.5), cy}, view));
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->name, "timeline.move_event");
  EXPECT_EQ(moved->value.substr(0, 2), "4 ");
  EXPECT_NEAR(std::stod(moved->value.substr(2)), 3.5, 0.02);
  // Elsewhere on the track the finger scrubs the playhead (from its down on).
  const auto scrub = ev(5, PointerPhase::down, {ui.x_at(8.0), cy}, view);
  ASSERT_TRUE(ui.wants(scrub));
  auto seek = ui.handle(scrub);
  ASSERT_TRUE(seek);
  EXPECT_EQ(seek->name, "timeline.seek");
  ui.handle(ev(5, PointerPhase::up, {ui.x_at(8.0), cy}, view));
  // The event button: adds away from events, removes the one at the playhead.
  auto add = tap(ui, centre(ui.event_button()), view);
  ASSERT_TRUE(add);
  EXPECT_EQ(add->name, "timeline.add_event");
  s.time = 6.0;
  ui.set_state(s);
  auto remove = tap(ui, centre(ui.event_button()), view);
  ASSERT_TRUE(remove);
  EXPECT_EQ(remove->name, "timeline.remove_event");
  EXPECT_EQ(remove->value, "9");
  expect_sane_layout(ui, view);
}

TEST(Ui, PlayModeShowsOnlyWhatPlayNeeds) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  UiState s;
  s.events = {{1, 2.0}};
  s.play_mode = true;
  ui.set_state(s);
  std::set<std::string> shown;
  for (const ButtonView& b : ui.buttons()) shown.insert(b.action);
  EXPECT_EQ(shown, (std::set<std::string>{"mode.create", "camera.reset"}));
  EXPECT_EQ(ui.event_button().max, ui.event_button().min);  // no event button
  // A marker tap still goes to its event; a drag does not move it.
  const float cy = 0.5f * (ui.track_min().y + ui.track_max().y);
  const auto down = ev(3, PointerPhase::down, {ui.x_at(2.0), cy}, view);
  ASSERT_TRUE(ui.wants(down));
  ui.handle(down);
  auto up = ui.handle(ev(3, PointerPhase::up, {ui.x_at(4.0), cy}, view));
  ASSERT_TRUE(up);
  EXPECT_EQ(up->name, "timeline.goto_event");
  // Back to creation mode: the whole toolbox again.
  s.play_mode = false;
  ui.set_state(s);
  EXPECT_GT(ui.buttons().size(), 20u);
  expect_sane_layout(ui, view);
}

// The texture tool's colours: each swatch button shows its colour as a disc and taps its
// texture.color action.
TEST(Ui, SwatchButtonsShowTheirColour) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  int swatches = 0;
  for (const ButtonView& b : ui.buttons()) {
    if (!b.swatch) continue;
    ++swatches;
    EXPECT_EQ(b.action, "texture.color");
    const glm::vec2 c = 0.5f * (b.min + b.max);
    bool drawn = false;
    for (const DrawPolyline& l : ui.draw_list().lines)
      drawn = drawn || (l.points.size() == 1 && glm::length(l.points[0] - c) < 0.5f && l.color == *b.swatch &&
                        l.width > 0.3f * (b.max.x - b.min.x));
    EXPECT_TRUE(drawn) << b.value;
    const auto a = tap(ui, c, view);
    ASSERT_TRUE(a.has_value());
    EXPECT_EQ(a->value, b.value);
  }
  EXPECT_GE(swatches, 3);
}

TEST(Ui, EveryBuiltInButtonHasAnIcon) {
  const IconSet& icons = builtin_icons();
  for (const GroupSpec& g : builtin_layout().toolbox.groups)
    for (const ButtonSpec& b : g.buttons) EXPECT_TRUE(icons.contains(b.icon)) << b.icon;
  EXPECT_TRUE(icons.contains("play"));
  EXPECT_TRUE(icons.contains("pause"));
  for (const auto& [name, lines] : icons)
    for (const IconPolyline& l : lines)
      for (glm::vec2 p : l.points) EXPECT_TRUE(p.x >= 0.0f && p.x <= 1.0f && p.y >= 0.0f && p.y <= 1.0f) << name;
}

// The toolbox's tool buttons come from the tool table, in table order, with the rows' icons:
// a tool added to a table gets its button without any layout edit.
TEST(Ui, ToolButtonsComeFromTheToolTable) {
  std::vector<std::string> table_actions, shown;
  for (const ToolInfo& row : builtin_tools().rows()) table_actions.push_back("tool." + std::string(row.name));
  const Ui builtin;
  for (const ButtonView& b : builtin.buttons())
    if (b.action.starts_with("tool.")) shown.push_back(b.action);
  EXPECT_EQ(shown, table_actions);

  ToolTable table = builtin_tools();
  table.add({"stamp", "generic", "Stamp: a throwaway tool.", {}, nullptr});
  const ActionRegistry actions = make_action_registry(table);
  Ui ui(table, actions);
  ui.layout({1280, 800});
  const ButtonView* stamp = nullptr;
  for (const ButtonView& b : ui.buttons())
    if (b.action == "tool.stamp") stamp = &b;
  ASSERT_NE(stamp, nullptr);
  EXPECT_EQ(stamp->icon, "generic");
  // Unavailable (no maker): greyed once the session says which tools work.
  UiState st = ui.state();
  st.implemented_tools = {"tool.ink"};
  ui.set_state(st);
  for (const ButtonView& b : ui.buttons())
    if (b.action == "tool.stamp") EXPECT_FALSE(b.enabled);
  expect_sane_layout(ui, {1280, 800});
}

TEST(Ui, AToolsGroupListsNoButtonsOfItsOwn) {
  const std::string layout = R"({"format":"bio-sketch-layout","version":1,"toolbox":{"groups":[
      {"name":"tools","tools":true,"buttons":[{"action":"tool.ink","icon":"ink"}]}]},"timeline":{}})";
  auto r = parse_layout(layout, "l.json", builtin_tools(), builtin_actions());
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("l.json"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("groups[0].buttons"), std::string::npos) << r.error();
}

class UiFiles : public ::testing::Test {
protected:
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bs_ui_test_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
};

TEST_F(UiFiles, TheShippedFilesLoad) {
  Ui ui;
  const std::string root = BIOSKETCH_SOURCE_ROOT;
  auto r = ui.load(root + "/ui/layout.json", root + "/ui/theme.json");
  EXPECT_TRUE(r.has_value()) << r.error();
}

TEST_F(UiFiles, BadLayoutFilesAreRefusedWithTheFileAndReasonAndTheOldLayoutStays) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  const auto before = ui.buttons();
  const std::string theme = std::string(BIOSKETCH_SOURCE_ROOT) + "/ui/theme.json";

  auto missing = ui.load((dir / "nope.json").string(), theme);
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().find("nope.json"), std::string::npos) << missing.error();

  const std::string broken = write("broken.json", "{ \"format\": \"bio-sketch-layout\", ");
  auto r1 = ui.load(broken, theme);
  ASSERT_FALSE(r1.has_value());
  EXPECT_NE(r1.error().find("broken.json"), std::string::npos) << r1.error();
  EXPECT_NE(r1.error().find("malformed JSON at line 1"), std::string::npos) << r1.error();

  const std::string small = write("small.json", R"({"format":"bio-sketch-layout","version":1,
    "toolbox":{"button_mm":6,"groups":[{"buttons":[{"action":"tool.ink","icon":"ink"}]}]},"timeline":{}})");
  auto r2 = ui.load(small, theme);
  ASSERT_FALSE(r2.has_value());
  EXPECT_NE(r2.error().find(": toolbox.button_mm: 6 is smaller than min_touch_mm (10)"), std::string::npos) << r2.error();

  const std::string unknown = write("unknown.json", R"({"format":"bio-sketch-layout","version":1,
    "toolbox":{"groups":[{"buttons":[{"action":"tool.teleport","icon":"ink"}]}]},"timeline":{}})");
  auto r3 = ui.load(unknown, theme);
  ASSERT_FALSE(r3.has_value());
  EXPECT_NE(r3.error().find("tool.teleport"), std::string::npos) << r3.error();
  EXPECT_NE(r3.error().find("buttons[0].action"), std::string::npos) << r3.error();

  const std::string bad_swatch = write("swatch.json", R"({"format":"bio-sketch-layout","version":1,
    "toolbox":{"groups":[{"buttons":[{"action":"texture.color","value":"ink","icon":"swatch","swatch":"pink"}]}]},
    "timeline":{}})");
  auto r5 = ui.load(bad_swatch, theme);
  ASSERT_FALSE(r5.has_value());
  EXPECT_NE(r5.error().find("buttons[0].swatch"), std::string::npos) << r5.error();

  const std::string bad_theme = write("theme.json", R"({"format":"bio-sketch-theme","version":1,"colors":{"panel":"red"}})");
  auto r4 = ui.load(std::string(BIOSKETCH_SOURCE_ROOT) + "/ui/layout.json", bad_theme);
  ASSERT_FALSE(r4.has_value());
  EXPECT_NE(r4.error().find(": colors.panel: expected a colour"), std::string::npos) << r4.error();

  ASSERT_EQ(ui.buttons().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(ui.buttons()[i].action, before[i].action);
    EXPECT_EQ(ui.buttons()[i].min, before[i].min);
  }
}

// Every refusal names the file and the place inside it, down to a button's member.
std::string layout_refusal(const std::string& toolbox) {
  const std::string text = R"({"format":"bio-sketch-layout","version":1,"toolbox":)" + toolbox + R"(,"timeline":{}})";
  auto r = parse_layout(text, "ui/layout.json", builtin_tools(), builtin_actions());
  return r ? std::string("(accepted)") : r.error();
}

TEST(UiSpec, RefusalsNameThePlaceInsideAButton) {
  const std::string two_groups_head =
      R"({"groups":[{"buttons":[{"action":"tool.ink","icon":"ink"}]},{"name":"b","buttons":[{"action":"tool.ink","icon":"ink"},)";
  EXPECT_EQ(layout_refusal(two_groups_head + R"({"action":"camera.zoom","value":"-2","icon":"zoom"}]}]})"),
            "ui/layout.json: toolbox.groups[1].buttons[1].value: camera.zoom: -2 must be > 0");
  EXPECT_EQ(layout_refusal(two_groups_head + R"({"action":"tool.hammer","icon":"ink"}]}]})"),
            "ui/layout.json: toolbox.groups[1].buttons[1].action: \"tool.hammer\" is not a known action (docs/actions.md)");
  EXPECT_EQ(layout_refusal(two_groups_head + R"({"action":"tool.ink","icon":"ink","colour":"#fff"}]}]})"),
            "ui/layout.json: toolbox.groups[1].buttons[1].colour: unknown field for a button");
  EXPECT_EQ(layout_refusal(two_groups_head + R"({"action":"tool.ink","icon":7}]}]})"),
            "ui/layout.json: toolbox.groups[1].buttons[1].icon: expected a string, got number 7");
  EXPECT_EQ(layout_refusal(two_groups_head + R"({"action":"texture.color","value":"ink","icon":"swatch","swatch":"#12345"}]}]})"),
            "ui/layout.json: toolbox.groups[1].buttons[1].swatch: expected a colour \"#rrggbb\" or \"#rrggbbaa\", got "
            "string \"#12345\"");
  EXPECT_EQ(layout_refusal(R"({"groups":[{"buttons":[]}]})"),
            "ui/layout.json: toolbox.groups[0].buttons: expected an array of 1 to 64 elements, got an array of 0");
  EXPECT_EQ(layout_refusal(R"({"columns":2.5,"groups":[]})"), "ui/layout.json: toolbox.columns: expected an integer, got number 2.5");
  EXPECT_EQ(layout_refusal(R"({"gap_mm":-1,"groups":[]})"), "ui/layout.json: toolbox.gap_mm: -1 is outside [0,50]");
  EXPECT_EQ(layout_refusal(R"({"groups":[{"buttons":[{"action":"tool.ink","icon":"ink"}]}],"groups":[]})"),
            "ui/layout.json: toolbox.groups: appears twice");

  auto theme = parse_theme(R"({"format":"bio-sketch-theme","version":1,"colors":{},"line_mm":{"icon":40}})", "t.json");
  ASSERT_FALSE(theme);
  EXPECT_EQ(theme.error(), "t.json: line_mm.icon: 40 is outside [0.01,20]");
  auto icons = parse_icons(R"({"format":"bio-sketch-icons","version":1,"icons":{"ink":[{"line":[[0,0],[0.5,2]]}]}})", "i.json");
  ASSERT_FALSE(icons);
  EXPECT_EQ(icons.error(), "i.json: icons.ink[0].line[1][1]: 2 is outside [-0.5,1.5]");
  auto version = parse_icons(R"({"format":"bio-sketch-icons","version":2,"icons":{}})", "i.json");
  ASSERT_FALSE(version);
  EXPECT_EQ(version.error(), "i.json: version: version 2 is not supported (this build reads version 1)");
}

TEST_F(UiFiles, AnUnknownIconIsRefusedAtItsButton) {
  Ui ui;
  const std::string path = write("icon.json", R"({"format":"bio-sketch-layout","version":1,
    "toolbox":{"groups":[{"buttons":[{"action":"tool.ink","icon":"ink"},{"action":"tool.brush","icon":"quill"}]}]},
    "timeline":{}})");
  auto r = ui.load(path, std::string(BIOSKETCH_SOURCE_ROOT) + "/ui/theme.json");
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error(), path + ": toolbox.groups[0].buttons[1].icon: \"quill\" is not a known icon (ui/icons.json)");
}

TEST_F(UiFiles, ALoadedLayoutReplacesTheButtons) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  const std::string two = write("two.json", R"({"format":"bio-sketch-layout","version":1,
    "toolbox":{"groups":[{"buttons":[{"action":"tool.ink","icon":"ink"},
                                     {"action":"shape.category","value":"skin","icon":"skin"}]}]},"timeline":{}})");
  auto r = ui.load(two, std::string(BIOSKETCH_SOURCE_ROOT) + "/ui/theme.json");
  ASSERT_TRUE(r.has_value()) << r.error();
  ASSERT_EQ(ui.buttons().size(), 2u);
  auto a = tap(ui, centre(ui.buttons()[1]), view);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->name, "shape.category");
  EXPECT_EQ(a->value, "skin");
}

// The hint: a rounded panel centred above the timeline bar with the text in the theme's
// colour, lines of at most 55 characters, clear of the toolbox, passive to touch.
TEST(UiHint, APanelAboveTheTimelineHoldsTheWrappedText) {
  for (const glm::ivec2 view : {glm::ivec2{1280, 800}, glm::ivec2{1920, 1080}, glm::ivec2{800, 1280}}) {
    Ui ui;
    ui.layout(view);
    const std::size_t rects_without = ui.draw_list().rects.size();
    UiState st;
    st.hint = "Start the arrow on a cell, then draw where it should go; lift the pen to finish the arrow.";
    ui.set_state(st);
    const HintView& h = ui.hint();
    ASSERT_TRUE(h.shown) << "no font? install fonts-dejavu-core";
    ASSERT_NE(h.text, nullptr);
    // Above the bar, centred, inside the view, not over the toolbox.
    EXPECT_LT(h.max.y, ui.track_min().y);
    EXPECT_GT(h.max.y, ui.track_min().y - 10.0f * ui.px_per_mm());
    EXPECT_NEAR(0.5f * (h.min.x + h.max.x), 0.5f * float(view.x), 1.0f);
    EXPECT_GE(h.min.x, 0.0f);
    EXPECT_LE(h.max.x, float(view.x));
    for (const ButtonView& b : ui.buttons()) EXPECT_FALSE(overlap(h.min, h.max, b.min, b.max)) << b.action;
    EXPECT_GE(h.text_min.x, h.min.x);
    EXPECT_LE(h.text_max.x, h.max.x);
    EXPECT_GE(h.text_min.y, h.min.y);
    EXPECT_LE(h.text_max.y, h.max.y);
    // 88 characters: two lines of at most 55 (the kiosk guideline).
    ASSERT_GE(h.text->lines.size(), 2u);
    for (const TextLine& l : h.text->lines) EXPECT_LE(l.chars, 55);
    // Readable: capitals about 4 mm tall at the table's metric.
    const float cap_px = 4.0f * ui.px_per_mm();
    EXPECT_NEAR(float(h.text->font_px) * 0.729f, cap_px, 0.8f);

    const DrawList& d = ui.draw_list();
    ASSERT_EQ(d.rects.size(), rects_without + 1);
    EXPECT_EQ(d.rects.back().min, h.min);
    EXPECT_EQ(d.rects.back().fill, builtin_theme().color("hint_panel"));
    ASSERT_EQ(d.texts.size(), 1u);
    EXPECT_EQ(d.texts[0].color, builtin_theme().color("text"));
    EXPECT_EQ(d.texts[0].glyphs.size(), h.text->quads.size());
    for (const DrawGlyph& g : d.texts[0].glyphs) {
      EXPECT_GE(g.min.x, h.min.x);
      EXPECT_LE(g.max.x, h.max.x);
      EXPECT_GE(g.min.y, h.min.y);
      EXPECT_LE(g.max.y, h.max.y);
      EXPECT_EQ(g.min, glm::round(g.min)) << "glyphs sit on whole pixels";
    }
    ASSERT_NE(d.atlas.pixels, nullptr);
    EXPECT_EQ(d.atlas.size, ui.text_engine()->atlas().size());
    EXPECT_EQ(d.atlas.revision, ui.text_engine()->atlas().revision());

    // Passive: a touch on the hint is the canvas's.
    EXPECT_FALSE(ui.wants(ev(3, PointerPhase::down, 0.5f * (h.min + h.max), view)));
  }
}

TEST(UiHint, NoHintDrawsExactlyWhatTheUiDrewBefore) {
  const glm::ivec2 view{1280, 800};
  Ui plain;
  plain.layout(view);
  Ui hinted;
  hinted.layout(view);
  UiState st;
  st.hint = "Tap a shape to fill it";
  hinted.set_state(st);
  EXPECT_TRUE(hinted.hint().shown);
  st.hint.clear();
  hinted.set_state(st);
  EXPECT_FALSE(hinted.hint().shown);
  const DrawList& a = plain.draw_list();
  const DrawList& b = hinted.draw_list();
  EXPECT_TRUE(b.texts.empty());
  EXPECT_EQ(b.atlas.pixels, nullptr);
  ASSERT_EQ(a.rects.size(), b.rects.size());
  for (std::size_t i = 0; i < a.rects.size(); ++i) EXPECT_EQ(a.rects[i].min, b.rects[i].min);
  EXPECT_EQ(a.lines.size(), b.lines.size());
  // A Ui that never showed text never made a text engine (never looked for a font).
  EXPECT_EQ(plain.text_engine(), nullptr);
}

TEST(UiHint, AStillHintCostsNoShapingWhenTheDrawListIsRebuilt) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  UiState st;
  st.hint = "Paint a region, then lift the pen";
  ui.set_state(st);
  ui.draw_list();
  ASSERT_NE(ui.text_engine(), nullptr);
  const std::size_t made = ui.text_engine()->stats().layouts_made;
  const std::uint64_t atlas = ui.draw_list().atlas.revision;
  for (int i = 1; i <= 20; ++i) {  // playback: the time marker moves every frame
    st.time = 0.05 * i;
    ui.set_state(st);
    EXPECT_EQ(ui.draw_list().texts.size(), 1u);
  }
  EXPECT_EQ(ui.text_engine()->stats().layouts_made, made);
  EXPECT_EQ(ui.draw_list().atlas.revision, atlas);
  // A resize lays the hint out again (the width beside the toolbox changed)...
  ui.layout({1000, 700});
  EXPECT_TRUE(ui.hint().shown);
  EXPECT_NEAR(0.5f * (ui.hint().min.x + ui.hint().max.x), 500.0f, 1.0f);
}

TEST(UiHint, WithoutAFontTheUiWorksAndShowsNoHint) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  FontLookup missing;
  missing.use_fontconfig = false;
  missing.fallback_paths = {"/nonexistent/bio-sketch/NoSuchFont.ttf"};
  ui.set_font(missing);
  ui.layout(view);
  const std::size_t rects = ui.draw_list().rects.size();
  UiState st;
  st.hint = "Start the arrow on a cell";
  st.active_tool = "tool.ink";
  ui.set_state(st);
  EXPECT_FALSE(ui.hint().shown);
  const DrawList& d = ui.draw_list();
  EXPECT_TRUE(d.texts.empty());
  EXPECT_EQ(d.rects.size(), rects);  // no empty panel either
  // Everything else still works.
  const auto a = tap(ui, centre(ui.buttons()[0]), view);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->name, ui.buttons()[0].action);
}

TEST(UiHint, BadHintTextIsShownNotFatal) {
  const glm::ivec2 view{1280, 800};
  Ui ui;
  ui.layout(view);
  UiState st;
  for (const std::string& text : {std::string("\xFF\xFE bad \xC3"), std::string(5000, 'x'), std::string("   "),
                                 std::string("a\n\n\nb"), std::string(1, '\0')}) {
    st.hint = text;
    ui.set_state(st);
    const DrawList& d = ui.draw_list();
    if (ui.hint().shown) {
      EXPECT_LE(ui.hint().max.x, float(view.x));
      EXPECT_LE(ui.hint().text->lines.size(), 3u);  // a runaway hint ends in an ellipsis
      EXPECT_GT(ui.hint().min.y, 0.0f);
      for (const DrawGlyph& g : d.texts.at(0).glyphs) ASSERT_TRUE(std::isfinite(g.min.x) && std::isfinite(g.min.y));
    } else {
      EXPECT_TRUE(d.texts.empty());
    }
  }
}

}  // namespace
}  // namespace bs::ui
