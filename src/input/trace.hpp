#pragma once
// Input traces: the user input of a session (pointer samples and UI actions, each with
// its simulation time) as JSON, version 2. A trace replayed through TracePlayer rebuilds
// the same scene bit for bit, which makes traces the app's test scripts, its bug reports
// and its kiosk demos. The format and its validation rules are specified in
// docs/trace-format.md; this header is the only parser and serializer of its text, and
// io/trace_file.hpp the only code that reads and writes trace files.
//
//   {"version":2, "view":[1280,800], "seed":42,
//    "events":[{"t":0.0,"type":"pen","phase":"down","x":0.4,"y":0.5,"p":0.6,"id":0},
//              {"t":1.0,"type":"mouse","phase":"down","x":0.5,"y":0.5,"buttons":2},
//              {"t":2.0,"type":"action","name":"tool.brush"}, ...]}
//
// Version 2 added the pointer events' `buttons` and `modifiers`; a version 1 file still
// loads, each event getting the buttons a version 1 trace meant (PointerEvent::buttons:
// the primary button while a contact is down, none while it hovers) and no modifiers.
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

inline constexpr int kTraceVersion = 2;        // what this build writes
inline constexpr int kOldestTraceVersion = 1;  // the oldest it reads
inline constexpr std::uintmax_t kMaxTraceBytes = 64ull << 20;  // 64 MiB
inline constexpr std::size_t kMaxTraceEvents = 2'000'000;
inline constexpr int kMaxTraceViewSize = 16384;

struct Trace {
  // The format version of the text the trace was read from or will be written as. The
  // events in memory mean the same whatever the version (version 1 ones get their
  // implied buttons); serialize_trace writes this number, so a version 1 trace read and
  // written again stays a version 1 file.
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
// shortest exact spelling: serialize -> parse gives back the same Trace. A pointer
// event's buttons are written only where they differ from what its phase implies
// (pointer_buttons_implied), its modifiers only when some are held. Events are written
// as given; a Trace that would not validate gives text that parse_trace refuses
// (TraceRecorder only ever holds valid events; a version 1 Trace holding buttons other
// than the implied ones, or modifiers, gives a file that names the version as the fault).
std::string serialize_trace(const Trace& trace, const ActionRegistry& actions);

// The buttons a pointer event has when its text gives none: none for a hover (a pen or
// mouse moving while not down), the primary button otherwise. Version 1 traces, which
// have no buttons field, mean exactly this.
inline std::uint8_t pointer_buttons_implied(bool hover) { return hover ? 0 : kButtonPrimary; }

// Serialized form of one event (one line, no trailing comma or newline), as it appears in
// serialize_trace's events array. `hover`: the event is a pen or mouse move while that
// contact is not down, written as phase "hover".
std::string serialize_event(const InputEvent& event, const ActionRegistry& actions, bool hover = false);
// The text before the first event and after the last one, so that
// header + event lines joined by ",\n" + footer == serialize_trace.
std::string serialize_trace_header(const Trace& trace);
std::string serialize_trace_footer(bool has_events);

}  // namespace bs
