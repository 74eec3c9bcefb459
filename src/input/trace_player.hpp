#pragma once
// TracePlayer: replays a Trace into the fixed-step simulation. The core calls due(t) once
// per simulation step with that step's time; every event whose time t_e satisfies
// t_e <= t (+ kTimeTolerance) and was not yet delivered comes back, in file order. So an
// event is delivered at the first step whose time is >= t_e, whatever the frame rate,
// and replaying twice gives the same deliveries. The events keep their own times (a
// stroke sampled between steps keeps its drawing speed).
//
// kTimeTolerance absorbs decimal rounding: a hand-written "t":0.05 is the 3rd step at
// 60 Hz although 3 * (1/60) rounds to 0.049999999999999996.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "input/trace.hpp"

namespace bs {

class TracePlayer {
public:
  static constexpr double kTimeTolerance = 1e-9;

  explicit TracePlayer(Trace trace);

  // Events due at simulation time `sim_time` not delivered before; empty for NaN.
  std::vector<InputEvent> due(double sim_time);
  bool finished() const { return m_next >= m_trace.events.size(); }
  // Time of the last event (0 for an empty trace).
  double end_time() const;
  std::size_t delivered() const { return m_next; }
  void rewind() { m_next = 0; }
  const Trace& trace() const { return m_trace; }

  // Index of the fixed step (time = step * step_seconds) at which an event at `t` is due.
  static std::int64_t delivery_step(double t, double step_seconds);

private:
  Trace m_trace;
  std::size_t m_next = 0;
};

}  // namespace bs
