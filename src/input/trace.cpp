#include "input/trace.hpp"

#include <limits>
#include <optional>
#include <set>

#include "core/json_reader.hpp"
#include "core/number_text.hpp"
#include "input/actions.hpp"
#include "input/trace_validator.hpp"

namespace bs {

using nlohmann::json;

namespace {

std::optional<PointerSource> source_from(std::size_t type_index) {
  switch (type_index) {
    case 0: return PointerSource::pen;
    case 1: return PointerSource::touch;
    case 2: return PointerSource::mouse;
    default: return std::nullopt;  // 3: "action"
  }
}

// Where a file first uses a field that version 1 does not have. The events are streamed
// before the header is read (the members may come in any order), so each event is read
// as version 2 and a version 1 file is refused afterwards, at the first such field.
constexpr int kButtonsVersion = 2;  // the version that added buttons and modifiers

struct NewerField {
  std::string place;  // "events[3].buttons"
  std::string name;   // "buttons"
};

struct EventReader {
  TraceValidator validator;
  std::optional<NewerField> first_v2_field;
};

InputEvent parse_pointer(const JsonCursor& obj, double t, PointerSource source, EventReader& reader) {
  obj.allow_only({"t", "type", "phase", "x", "y", "p", "id", "tilt", "eraser", "size", "buttons", "modifiers"},
                 "unknown field for a pointer event");
  PointerEvent e;
  e.time = t;
  e.source = source;
  const JsonCursor phase = obj.at("phase");
  phase.string();  // its type is checked with the other fields, its name after them
  e.pos = glm::vec2(float(obj.at("x").number_in(0.0, 1.0)), float(obj.at("y").number_in(0.0, 1.0)));
  if (auto p = obj.find("p")) e.pressure = float(p->number_in(0.0, 1.0));
  if (auto id = obj.find("id")) e.id = std::int32_t(id->integer(0, std::numeric_limits<std::int32_t>::max()));
  if (auto size = obj.find("size")) e.size = float(size->number_in(0.0, 1.0));
  if (auto eraser = obj.find("eraser")) e.eraser = eraser->boolean();
  if (auto tilt = obj.find("tilt")) {
    tilt->array(2, 2, "an array of two numbers [tx,ty]");
    e.tilt = glm::vec2(float(tilt->at(std::size_t(0)).number_in(-90.0, 90.0)),
                       float(tilt->at(std::size_t(1)).number_in(-90.0, 90.0)));
  }
  // Bit sets in one byte; which bits are known is the validator's rule (the recorder's too).
  auto bits = [&](std::string_view key) -> std::optional<std::uint8_t> {
    const auto field = obj.find(key);
    if (!field) return std::nullopt;
    if (!reader.first_v2_field) reader.first_v2_field = NewerField{field->place(), std::string(key)};
    return std::uint8_t(field->integer(0, 255));
  };
  const std::optional<std::uint8_t> buttons = bits("buttons");
  if (auto modifiers = bits("modifiers")) e.modifiers = *modifiers;

  const bool down = reader.validator.down_source(e.id).has_value();
  bool hover = false;
  switch (phase.one_of({"down", "move", "hover", "up", "cancel"})) {
    case 0: e.phase = PointerPhase::down; break;
    case 1:
      // Written explicitly as "hover" instead, so that a stroke whose "down" went missing
      // is caught rather than silently replayed as hovering.
      if (!down)
        phase.fail("\"move\" for id " + std::to_string(e.id) + ", which is not down" +
                   (source == PointerSource::touch ? std::string()
                                                   : " (a pen or mouse moving with nothing pressed is \"hover\")"));
      e.phase = PointerPhase::move;
      break;
    case 2:
      if (source == PointerSource::touch) phase.fail("a touch cannot hover");
      if (down) phase.fail("\"hover\" for id " + std::to_string(e.id) + ", which is down");
      e.phase = PointerPhase::move;
      hover = true;
      break;
    case 3: e.phase = PointerPhase::up; break;
    default: e.phase = PointerPhase::cancel; break;
  }
  e.buttons = buttons.value_or(pointer_buttons_implied(hover));
  return e;
}

InputEvent parse_action(const JsonCursor& obj, double t, const ActionRegistry& actions) {
  obj.allow_only({"t", "type", "name", "value"}, "unknown field for an action");
  ActionEvent a;
  a.time = t;
  const JsonCursor name = obj.at("name");
  a.name = name.string();
  const ActionInfo* info = actions.find(a.name);
  if (!info) name.fail(quoted_excerpt(a.name) + " is not a known action (docs/actions.md)");
  const auto value = obj.find("value");
  if (!value) {
    if (info->arity == ActionArity::required)
      obj.fail_at("value", "missing; " + a.name + " needs " + describe_value(*info));
    return a;
  }
  if (info->arity == ActionArity::none) value->fail(a.name + " takes no value");
  if (info->kind == ActionValueKind::number) {
    a.value = format_double(value->number());
  } else {
    a.value = value->string();
    if (a.value.empty() && info->arity == ActionArity::required)
      value->fail("empty; " + a.name + " needs " + describe_value(*info));
  }
  return a;
}

InputEvent parse_event(const JsonCursor& obj, EventReader& reader) {
  obj.object();
  const double t = obj.at("t").number();
  const JsonCursor type = obj.at("type");
  const std::size_t type_index = type.one_of({"pen", "touch", "mouse", "action"});
  InputEvent e = type_index == 3 ? parse_action(obj, t, reader.validator.actions())
                                 : parse_pointer(obj, t, *source_from(type_index), reader);
  // Sequence rules (times, phases), buttons and canonical action values, shared with the
  // recorder.
  if (auto issue = reader.validator.accept(e)) obj.fail_at(issue->field, issue->reason);
  return e;
}

// The top-level fields, checked after the whole file was read (the events were streamed).
void read_header(const JsonCursor& root, Trace& trace) {
  root.allow_only({"version", "view", "seed", "events"}, "unknown field (a trace has version, view, seed, events)");
  const JsonCursor version = root.at("version");
  const std::int64_t v =
      version.integer(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
  if (v < kOldestTraceVersion || v > kTraceVersion)
    version.fail("version " + std::to_string(v) + " is not supported (this build reads versions " +
                 std::to_string(kOldestTraceVersion) + " to " + std::to_string(kTraceVersion) + ")");
  trace.version = int(v);

  const JsonCursor view = root.at("view");
  view.array(2, 2, "[width,height] in pixels");
  for (std::size_t k = 0; k < 2; ++k) trace.view[int(k)] = int(view.at(k).integer(1, kMaxTraceViewSize));

  trace.seed = 0;
  if (auto seed = root.find("seed")) trace.seed = seed->unsigned_integer();
  root.at("events").array();
}

std::string file_label(std::string_view name) { return name.empty() ? "trace" : std::string(name); }

}  // namespace

std::expected<Trace, JsonError> parse_trace(std::string_view text, std::string_view file_name,
                                            const ActionRegistry& actions) {
  const std::string file = file_label(file_name);
  if (text.size() > kMaxTraceBytes)
    return std::unexpected(JsonError{file, {},
                                     "the trace is " + std::to_string(text.size()) + " bytes, more than the " +
                                         std::to_string(kMaxTraceBytes >> 20) + " MiB limit"});
  EventReader reader{TraceValidator(actions), std::nullopt};
  std::vector<InputEvent> events;
  JsonStream stream{"events", kMaxTraceEvents, "events",
                    [&](const JsonCursor& e) { events.push_back(parse_event(e, reader)); }};
  auto parsed = parse_json_object(text, file, &stream);
  if (!parsed) return std::unexpected(std::move(parsed.error()));
  Trace trace;
  // The header before the events: a file of another version fails for that reason.
  if (auto header = run_json_checks(file, [&] { read_header(JsonCursor(parsed->root), trace); }); !header)
    return std::unexpected(std::move(header.error()));
  // Before any problem of a later event: the events stop being read at the first refused
  // one, so a newer field recorded at all came no later than it.
  if (trace.version < kButtonsVersion && reader.first_v2_field)
    return std::unexpected(JsonError{file, reader.first_v2_field->place,
                                     "not in version " + std::to_string(trace.version) + " (" +
                                         reader.first_v2_field->name + " came with version " +
                                         std::to_string(kButtonsVersion) + ")"});
  if (parsed->element_error) return std::unexpected(std::move(*parsed->element_error));
  trace.events = std::move(events);
  return trace;
}

namespace {

std::string json_string(std::string_view s) {
  // Replacement keeps serialisation total; validated values are valid UTF-8 already.
  return json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

std::string serialize_event(const InputEvent& event, const ActionRegistry& actions, bool hover) {
  std::string out = "{\"t\":" + format_double(event_time(event));
  if (const auto* p = std::get_if<PointerEvent>(&event)) {
    out += ",\"type\":\"";
    out += to_string(p->source);
    const bool is_hover = hover && p->phase == PointerPhase::move;
    out += "\",\"phase\":\"";
    out += is_hover ? "hover" : to_string(p->phase);
    out += "\",\"x\":" + format_float(p->pos.x) + ",\"y\":" + format_float(p->pos.y);
    if (p->pressure != 1.0f) out += ",\"p\":" + format_float(p->pressure);
    if (p->id != 0) out += ",\"id\":" + std::to_string(p->id);
    if (p->tilt != glm::vec2(0.0f))
      out += ",\"tilt\":[" + format_float(p->tilt.x) + "," + format_float(p->tilt.y) + "]";
    if (p->eraser) out += ",\"eraser\":true";
    if (p->size != 0.0f) out += ",\"size\":" + format_float(p->size);
    if (p->buttons != pointer_buttons_implied(is_hover)) out += ",\"buttons\":" + std::to_string(p->buttons);
    if (p->modifiers != 0) out += ",\"modifiers\":" + std::to_string(p->modifiers);
  } else {
    const auto& a = std::get<ActionEvent>(event);
    out += ",\"type\":\"action\",\"name\":" + json_string(a.name);
    if (!a.value.empty()) {
      const ActionInfo* info = actions.find(a.name);
      const auto number = parse_finite_number(a.value);
      if (info && info->kind == ActionValueKind::number && number)
        out += ",\"value\":" + format_double(*number);
      else
        out += ",\"value\":" + json_string(a.value);
    }
  }
  out += '}';
  return out;
}

std::string serialize_trace_header(const Trace& trace) {
  return "{\"version\":" + std::to_string(trace.version) + ",\"view\":[" +
         std::to_string(trace.view.x) + "," + std::to_string(trace.view.y) +
         "],\"seed\":" + std::to_string(trace.seed) + ",\"events\":[";
}

std::string serialize_trace_footer(bool has_events) { return has_events ? "\n]}\n" : "]}\n"; }

std::string serialize_trace(const Trace& trace, const ActionRegistry& actions) {
  std::string out = serialize_trace_header(trace);
  // Which contacts are down decides whether a move is written as "move" or "hover".
  std::set<std::int32_t> down;
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    const InputEvent& e = trace.events[i];
    bool hover = false;
    if (const auto* p = std::get_if<PointerEvent>(&e)) {
      hover = p->phase == PointerPhase::move && !down.count(p->id) && p->source != PointerSource::touch;
      if (p->phase == PointerPhase::down) down.insert(p->id);
      if (p->phase == PointerPhase::up || p->phase == PointerPhase::cancel) down.erase(p->id);
    }
    out += i ? ",\n" : "\n";
    out += serialize_event(e, actions, hover);
  }
  out += serialize_trace_footer(!trace.events.empty());
  return out;
}

}  // namespace bs
