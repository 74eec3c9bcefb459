#include "input/trace.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "input/actions.hpp"
#include "core/read_file.hpp"
#include "input/json_describe.hpp"
#include "input/number_text.hpp"
#include "input/trace_validator.hpp"

namespace bs {

using nlohmann::json;

std::string TraceError::message() const {
  std::string m = file.empty() ? std::string("trace") : file;
  if (event_index >= 0) m += ": event " + std::to_string(event_index);
  if (!field.empty()) m += ": field \"" + field + "\"";
  m += ": " + reason;
  return m;
}

namespace {

// Thrown out of the parser callback to stop reading at once (too many events); the
// parser leaves no state behind, so unwinding through it is safe.
struct StopParsing {
  TraceError error;
};

// A field problem inside one event; becomes a TraceError with the event's index.
struct FieldError {
  std::string field;
  std::string reason;
};

std::string describe(const json& v) { return describe_json(v); }

FieldError wrong_type(std::string field, const char* expected, const json& got) {
  return {std::move(field), std::string("expected ") + expected + ", got " + describe(got)};
}

double get_number(const json& obj, const char* field) {
  const json& v = obj.at(field);
  if (!v.is_number()) throw wrong_type(field, "a number", v);
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw FieldError{field, format_double(d) + " is not a finite number"};
  return d;
}

double get_unit(const json& obj, const char* field) {
  const double d = get_number(obj, field);
  if (auto r = TraceValidator::check_unit(d)) throw FieldError{field, *r};
  return d;
}

const std::string& get_string(const json& obj, const char* field) {
  const json& v = obj.at(field);
  if (!v.is_string()) throw wrong_type(field, "a string", v);
  return v.get_ref<const std::string&>();
}

// A JSON integer in [lo, hi]; floats such as 1.0 are refused so that ids and sizes stay
// integers on every writer.
std::int64_t get_integer(const json& v, const std::string& field, std::int64_t lo, std::int64_t hi) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi) || (lo > 0 && u < static_cast<std::uint64_t>(lo)))
      throw FieldError{field, std::to_string(u) + " is outside [" + std::to_string(lo) + "," +
                                  std::to_string(hi) + "]"};
    return static_cast<std::int64_t>(u);
  }
  if (!v.is_number_integer()) throw wrong_type(field, "an integer", v);
  const auto i = v.get<std::int64_t>();
  if (i < lo || i > hi)
    throw FieldError{field, std::to_string(i) + " is outside [" + std::to_string(lo) + "," +
                                std::to_string(hi) + "]"};
  return i;
}

void check_fields(const json& obj, std::initializer_list<const char*> allowed, const char* what) {
  for (const auto& [key, value] : obj.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    if (!known) throw FieldError{key, std::string("unknown field for ") + what};
  }
}

void require(const json& obj, const char* field) {
  if (!obj.contains(field)) throw FieldError{field, "missing"};
}

std::optional<PointerSource> source_from(std::string_view type) {
  if (type == "pen") return PointerSource::pen;
  if (type == "touch") return PointerSource::touch;
  if (type == "mouse") return PointerSource::mouse;
  return std::nullopt;
}

