#pragma once
// Input trace files: the user input of a session (pointer samples and UI actions, each
// with its simulation time) as JSON, version 1. A trace replayed through TracePlayer
// rebuilds the same scene bit for bit, which makes traces the app's test scripts, its
// bug reports and its kiosk demos. The format and its validation rules are specified in
// docs/trace-format.md; this header is the only reader and writer.
//
//   {"version":1, "view":[1280,800], "seed":42,
//    "events":[{"t":0.0,"type":"pen","phase":"down","x":0.4,"y":0.5,"p":0.6,"id":0},
//              {"t":2.0,"type":"action","name":"tool.brush"}, ...]}
//
// Reading is strict: anything the format does not allow is refused with a TraceError
// naming the file, the event index and the field, never guessed at. The reader streams
// the events array (one event's JSON at a time), so a large trace costs its InputEvents,
// not a JSON tree.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "input/actions.hpp"
#include "input/pointer_event.hpp"

namespace bs {

inline constexpr int kTraceVersion = 1;
inline constexpr std::uintmax_t kMaxTraceBytes = 64ull << 20;  // 64 MiB
inline constexpr std::size_t kMaxTraceEvents = 2'000'000;
inline constexpr int kMaxTraceViewSize = 16384;

struct Trace {
  int version = kTraceVersion;
  glm::ivec2 view{1280, 800};  // pixels of the view the trace was recorded in
  std::uint64_t seed = 0;      // the scene's RNG seed; 0 when the file gives none
  std::vector<InputEvent> events;  // in file order, times non-decreasing
};

struct TraceError {
  std::string file;      // file name for messages (no directories)
  long event_index = -1;  // -1 when the problem is not inside one event
  std::string field;     // JSON field, empty when none applies
  std::string reason;

  // `bad.json: event 3: field "x": 1.7 is outside [0,1]`
  std::string message() const;
};

// Actions are checked against (and numbers written according to) `actions`: the
// application's vocabulary, edit/action_vocabulary.hpp.
std::expected<Trace, TraceError> load_trace(const std::filesystem::path& path, const ActionRegistry& actions);
std::expected<Trace, TraceError> parse_trace(std::string_view text, std::string_view file_name_for_messages,
                                             const ActionRegistry& actions);

// One event per line, fields in a fixed order, defaults left out, numbers in their
// shortest exact spelling: serialize -> parse gives back the same Trace. Events are
// written as given; a Trace that would not validate gives a file that load_trace refuses
// (TraceRecorder only ever holds valid events).
std::string serialize_trace(const Trace& trace, const ActionRegistry& actions);

// Writes serialize_trace(trace) to a temporary file in the same directory, fsyncs it and
// renames it over `path`, so `path` always holds either the old file or the whole new one.
std::expected<void, std::string> save_trace_atomic(const std::filesystem::path& path,
                                                   const Trace& trace, const ActionRegistry& actions);
// The same for text already serialized (TraceRecorder keeps its events as text).
std::expected<void, std::string> save_text_atomic(const std::filesystem::path& path,
                                                  std::string_view text);

// Serialized form of one event (one line, no trailing comma or newline), as it appears in
// serialize_trace's events array. `hover`: the event is a pen or mouse move while that
// contact is not down, written as phase "hover".
std::string serialize_event(const InputEvent& event, const ActionRegistry& actions, bool hover = false);
// The text before the first event and after the last one, so that
// header + event lines joined by ",\n" + footer == serialize_trace.
std::string serialize_trace_header(const Trace& trace);
std::string serialize_trace_footer(bool has_events);

}  // namespace bs
