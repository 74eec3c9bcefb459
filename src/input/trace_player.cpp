#include "input/trace_player.hpp"

#include <cmath>

namespace bs {

TracePlayer::TracePlayer(Trace trace) : m_trace(std::move(trace)) {}

std::vector<InputEvent> TracePlayer::due(double sim_time) {
  std::vector<InputEvent> out;
  if (std::isnan(sim_time)) return out;
  while (m_next < m_trace.events.size() &&
         event_time(m_trace.events[m_next]) <= sim_time + kTimeTolerance)
    out.push_back(m_trace.events[m_next++]);
  return out;
}

double TracePlayer::end_time() const {
  return m_trace.events.empty() ? 0.0 : event_time(m_trace.events.back());
}

std::int64_t TracePlayer::delivery_step(double t, double step_seconds) {
  if (!(t > 0.0) || !(step_seconds > 0.0)) return 0;
  // ceil() gives the candidate; the loops make it agree exactly with due()'s comparison
  // of double(step) * step_seconds, which is how SimClock computes step times.
  auto k = static_cast<std::int64_t>(std::ceil(t / step_seconds));
  while (k > 0 && t <= double(k - 1) * step_seconds + kTimeTolerance) --k;
  while (!(t <= double(k) * step_seconds + kTimeTolerance)) ++k;
  return k;
}

}  // namespace bs
