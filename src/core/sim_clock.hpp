#pragma once
// Simulation time. The simulation advances in fixed steps of kSimStep, whatever the frame
// rate, so that a replayed trace gives the same scene on a fast desktop and a slow board.
#include <cstdint>

namespace bs {

inline constexpr double kSimHz = 60.0;
inline constexpr double kSimStep = 1.0 / kSimHz;

// Counts fixed steps; time is derived from the count so it never accumulates rounding.
class SimClock {
public:
  void advance() { ++m_steps; }
  std::int64_t steps() const { return m_steps; }
  double now() const { return double(m_steps) * kSimStep; }
  void reset() { m_steps = 0; }

private:
  std::int64_t m_steps = 0;
};

// Real time for pacing live frames; the headless replay never reads it.
class WallClock {
public:
  virtual ~WallClock() = default;
  virtual double seconds() const = 0;
};

}  // namespace bs
