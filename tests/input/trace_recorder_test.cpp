#include "input/trace_recorder.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "edit/action_vocabulary.hpp"

#include "core/sim_clock.hpp"
#include "input/trace_player.hpp"

namespace bs {
namespace {

PointerEvent pointer(PointerSource s, PointerPhase phase, double t, glm::vec2 pos, std::int32_t id = 0) {
  PointerEvent e;
  e.source = s;
  e.phase = phase;
  e.pos = pos;
  e.time = t;
  e.id = id;
  return e;
}

TEST(TraceRecorder, RecordsWhatLoadsBackIdentically) {
  {
    TraceRecorder rec({1280, 800}, 99, builtin_actions());
    EXPECT_TRUE(rec.record(ActionEvent{"tool.brush", "", 0.0}));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::move, 0.0, {0.4f, 0.4f})));  // hover
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::down, kSimStep, {0.4f, 0.4f})));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::move, 2 * kSimStep, {0.45f, 0.4f})));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::up, 3 * kSimStep, {0.5f, 0.4f})));
    EXPECT_TRUE(rec.record(ActionEvent{"timeline.seek", "2.50", 4 * kSimStep}));
    EXPECT_EQ(rec.dropped(), 0u);
    // The text joined from the lines kept as recorded is the trace's serialisation.
    EXPECT_EQ(rec.text(), serialize_trace(rec.trace(), builtin_actions()));
    auto back = parse_trace(rec.text(), "session.json", builtin_actions());
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_EQ(back->seed, 99u);
    ASSERT_EQ(back->events.size(), 6u);
    EXPECT_EQ(serialize_trace(*back, builtin_actions()), serialize_trace(rec.trace(), builtin_actions()));
    EXPECT_EQ(std::get<ActionEvent>(back->events[5]).value, "2.5");  // canonical
  }
}

TEST(TraceRecorder, SanitisesAndDropsWhatWouldNotLoad) {
  TraceRecorder rec({800, 600}, 1, builtin_actions());
  // Dragged past the window edge: clamped, not dropped.
  EXPECT_TRUE(rec.record(pointer(PointerSource::mouse, PointerPhase::down, 0.1, {-0.2f, 1.3f})));
  EXPECT_EQ(std::get<PointerEvent>(rec.trace().events.back()).pos, glm::vec2(0.0f, 1.0f));
  // A time from before the previous event is raised to it.
  EXPECT_TRUE(rec.record(pointer(PointerSource::mouse, PointerPhase::up, 0.05, {0.5f, 0.5f})));
  EXPECT_EQ(event_time(rec.trace().events.back()), 0.1);
  // Unrecoverable: NaN, phase errors, unknown actions, bad values.
  EXPECT_FALSE(rec.record(pointer(PointerSource::pen, PointerPhase::down, 0.2, {std::nanf(""), 0.5f})));
  EXPECT_FALSE(rec.record(pointer(PointerSource::touch, PointerPhase::up, 0.2, {0.5f, 0.5f}, 5)));
  EXPECT_FALSE(rec.record(pointer(PointerSource::touch, PointerPhase::move, 0.2, {0.5f, 0.5f}, 5)));
  EXPECT_FALSE(rec.record(ActionEvent{"tool.hammer", "", 0.3}));
  EXPECT_FALSE(rec.record(ActionEvent{"camera.zoom", "-1", 0.3}));
  EXPECT_FALSE(rec.record(ActionEvent{"tool.ink", "", std::nan("")}));
  EXPECT_EQ(rec.dropped(), 6u);
  EXPECT_EQ(rec.trace().events.size(), 2u);
  EXPECT_TRUE(parse_trace(rec.text(), "s.json", builtin_actions()));
}

