#pragma once
// TraceRecorder: writes the input of a live session to a trace file as it reaches the
// core, so any session (a visitor's crash, a workshop demo) can be replayed bit for bit.
//
// The caller stamps each event with its simulation time before recording (the time the
// core will act on it; see docs/trace-format.md, "Recording and replay"). Events are
// sanitised the way the core would see them (positions, pressure, size and tilt clamped
// into range, tilt and eraser cleared on non-pens, a time earlier than the previous one
// raised to it) and then checked by TraceValidator; what still fails (NaN, an "up" for a
// contact that never went down, an unknown action) is dropped with a warning, so the file
// on disk always loads. Each event is serialised once, when recorded; a flush rewrites
// the whole file through save_text_atomic, so a crash leaves the previous complete file.
// Recording stops (with one warning) at kMaxTraceEvents events or near kMaxTraceBytes.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>

#include "input/pointer_event.hpp"
#include "input/trace.hpp"
#include "input/trace_validator.hpp"

namespace bs {

struct TraceRecorderSettings {
  double flush_interval = 5.0;  // simulation seconds between periodic saves; <= 0: never
};

class TraceRecorder {
public:
  // Events are checked against `actions`, which must outlive the recorder.
  TraceRecorder(std::filesystem::path path, glm::ivec2 view, std::uint64_t seed, const ActionRegistry& actions,
                TraceRecorderSettings settings = {});
  // Saves what was recorded since the last flush; a failure is logged (a destructor
  // cannot report it), so call flush() yourself where the outcome matters.
  ~TraceRecorder();
  TraceRecorder(const TraceRecorder&) = delete;
  TraceRecorder& operator=(const TraceRecorder&) = delete;

  // Records `event` at its own time. False when it was dropped.
  bool record(InputEvent event);
  // Saves the whole trace now.
  std::expected<void, std::string> flush();
  // Saves when something was recorded and flush_interval has passed since the last save.
  std::expected<void, std::string> maybe_flush(double sim_time);

  const Trace& trace() const { return m_trace; }
  std::size_t dropped() const { return m_dropped; }
  bool dirty() const { return m_dirty; }
  const std::filesystem::path& path() const { return m_path; }

private:
  void drop(const std::string& why);

  std::filesystem::path m_path;
  TraceRecorderSettings m_settings;
  Trace m_trace;
  TraceValidator m_validator;
  std::string m_body;  // the serialised events, joined by ",\n"
  std::size_t m_dropped = 0;
  bool m_full = false;
  bool m_dirty = false;
  double m_last_flush = 0.0;
};

}  // namespace bs