InputEvent parse_pointer(const json& obj, double t, PointerSource source,
                         const TraceValidator& validator) {
  check_fields(obj, {"t", "type", "phase", "x", "y", "p", "id", "tilt", "eraser", "size"},
               "a pointer event");
  PointerEvent e;
  e.time = t;
  e.source = source;
  require(obj, "phase");
  const std::string& phase = get_string(obj, "phase");
  require(obj, "x");
  require(obj, "y");
  e.pos = glm::vec2(float(get_unit(obj, "x")), float(get_unit(obj, "y")));
  if (obj.contains("p")) e.pressure = float(get_unit(obj, "p"));
  if (obj.contains("id"))
    e.id = std::int32_t(get_integer(obj["id"], "id", 0, std::numeric_limits<std::int32_t>::max()));
  if (obj.contains("size")) e.size = float(get_unit(obj, "size"));
  if (obj.contains("eraser")) {
    const json& v = obj["eraser"];
    if (!v.is_boolean()) throw wrong_type("eraser", "true or false", v);
    e.eraser = v.get<bool>();
  }
  if (obj.contains("tilt")) {
    const json& v = obj["tilt"];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      throw wrong_type("tilt", "an array of two numbers [tx,ty]", v);
    for (int k = 0; k < 2; ++k)
      if (auto r = TraceValidator::check_tilt(v[k].get<double>())) throw FieldError{"tilt", *r};
    e.tilt = glm::vec2(float(v[0].get<double>()), float(v[1].get<double>()));
  }

  const bool down = validator.down_source(e.id).has_value();
  if (phase == "down") {
    e.phase = PointerPhase::down;
  } else if (phase == "move") {
    // Written explicitly as "hover" instead, so that a stroke whose "down" went missing
    // is caught rather than silently replayed as hovering.
    if (!down)
      throw FieldError{"phase", "\"move\" for id " + std::to_string(e.id) + ", which is not down" +
                                    (source == PointerSource::touch
                                         ? std::string()
                                         : " (a pen or mouse moving with nothing pressed is \"hover\")")};
    e.phase = PointerPhase::move;
  } else if (phase == "hover") {
    if (source == PointerSource::touch) throw FieldError{"phase", "a touch cannot hover"};
    if (down)
      throw FieldError{"phase", "\"hover\" for id " + std::to_string(e.id) + ", which is down"};
    e.phase = PointerPhase::move;
  } else if (phase == "up") {
    e.phase = PointerPhase::up;
  } else if (phase == "cancel") {
    e.phase = PointerPhase::cancel;
  } else {
    throw FieldError{"phase", quoted_excerpt(phase) + " is not one of down|move|hover|up|cancel"};
  }
  return e;
}

InputEvent parse_action(const json& obj, double t, const ActionRegistry& actions) {
  check_fields(obj, {"t", "type", "name", "value"}, "an action");
  ActionEvent a;
  a.time = t;
  require(obj, "name");
  a.name = get_string(obj, "name");
  const ActionInfo* info = actions.find(a.name);
  if (!info) throw FieldError{"name", quoted_excerpt(a.name) + " is not a known action (docs/actions.md)"};
  if (!obj.contains("value")) {
    if (info->arity == ActionArity::required)
      throw FieldError{"value", "missing; " + a.name + " needs " + describe_value(*info)};
    return a;
  }
  const json& v = obj["value"];
  if (info->arity == ActionArity::none) throw FieldError{"value", a.name + " takes no value"};
  if (info->kind == ActionValueKind::number) {
    if (!v.is_number()) throw wrong_type("value", "a number", v);
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw FieldError{"value", format_double(d) + " is not a finite number"};
    a.value = format_double(d);
  } else {
    if (!v.is_string()) throw wrong_type("value", "a string", v);
    a.value = v.get<std::string>();
    if (a.value.empty() && info->arity == ActionArity::required)
      throw FieldError{"value", "empty; " + a.name + " needs " + describe_value(*info)};
  }
  return a;
}

InputEvent parse_event(const json& obj, TraceValidator& validator) {
  if (!obj.is_object()) throw FieldError{"", "expected an object, got " + describe(obj)};
  require(obj, "t");
  const double t = get_number(obj, "t");
  require(obj, "type");
  const std::string& type = get_string(obj, "type");
  InputEvent e;
  if (type == "action") {
    e = parse_action(obj, t, validator.actions());
  } else if (auto source = source_from(type)) {
    e = parse_pointer(obj, t, *source, validator);
  } else {
    throw FieldError{"type", quoted_excerpt(type) + " is not one of pen|touch|mouse|action"};
  }
  if (auto issue = validator.accept(e)) throw FieldError{issue->field, issue->reason};
  return e;
}

// The streaming reader's state. nlohmann calls back for every token with its depth:
// top-level keys at 1, the events array's elements at 2, their fields at 3.
struct Reader {
  explicit Reader(const ActionRegistry& actions) : validator(actions) {}
  std::string file;
  TraceValidator validator;
  std::vector<InputEvent> events;
  std::optional<TraceError> first_event_error;
  std::optional<TraceError> structure_error;
  long index = 0;
  std::string top_key;
  std::set<std::string> top_keys;
  bool in_events = false;
  std::string event_key;
  std::set<std::string> event_keys;
  std::optional<std::string> duplicate_event_key;

  void event_error(std::string field, std::string reason) {
    if (!first_event_error)
      first_event_error = TraceError{file, index, std::move(field), std::move(reason)};
  }

