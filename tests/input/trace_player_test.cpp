#include "input/trace_player.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/sim_clock.hpp"

namespace bs {
namespace {

PointerEvent pen(PointerPhase phase, double t, float x = 0.5f) {
  PointerEvent e;
  e.source = PointerSource::pen;
  e.phase = phase;
  e.pos = {x, 0.5f};
  e.time = t;
  return e;
}

Trace sample_trace() {
  Trace trace;
  trace.events = {
      ActionEvent{"tool.brush", "", 0.0},
      pen(PointerPhase::down, 0.0),
      pen(PointerPhase::move, 0.01, 0.51f),   // between steps 0 and 1
      pen(PointerPhase::move, 0.012, 0.52f),  // same step
      pen(PointerPhase::move, 0.05, 0.53f),   // exactly step 3 in decimal
      pen(PointerPhase::up, 0.05, 0.53f),
      ActionEvent{"timeline.seek", "1.5", 1.0},
  };
  return trace;
}

TEST(TracePlayer, DeliversAtTheFirstStepAtOrAfterEachTime) {
  TracePlayer player(sample_trace());
  EXPECT_DOUBLE_EQ(player.end_time(), 1.0);
  SimClock clock;
  std::vector<std::pair<std::int64_t, std::size_t>> deliveries;  // step, event index
  std::size_t index = 0;
  while (!player.finished() && clock.steps() < 1000) {
    for (const InputEvent& e : player.due(clock.now())) {
      EXPECT_LE(event_time(e), clock.now() + TracePlayer::kTimeTolerance);
      // Not one step late: the previous step was before the event.
      if (clock.steps() > 0) {
        EXPECT_GT(event_time(e), clock.now() - kSimStep + TracePlayer::kTimeTolerance);
      }
      deliveries.emplace_back(clock.steps(), index++);
    }
    clock.advance();
  }
  ASSERT_TRUE(player.finished());
  const std::vector<std::pair<std::int64_t, std::size_t>> expected = {
      {0, 0}, {0, 1}, {1, 2}, {1, 3}, {3, 4}, {3, 5}, {60, 6}};
  EXPECT_EQ(deliveries, expected);
  EXPECT_TRUE(player.due(1e9).empty());
}

TEST(TracePlayer, KeepsFileOrderAndEventTimes) {
  TracePlayer player(sample_trace());
  const auto first = player.due(kSimStep);
  ASSERT_EQ(first.size(), 4u);
  EXPECT_TRUE(std::holds_alternative<ActionEvent>(first[0]));
  EXPECT_EQ(std::get<PointerEvent>(first[1]).phase, PointerPhase::down);
  EXPECT_DOUBLE_EQ(std::get<PointerEvent>(first[2]).time, 0.01);  // not moved to the step time
  EXPECT_FLOAT_EQ(std::get<PointerEvent>(first[3]).pos.x, 0.52f);
  EXPECT_EQ(player.delivered(), 4u);
}

TEST(TracePlayer, IsDeterministicWhateverTheCallPattern) {
  // One call per step vs. a late catch-up call: the same events in the same order.
  TracePlayer a(sample_trace()), b(sample_trace());
  std::vector<InputEvent> got_a, got_b;
  for (int step = 0; step <= 60; ++step)
    for (auto& e : a.due(step * kSimStep)) got_a.push_back(e);
  for (auto& e : b.due(60 * kSimStep)) got_b.push_back(e);
  ASSERT_EQ(got_a.size(), got_b.size());
  for (std::size_t i = 0; i < got_a.size(); ++i) EXPECT_EQ(event_time(got_a[i]), event_time(got_b[i]));
  a.rewind();
  EXPECT_FALSE(a.finished());
  EXPECT_EQ(a.due(60 * kSimStep).size(), got_a.size());
}

TEST(TracePlayer, EmptyTraceAndNanTime) {
  TracePlayer empty{Trace{}};
  EXPECT_TRUE(empty.finished());
  EXPECT_EQ(empty.end_time(), 0.0);
  EXPECT_TRUE(empty.due(10.0).empty());
  TracePlayer p(sample_trace());
  EXPECT_TRUE(p.due(std::nan("")).empty());
  EXPECT_EQ(p.delivered(), 0u);
}

TEST(TracePlayer, DeliveryStepMatchesDue) {
  EXPECT_EQ(TracePlayer::delivery_step(0.0, kSimStep), 0);
  EXPECT_EQ(TracePlayer::delivery_step(0.01, kSimStep), 1);
  EXPECT_EQ(TracePlayer::delivery_step(0.05, kSimStep), 3);
  EXPECT_EQ(TracePlayer::delivery_step(1.0, kSimStep), 60);
  EXPECT_EQ(TracePlayer::delivery_step(1.0 + 1e-6, kSimStep), 61);
  for (int i = 0; i < 5000; ++i) {
    const double t = i * 0.00731;
    const std::int64_t k = TracePlayer::delivery_step(t, kSimStep);
    EXPECT_LE(t, double(k) * kSimStep + TracePlayer::kTimeTolerance);
    if (k > 0) {
      EXPECT_GT(t, double(k - 1) * kSimStep + TracePlayer::kTimeTolerance);
    }
  }
}

}  // namespace
}  // namespace bs
