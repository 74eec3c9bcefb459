#pragma once
// Trace files (docs/trace-format.md): reading one, writing one, and recording a live
// session into one. The text is input/trace.hpp's; this is the file side.
//
// - load_trace reads at most kMaxTraceBytes (a bigger file is refused before reading)
//   and parses it; errors are JsonErrors labelled with the file's name (no directories):
//   `none.json: cannot read /x/none.json: No such file or directory`,
//   `bad.json: events[3].x: 1.7 is outside [0,1]`.
// - save_trace and TraceFileRecorder write through core/atomic_file.hpp: the path holds
//   the old file or the whole new one, never a part.
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>

#include "core/json_error.hpp"
#include "input/trace.hpp"
#include "input/trace_recorder.hpp"

namespace bs {

// Actions are checked against `actions` (edit/action_vocabulary.hpp).
std::expected<Trace, JsonError> load_trace(const std::filesystem::path& path, const ActionRegistry& actions);
std::expected<void, std::string> save_trace(const std::filesystem::path& path, const Trace& trace,
                                            const ActionRegistry& actions);

struct TraceFileSettings {
  double flush_interval = 5.0;  // simulation seconds between periodic saves; <= 0: never
};

// A TraceRecorder whose trace is saved to `path`: periodically (maybe_flush), on flush()
// and when destroyed, each save rewriting the whole file atomically, so a crash leaves
// the previous complete file.
class TraceFileRecorder {
public:
  TraceFileRecorder(std::filesystem::path path, glm::ivec2 view, std::uint64_t seed, const ActionRegistry& actions,
                    TraceFileSettings settings = {});
  // Saves what was recorded since the last save; a failure is logged (a destructor cannot
  // report it), so call flush() yourself where the outcome matters.
  ~TraceFileRecorder();
  TraceFileRecorder(const TraceFileRecorder&) = delete;
  TraceFileRecorder& operator=(const TraceFileRecorder&) = delete;

  // TraceRecorder::record: false when the event was dropped.
  bool record(InputEvent event) { return m_recorder.record(std::move(event)); }
  // Saves the whole trace now.
  std::expected<void, std::string> flush();
  // Saves when something was recorded and flush_interval has passed since the last save.
  std::expected<void, std::string> maybe_flush(double sim_time);

  const TraceRecorder& recorder() const { return m_recorder; }
  const Trace& trace() const { return m_recorder.trace(); }
  // Events recorded since the last save.
  bool dirty() const { return m_recorder.trace().events.size() != m_saved_events; }
  const std::filesystem::path& path() const { return m_path; }

private:
  std::filesystem::path m_path;
  TraceFileSettings m_settings;
  TraceRecorder m_recorder;
  std::size_t m_saved_events = 0;
  double m_last_flush = 0.0;
};

}  // namespace bs