  void finish_event(const json& obj) {
    if (index >= long(kMaxTraceEvents))
      throw StopParsing{TraceError{file, -1, "events",
                                   "more than " + std::to_string(kMaxTraceEvents) + " events"}};
    // After the first bad event the rest are only counted: their phase checks would
    // depend on an event that was refused, and the first problem is the one to fix.
    if (!first_event_error) {
      if (duplicate_event_key) {
        event_error(*duplicate_event_key, "appears twice");
      } else {
        try {
          events.push_back(parse_event(obj, validator));
        } catch (const FieldError& f) {
          event_error(f.field, f.reason);
        } catch (const json::exception& x) {
          event_error("", x.what());
        }
      }
    }
    ++index;
    duplicate_event_key.reset();
    event_keys.clear();
  }

  bool operator()(int depth, json::parse_event_t ev, json& parsed) {
    using E = json::parse_event_t;
    if (depth == 1 && ev == E::key) {
      top_key = parsed.get<std::string>();
      if (!top_keys.insert(top_key).second && !structure_error)
        structure_error = TraceError{file, -1, top_key, "appears twice"};
      return true;
    }
    if (depth == 1 && ev == E::array_start && top_key == "events") {
      in_events = true;
      return true;
    }
    if (depth == 1 && ev == E::array_end && in_events) {
      in_events = false;
      return true;
    }
    if (!in_events) return true;
    if (depth == 2 && ev == E::object_start) {
      event_keys.clear();
      duplicate_event_key.reset();
      event_key.clear();
      return true;
    }
    if (depth == 3 && ev == E::key) {
      event_key = parsed.get<std::string>();
      if (!event_keys.insert(event_key).second && !duplicate_event_key) duplicate_event_key = event_key;
      return true;
    }
    if (depth == 2 && (ev == E::object_end || ev == E::value || ev == E::array_end)) {
      finish_event(parsed);
      return false;  // keep no tree of the events: they now live in `events`
    }
    return true;
  }
};

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error ..." becomes "malformed JSON at line 3, column 5 (byte 40): syntax error ...".
std::string malformed_reason(const json::parse_error& e) {
  std::string what = e.what();
  std::string where;
  const std::size_t at = what.find(" at line ");
  if (at != std::string::npos) {
    const std::size_t colon = what.find(": ", at);
    if (colon != std::string::npos) {
      where = what.substr(at + 1, colon - at - 1);
      what = what.substr(colon + 2);
    }
  } else if (const std::size_t colon = what.find("] "); colon != std::string::npos) {
    what = what.substr(colon + 2);
  }
  std::string r = "malformed JSON";
  if (!where.empty()) r += " " + where;
  r += " (byte " + std::to_string(e.byte) + "): " + what;
  return r;
}

// The top-level fields; throws FieldError (reported with no event index).
void read_header(const json& root, Trace& trace) {
  for (const auto& [key, value] : root.items())
    if (key != "version" && key != "view" && key != "seed" && key != "events")
      throw FieldError{key, "unknown field (a trace has version, view, seed, events)"};
  require(root, "version");
  const std::int64_t version =
      get_integer(root["version"], "version", std::numeric_limits<std::int64_t>::min(),
                  std::numeric_limits<std::int64_t>::max());
  if (version != kTraceVersion)
    throw FieldError{"version", "version " + std::to_string(version) +
                                    " is not supported (this build reads version " +
                                    std::to_string(kTraceVersion) + ")"};
  trace.version = kTraceVersion;

  require(root, "view");
  const json& view = root["view"];
  if (!view.is_array() || view.size() != 2) throw wrong_type("view", "[width,height] in pixels", view);
  for (int k = 0; k < 2; ++k) trace.view[k] = int(get_integer(view[k], "view", 1, kMaxTraceViewSize));

  trace.seed = 0;
  if (root.contains("seed")) {
    const json& seed = root["seed"];
    if (seed.is_number_unsigned()) trace.seed = seed.get<std::uint64_t>();
    else if (seed.is_number_integer()) throw FieldError{"seed", seed.dump() + " is negative"};
    else throw wrong_type("seed", "an unsigned integer", seed);
  }

  require(root, "events");
  if (!root["events"].is_array()) throw wrong_type("events", "an array", root["events"]);
}

std::string file_label(std::string_view name) { return name.empty() ? "trace" : std::string(name); }

}  // namespace