// A right drag with Shift held, and a hover: what the live SDL path sends. The recording
// is version 2 and gives back the buttons and modifiers; what the core would read the
// same way is sanitised, a contact down with no button is dropped.
TEST(TraceRecorder, KeepsButtonsAndModifiers) {
  TraceRecorder rec({1280, 800}, 4, builtin_actions());
  auto mouse = [](PointerPhase phase, double t, float x, std::uint8_t buttons, std::uint8_t mods) {
    PointerEvent e = pointer(PointerSource::mouse, phase, t, {x, 0.5f});
    e.buttons = buttons;
    e.modifiers = mods;
    return e;
  };
  EXPECT_TRUE(rec.record(mouse(PointerPhase::move, 0.0, 0.1f, kButtonPrimary, 0)));  // hover: buttons cleared
  EXPECT_TRUE(rec.record(mouse(PointerPhase::down, 0.1, 0.2f, kButtonSecondary | 0x80, kModShift | 0x40)));
  EXPECT_TRUE(rec.record(mouse(PointerPhase::move, 0.2, 0.3f, kButtonSecondary | kButtonMiddle, kModShift)));
  EXPECT_TRUE(rec.record(mouse(PointerPhase::up, 0.3, 0.4f, kButtonSecondary | kButtonMiddle, 0)));
  PointerEvent finger = pointer(PointerSource::touch, PointerPhase::down, 0.4, {0.5f, 0.5f}, 1 << 20);
  finger.buttons = kButtonSecondary;
  finger.modifiers = kModCtrl;
  EXPECT_TRUE(rec.record(finger));
  EXPECT_FALSE(rec.record(mouse(PointerPhase::down, 0.5, 0.5f, 0, 0)));
  EXPECT_EQ(rec.dropped(), 1u);
  EXPECT_TRUE(rec.text().starts_with("{\"version\":2,")) << rec.text();

  auto back = parse_trace(rec.text(), "buttons.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message() << "\n" << rec.text();
  ASSERT_EQ(back->events.size(), 5u);
  const std::uint8_t buttons[] = {0, kButtonSecondary, kButtonSecondary | kButtonMiddle,
                                  kButtonSecondary | kButtonMiddle, kButtonPrimary};
  const std::uint8_t mods[] = {0, kModShift, kModShift, 0, kModCtrl};
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& p = std::get<PointerEvent>(back->events[i]);
    EXPECT_EQ(p.buttons, buttons[i]) << i;
    EXPECT_EQ(p.modifiers, mods[i]) << i;
    EXPECT_EQ(std::get<PointerEvent>(rec.trace().events[i]).buttons, buttons[i]) << i;
  }
  EXPECT_EQ(serialize_trace(*back, builtin_actions()), rec.text());
}

TEST(TraceRecorder, AnEmptyRecordingIsAValidTrace) {
  TraceRecorder rec({640, 480}, 5, builtin_actions());
  EXPECT_EQ(rec.text(), serialize_trace(rec.trace(), builtin_actions()));
  auto back = parse_trace(rec.text(), "empty.json", builtin_actions());
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(back->view, glm::ivec2(640, 480));
  EXPECT_TRUE(back->events.empty());
}

TEST(TraceRecorder, ReplayOfARecordingDeliversAtTheSameSteps) {
  // Live: events reach the core at step k stamped with times in (step k-1, step k].
  std::vector<std::int64_t> live_steps;
  std::string text;
  {
    TraceRecorder rec({1280, 800}, 3, builtin_actions());
    for (int k = 1; k <= 30; ++k) {
      const double t = (k - 0.3) * kSimStep;
      const auto phase = k == 1 ? PointerPhase::down : k == 30 ? PointerPhase::up : PointerPhase::move;
      ASSERT_TRUE(rec.record(pointer(PointerSource::touch, phase, t, {0.01f * k, 0.5f}, 1 << 20)));
      live_steps.push_back(k);
    }
    text = rec.text();
  }
  auto trace = parse_trace(text, "r.json", builtin_actions());
  ASSERT_TRUE(trace);
  TracePlayer player(*trace);
  std::vector<std::int64_t> replay_steps;
  for (std::int64_t k = 0; !player.finished(); ++k)
    for (std::size_t i = player.due(double(k) * kSimStep).size(); i > 0; --i) replay_steps.push_back(k);
  EXPECT_EQ(replay_steps, live_steps);
}

}  // namespace
}  // namespace bs
