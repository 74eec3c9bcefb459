#pragma once
// Input traces: the user input of a session (pointer samples and UI actions, each with
// its simulation time) as JSON, version 1. A trace replayed through TracePlayer rebuilds
// the same scene bit for bit, which makes traces the app's test scripts, its bug reports
// and its kiosk demos. The format and its validation rules are specified in
// docs/trace-format.md; this header is the only parser and serializer of its text, and
// io/trace_file.hpp the only code that reads and writes trace files.
//
//   {"version":1, "view":[1280,800], "seed":42,
//    "events":[{"t":0.0,"type":"pen","phase":"down","x":0.4,"y":0.5,"p":0.6,"id":0},
//              {"t":2.0,"type":"action","name":"tool.brush"}, ...]}
//
// Reading is strict: anything the format does not allow is refused, never guessed at,
// with a JsonError naming the file, the place and the reason (core/json_reader.hpp):
// `bad.json: events[3].x: 1.7 is outside [0,1]`. The parser streams the events array (one
// event's JSON at a time), so a large trace costs its InputEvents, not a JSON tree.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "core/json_error.hpp"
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

// `file_name_for_messages` is the file's name without directories ("trace" when empty).
// Actions are checked against (and numbers written according to) `actions`: the
// application's vocabulary, edit/action_vocabulary.hpp.
std::expected<Trace, JsonError> parse_trace(std::string_view text, std::string_view file_name_for_messages,
                                            const ActionRegistry& actions);

// One event per line, fields in a fixed order, defaults left out, numbers in their
// shortest exact spelling: serialize -> parse gives back the same Trace. Events are
// written as given; a Trace that would not validate gives text that parse_trace refuses
// (TraceRecorder only ever holds valid events).
std::string serialize_trace(const Trace& trace, const ActionRegistry& actions);

// Serialized form of one event (one line, no trailing comma or newline), as it appears in
// serialize_trace's events array. `hover`: the event is a pen or mouse move while that
// contact is not down, written as phase "hover".
std::string serialize_event(const InputEvent& event, const ActionRegistry& actions, bool hover = false);
// The text before the first event and after the last one, so that
// header + event lines joined by ",\n" + footer == serialize_trace.
std::string serialize_trace_header(const Trace& trace);
std::string serialize_trace_footer(bool has_events);

}  // namespace bs