std::expected<Trace, TraceError> parse_trace(std::string_view text, std::string_view file_name,
                                             const ActionRegistry& actions) {
  Reader reader(actions);
  reader.file = file_label(file_name);
  if (text.size() > kMaxTraceBytes)
    return std::unexpected(TraceError{reader.file, -1, "",
                                      "the trace is " + std::to_string(text.size()) +
                                          " bytes, more than the " +
                                          std::to_string(kMaxTraceBytes >> 20) + " MiB limit"});
  json root;
  try {
    root = json::parse(text.begin(), text.end(), std::ref(reader));
  } catch (const StopParsing& stop) {
    return std::unexpected(stop.error);
  } catch (const json::parse_error& e) {
    return std::unexpected(TraceError{reader.file, -1, "", malformed_reason(e)});
  } catch (const json::out_of_range& e) {
    // nlohmann refuses numbers beyond a double ("number overflow parsing '1e400'"): name
    // the field it was reading, so the message points at the culprit.
    std::string what = e.what();
    std::string literal;
    if (auto q = what.find('\''); q != std::string::npos) {
      const auto q2 = what.find('\'', q + 1);
      literal = what.substr(q + 1, q2 == std::string::npos ? std::string::npos : q2 - q - 1);
    }
    const std::string reason = "the number " + literal + " is too large for a double";
    if (reader.in_events) return std::unexpected(TraceError{reader.file, reader.index, reader.event_key, reason});
    return std::unexpected(TraceError{reader.file, -1, reader.top_key, reason});
  } catch (const json::exception& e) {
    return std::unexpected(TraceError{reader.file, -1, "", e.what()});
  }

  if (!root.is_object())
    return std::unexpected(TraceError{reader.file, -1, "", "expected a JSON object, got " + describe(root)});
  if (reader.structure_error) return std::unexpected(*reader.structure_error);
  Trace trace;
  try {
    read_header(root, trace);
  } catch (const FieldError& f) {
    return std::unexpected(TraceError{reader.file, -1, f.field, f.reason});
  }
  if (reader.first_event_error) return std::unexpected(*reader.first_event_error);
  trace.events = std::move(reader.events);
  return trace;
}

std::expected<Trace, TraceError> load_trace(const std::filesystem::path& path, const ActionRegistry& actions) {
  const std::string label = file_label(path.filename().string());
  auto fail = [&](std::string reason) {
    return std::unexpected(TraceError{label, -1, "", std::move(reason)});
  };
  auto text = read_file_capped(path, kMaxTraceBytes);
  if (!text) return fail(std::move(text.error()));
  return parse_trace(*text, label, actions);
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
    out += "\",\"phase\":\"";
    out += hover && p->phase == PointerPhase::move ? "hover" : to_string(p->phase);
    out += "\",\"x\":" + format_float(p->pos.x) + ",\"y\":" + format_float(p->pos.y);
    if (p->pressure != 1.0f) out += ",\"p\":" + format_float(p->pressure);
    if (p->id != 0) out += ",\"id\":" + std::to_string(p->id);
    if (p->tilt != glm::vec2(0.0f))
      out += ",\"tilt\":[" + format_float(p->tilt.x) + "," + format_float(p->tilt.y) + "]";
    if (p->eraser) out += ",\"eraser\":true";
    if (p->size != 0.0f) out += ",\"size\":" + format_float(p->size);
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

std::expected<void, std::string> save_text_atomic(const std::filesystem::path& path,
                                                  std::string_view text) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..")
    return std::unexpected("cannot save to " + path.string() + ": not a file name");
  std::string tmp = (dir / ("." + name + ".tmp.XXXXXX")).string();
  const int fd = ::mkostemp(tmp.data(), O_CLOEXEC);
  if (fd < 0)
    return std::unexpected("cannot create a temporary file in " + dir.string() + ": " +
                           std::strerror(errno));
  auto fail = [&](const char* what, int err) {
    ::unlink(tmp.c_str());
    return std::unexpected(std::string(what) + " " + tmp + ": " + std::strerror(err));
  };
  // mkstemp makes the file private; a trace is a document like any other.
  ::fchmod(fd, 0644);
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      return fail("cannot write", err);
    }
    data += n;
    left -= std::size_t(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    return fail("cannot fsync", err);
  }
  if (::close(fd) != 0) return fail("cannot close", errno);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    return std::unexpected("cannot rename " + tmp + " to " + path.string() + ": " + std::strerror(err));
  }
  // Make the rename itself durable; failing here leaves a whole file either way.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return {};
}

std::expected<void, std::string> save_trace_atomic(const std::filesystem::path& path,
                                                   const Trace& trace, const ActionRegistry& actions) {
  return save_text_atomic(path, serialize_trace(trace, actions));
}

}  // namespace bs
