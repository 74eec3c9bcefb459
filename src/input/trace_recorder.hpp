#pragma once
// TraceRecorder: the input of a live session kept as a trace as it reaches the core, so
// any session (a visitor's crash, a workshop demo) can be replayed bit for bit. It keeps
// the trace in memory and as text; io/trace_file.hpp TraceFileRecorder saves it to a
// file as it grows.
//
// The caller stamps each event with its simulation time before recording (the time the
// core will act on it; see docs/trace-format.md, "Recording and replay"). Events are
// sanitised the way the core would see them (positions, pressure, size and tilt clamped
// into range, tilt and eraser cleared on non-pens, unknown button and modifier bits
// cleared, a hover's buttons cleared and a finger's set to the primary, a time earlier
// than the previous one raised to it) and then checked by TraceValidator; what still
// fails (NaN, an "up" for a contact that never went down, a contact down with no button,
// an unknown action) is dropped with a warning, so the text always parses. It writes
// the current format version (kTraceVersion). Each event is serialised once, when
// recorded. Recording stops (with one warning) at kMaxTraceEvents events or near
// kMaxTraceBytes of text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "input/pointer_event.hpp"
#include "input/trace.hpp"
#include "input/trace_validator.hpp"

namespace bs {

class TraceRecorder {
public:
  // Events are checked against `actions`, which must outlive the recorder.
  TraceRecorder(glm::ivec2 view, std::uint64_t seed, const ActionRegistry& actions);

  // Records `event` at its own time. False when it was dropped.
  bool record(InputEvent event);
  // The whole trace as serialize_trace(trace()) writes it, joined from the kept lines.
  std::string text() const;

  const Trace& trace() const { return m_trace; }
  std::size_t dropped() const { return m_dropped; }

private:
  void drop(const std::string& why);

  Trace m_trace;
  TraceValidator m_validator;
  std::string m_body;  // the serialised events, joined by ",\n"
  std::size_t m_dropped = 0;
  bool m_full = false;
};

}  // namespace bs
