#include "edit/action_vocabulary.hpp"
#include "input/trace_recorder.hpp"

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/sim_clock.hpp"
#include "input/trace_player.hpp"

namespace bs {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("bs_recorder_test_" + std::to_string(::getpid()));
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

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
  TempDir dir;
  const fs::path file = dir.path / "session.json";
  {
    TraceRecorder rec(file, {1280, 800}, 99, builtin_actions());
    EXPECT_TRUE(rec.record(ActionEvent{"tool.brush", "", 0.0}));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::move, 0.0, {0.4f, 0.4f})));  // hover
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::down, kSimStep, {0.4f, 0.4f})));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::move, 2 * kSimStep, {0.45f, 0.4f})));
    EXPECT_TRUE(rec.record(pointer(PointerSource::pen, PointerPhase::up, 3 * kSimStep, {0.5f, 0.4f})));
    EXPECT_TRUE(rec.record(ActionEvent{"timeline.seek", "2.50", 4 * kSimStep}));
    ASSERT_TRUE(rec.flush());
    EXPECT_FALSE(rec.dirty());
    EXPECT_EQ(rec.dropped(), 0u);
    auto back = load_trace(file, builtin_actions());
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_EQ(back->seed, 99u);
    ASSERT_EQ(back->events.size(), 6u);
    EXPECT_EQ(serialize_trace(*back, builtin_actions()), serialize_trace(rec.trace(), builtin_actions()));
    EXPECT_EQ(std::get<ActionEvent>(back->events[5]).value, "2.5");  // canonical
  }
}

TEST(TraceRecorder, SanitisesAndDropsWhatWouldNotLoad) {
  TempDir dir;
  TraceRecorder rec(dir.path / "s.json", {800, 600}, 1, builtin_actions());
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
  ASSERT_TRUE(rec.flush());
  EXPECT_TRUE(load_trace(dir.path / "s.json", builtin_actions()));
}

TEST(TraceRecorder, FlushesPeriodicallyAndOnDestruction) {
  TempDir dir;
  const fs::path file = dir.path / "p.json";
  {
    TraceRecorder rec(file, {1280, 800}, 0, builtin_actions(), TraceRecorderSettings{1.0});
    rec.record(ActionEvent{"tool.ink", "", 0.0});
    ASSERT_TRUE(rec.maybe_flush(0.5));
    EXPECT_FALSE(fs::exists(file));  // not due yet
    ASSERT_TRUE(rec.maybe_flush(1.0));
    ASSERT_TRUE(fs::exists(file));
    EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 1u);
    rec.record(ActionEvent{"edit.undo", "", 1.2});
    ASSERT_TRUE(rec.maybe_flush(1.5));  // within the interval of the last save
    EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 1u);
  }
  EXPECT_EQ(load_trace(file, builtin_actions())->events.size(), 2u);  // the destructor saved the rest
}

TEST(TraceRecorder, ReplayOfARecordingDeliversAtTheSameSteps) {
  // Live: events reach the core at step k stamped with times in (step k-1, step k].
  TempDir dir;
  const fs::path file = dir.path / "r.json";
  std::vector<std::int64_t> live_steps;
  {
    TraceRecorder rec(file, {1280, 800}, 3, builtin_actions());
    for (int k = 1; k <= 30; ++k) {
      const double t = (k - 0.3) * kSimStep;
      const auto phase = k == 1 ? PointerPhase::down : k == 30 ? PointerPhase::up : PointerPhase::move;
      ASSERT_TRUE(rec.record(pointer(PointerSource::touch, phase, t, {0.01f * k, 0.5f}, 1 << 20)));
      live_steps.push_back(k);
    }
    ASSERT_TRUE(rec.flush());
  }
  auto trace = load_trace(file, builtin_actions());
  ASSERT_TRUE(trace);
  TracePlayer player(*trace);
  std::vector<std::int64_t> replay_steps;
  for (std::int64_t k = 0; !player.finished(); ++k)
    for (std::size_t i = player.due(double(k) * kSimStep).size(); i > 0; --i) replay_steps.push_back(k);
  EXPECT_EQ(replay_steps, live_steps);
}

}  // namespace
}  // namespace bs
