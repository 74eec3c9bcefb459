#include "core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "core/number_text.hpp"

namespace bs {

using nlohmann::json;

std::string JsonError::message() const {
  std::string m = file;
  if (!place.empty()) m += ": " + place;
  m += ": " + reason;
  return m;
}

std::string join_json_place(std::string_view base, std::string_view rel) {
  std::string out(base);
  if (rel.empty()) return out;
  if (!out.empty() && rel.front() != '[') out += '.';
  out += rel;
  return out;
}

std::string describe_json(const json& v) {
  using T = json::value_t;
  switch (v.type()) {
    case T::string: return "string " + quoted_excerpt(v.get_ref<const std::string&>());
    case T::boolean: return v.get<bool>() ? "true" : "false";
    case T::null: return "null";
    case T::object: return "an object";
    case T::array: return "an array of " + std::to_string(v.size());
    case T::number_float: return "number " + format_double(v.get<double>());
    case T::number_integer: return "number " + std::to_string(v.get<std::int64_t>());
    case T::number_unsigned: return "number " + std::to_string(v.get<std::uint64_t>());
    default: return v.type_name();
  }
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
// error ..." becomes "malformed JSON at line 3, column 5 (byte 40): syntax error ...".
std::string malformed_json_reason(std::string_view parser_message, std::size_t byte) {
  std::string what(parser_message);
  std::string where;
  if (const std::size_t at = what.find(" at line "); at != std::string::npos) {
    if (const std::size_t colon = what.find(": ", at); colon != std::string::npos) {
      where = what.substr(at + 1, colon - at - 1);
      what = what.substr(colon + 2);
    }
  } else if (const std::size_t bracket = what.find("] "); bracket != std::string::npos) {
    what = what.substr(bracket + 2);
  }
  std::string r = "malformed JSON";
  if (!where.empty()) r += " " + where;
  r += " (byte " + std::to_string(byte) + "): " + what;
  return r;
}

std::string number_overflow_reason(std::string_view literal) {
  return "the number " + std::string(literal) + " is too large for a double";
}

// ---------------------------------------------------------------------------------------
// JsonCursor

JsonCursor::JsonCursor(const json& value, std::string place) : m_value(&value), m_place(std::move(place)) {}

std::string JsonCursor::place_of(std::string_view key) const {
  std::string p = m_place;
  if (!p.empty()) p += '.';
  p += key;
  return p;
}

std::string JsonCursor::place_of(std::size_t index) const {
  return m_place + "[" + std::to_string(index) + "]";
}

void JsonCursor::fail(std::string reason) const { throw JsonError{{}, m_place, std::move(reason)}; }

void JsonCursor::fail_at(std::string_view key, std::string reason) const {
  throw JsonError{{}, place_of(key), std::move(reason)};
}

bool JsonCursor::is_null() const { return m_value->is_null(); }

const JsonCursor& JsonCursor::object() const {
  if (!m_value->is_object()) fail("expected an object, got " + describe_json(*m_value));
  return *this;
}

bool JsonCursor::has(std::string_view key) const {
  object();
  return m_value->find(key) != m_value->end();
}

JsonCursor JsonCursor::at(std::string_view key) const {
  object();
  const auto it = m_value->find(key);
  if (it == m_value->end()) fail_at(key, "missing");
  return JsonCursor(*it, place_of(key));
}

std::optional<JsonCursor> JsonCursor::find(std::string_view key) const {
  object();
  const auto it = m_value->find(key);
  if (it == m_value->end()) return std::nullopt;
  return JsonCursor(*it, place_of(key));
}

void JsonCursor::allow_only(std::initializer_list<std::string_view> allowed, std::string_view reason) const {
  object();
  for (const auto& [key, value] : m_value->items())
    if (std::find(allowed.begin(), allowed.end(), std::string_view(key)) == allowed.end())
      fail_at(key, std::string(reason));
}

void JsonCursor::for_each_member(const std::function<void(const std::string&, const JsonCursor&)>& f) const {
  object();
  for (auto it = m_value->begin(); it != m_value->end(); ++it) f(it.key(), JsonCursor(*it, place_of(it.key())));
}

namespace {

std::string count_text(std::size_t min_size, std::size_t max_size) {
  if (min_size == max_size) return "an array of " + std::to_string(min_size) + " elements";
  if (max_size == SIZE_MAX) return min_size == 1 ? std::string("a non-empty array")
                                                 : "an array of at least " + std::to_string(min_size) + " elements";
  if (min_size == 0) return "an array of at most " + std::to_string(max_size) + " elements";
  return "an array of " + std::to_string(min_size) + " to " + std::to_string(max_size) + " elements";
}

}  // namespace

std::size_t JsonCursor::array(std::size_t min_size, std::size_t max_size, std::string_view expected) const {
  const std::size_t n = m_value->is_array() ? m_value->size() : 0;
  if (m_value->is_array() && n >= min_size && n <= max_size) return n;
  // Only a refusal spells out what was wanted (this runs for every point of a file).
  std::string want(expected);
  if (want.empty()) want = min_size == 0 && max_size == SIZE_MAX ? std::string("an array") : count_text(min_size, max_size);
  fail("expected " + want + ", got " + describe_json(*m_value));
}

JsonCursor JsonCursor::at(std::size_t index) const {
  if (!m_value->is_array()) fail("expected an array, got " + describe_json(*m_value));
  if (index >= m_value->size()) throw JsonError{{}, place_of(index), "missing"};
  return JsonCursor((*m_value)[index], place_of(index));
}

double JsonCursor::number() const {
  if (!m_value->is_number()) fail("expected a number, got " + describe_json(*m_value));
  const double d = m_value->get<double>();
  // The parser refuses numbers beyond a double and JSON has no NaN literal, but a tree
  // built in code can hold either.
  if (!std::isfinite(d)) fail(format_double(d) + " is not a finite number");
  return d;
}

double JsonCursor::number_in(double lo, double hi) const {
  const double d = number();
  if (!(d >= lo && d <= hi))
    fail(format_double(d) + " is outside [" + format_double(lo) + "," + format_double(hi) + "]");
  return d;
}

float JsonCursor::to_float() const {
  const double d = number();
  const float f = static_cast<float>(d);
  if (!std::isfinite(f)) fail(format_double(d) + " is beyond the range of a float");
  return f;
}

float JsonCursor::float_in(float lo, float hi) const {
  const float f = to_float();
  if (!(f >= lo && f <= hi))
    fail(format_float(f) + " is outside [" + format_float(lo) + "," + format_float(hi) + "]");
  return f;
}

float JsonCursor::non_negative_float() const {
  const float f = to_float();
  if (f < 0.0f) fail(format_float(f) + " is negative");
  return f;
}

std::int64_t JsonCursor::integer(std::int64_t lo, std::int64_t hi) const {
  const auto outside = [&](const std::string& v) {
    fail(v + " is outside [" + std::to_string(lo) + "," + std::to_string(hi) + "]");
  };
  if (m_value->is_number_unsigned()) {
    const auto u = m_value->get<std::uint64_t>();
    if (hi < 0 || u > static_cast<std::uint64_t>(hi) || (lo > 0 && u < static_cast<std::uint64_t>(lo)))
      outside(std::to_string(u));
    return static_cast<std::int64_t>(u);
  }
  if (!m_value->is_number_integer()) fail("expected an integer, got " + describe_json(*m_value));
  const auto i = m_value->get<std::int64_t>();
  if (i < lo || i > hi) outside(std::to_string(i));
  return i;
}

std::uint64_t JsonCursor::unsigned_integer(std::uint64_t max) const {
  if (m_value->is_number_unsigned()) {
    const auto u = m_value->get<std::uint64_t>();
    if (u > max) fail(std::to_string(u) + " is above " + std::to_string(max));
    return u;
  }
  if (m_value->is_number_integer()) fail(std::to_string(m_value->get<std::int64_t>()) + " is negative");
  fail("expected a non-negative integer, got " + describe_json(*m_value));
}

bool JsonCursor::boolean() const {
  if (!m_value->is_boolean()) fail("expected true or false, got " + describe_json(*m_value));
  return m_value->get<bool>();
}

const std::string& JsonCursor::string() const {
  if (!m_value->is_string()) fail("expected a string, got " + describe_json(*m_value));
  return m_value->get_ref<const std::string&>();
}

std::size_t JsonCursor::one_of(std::initializer_list<std::string_view> names) const {
  const std::string& s = string();
  std::string list;
  std::size_t i = 0;
  for (std::string_view n : names) {
    if (s == n) return i;
    if (i++) list += '|';
    list += n;
  }
  fail(quoted_excerpt(s) + " is not one of " + list);
}

namespace {

constexpr std::string_view kVecText[] = {"", "", "an array of 2 numbers", "an array of 3 numbers", "an array of 4 numbers"};

template <int N>
glm::vec<N, float, glm::defaultp> vec_of(const JsonCursor& c) {
  c.array(N, N, kVecText[N]);
  glm::vec<N, float, glm::defaultp> out;
  for (int i = 0; i < N; ++i) out[i] = c.at(std::size_t(i)).to_float();
  return out;
}

}  // namespace

glm::vec2 JsonCursor::vec2() const { return vec_of<2>(*this); }
glm::vec3 JsonCursor::vec3() const { return vec_of<3>(*this); }
glm::vec4 JsonCursor::vec4() const { return vec_of<4>(*this); }

std::expected<void, JsonError> run_json_checks(std::string_view file, const std::function<void()>& checks) {
  try {
    checks();
  } catch (JsonError& e) {
    e.file = file;
    return std::unexpected(std::move(e));
  } catch (const json::exception& e) {
    return std::unexpected(JsonError{std::string(file), {}, e.what()});
  }
  return {};
}

// ---------------------------------------------------------------------------------------
// parse_json_object

namespace {

// Thrown out of the parser callback to stop at once; nlohmann's parser keeps no state
// that unwinding through it could break.
struct Stop {
  JsonError error;
};

// Follows nlohmann's callback events to know the place of every value, to find members
// given twice and to hand over the streamed array's elements. nlohmann reports a depth
// with each event: 0 for the top-level object's start and end, 1 for its keys and
// member values, 2 for the elements of a top-level array, and so on.
class Tracker {
public:
  Tracker(std::string_view file, const JsonStream* stream) : m_file(file), m_stream(stream) {}

  std::optional<JsonError> duplicate;  // outside streamed elements
  std::optional<JsonError> element_error;
  std::size_t streamed = 0;

  bool operator()(int /*depth*/, json::parse_event_t ev, json& parsed) {
    using E = json::parse_event_t;
    switch (ev) {
      case E::object_start:
      case E::array_start: open(ev == E::array_start); return true;
      case E::key: {
        Frame& f = m_frames[m_depth - 1];
        f.key = parsed.get_ref<const std::string&>();
        f.keys.push_back(f.key);
        return true;
      }
      case E::object_end: {
        Frame& f = m_frames[m_depth - 1];
        // The parser keeps the last of a repeated member; the count of keys tells.
        if (f.keys.size() != parsed.size()) repeated(f);
        return close(parsed);
      }
      case E::array_end: return close(parsed);
      case E::value: return m_depth == 0 || completed(parsed);
    }
    return true;
  }

  // The place of the value being read.
  std::string place() const {
    std::string p;
    for (std::size_t i = 0; i < m_depth; ++i) {
      const Frame& f = m_frames[i];
      if (f.is_array) {
        p += '[';
        p += std::to_string(f.index);
        p += ']';
      } else if (!f.key.empty()) {
        if (!p.empty()) p += '.';
        p += f.key;
      }
    }
    return p;
  }

private:
  struct Frame {
    bool is_array = false;
    bool streamed = false;
    std::size_t index = 0;          // arrays: the element being read
    std::string key;                // objects: the member being read
    std::vector<std::string> keys;  // objects: every key given, repeats included
  };

  void open(bool is_array) {
    if (m_depth >= kMaxJsonDepth)
      throw Stop{JsonError{m_file, place(), "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"}};
    const bool streamed = is_array && m_stream && m_depth == 1 && !m_frames[0].is_array &&
                          m_frames[0].key == m_stream->member;
    if (m_depth == m_frames.size()) m_frames.emplace_back();
    Frame& f = m_frames[m_depth++];  // reused: its vectors keep their capacity
    f.is_array = is_array;
    f.streamed = streamed;
    f.index = 0;
    f.key.clear();
    f.keys.clear();
  }

  bool close(const json& value) {
    --m_depth;
    return m_depth == 0 || completed(value);
  }

  // A value inside the top frame is complete; false drops it from the tree.
  bool completed(const json& value) {
    Frame& parent = m_frames[m_depth - 1];
    if (!parent.is_array) return true;
    if (parent.streamed) {
      element(value);
      ++parent.index;
      return false;
    }
    ++parent.index;
    return true;
  }

  void element(const json& value) {
    if (streamed >= m_stream->max_elements)
      throw Stop{JsonError{m_file, m_stream->member,
                           "more than " + std::to_string(m_stream->max_elements) + " " + m_stream->noun}};
    ++streamed;
    if (element_error) return;
    try {
      m_stream->on_element(JsonCursor(value, place()));
    } catch (JsonError& e) {
      e.file = m_file;
      element_error = std::move(e);
    } catch (const json::exception& e) {
      element_error = JsonError{m_file, place(), e.what()};
    }
  }

  void repeated(Frame& f) {
    std::set<std::string_view> seen;
    for (const std::string& k : f.keys) {
      if (seen.insert(k).second) continue;
      f.key = k;
      JsonError e{m_file, place(), "appears twice"};
      const bool in_element = m_depth >= 3 && m_frames[1].streamed;
      std::optional<JsonError>& slot = in_element ? element_error : duplicate;
      if (!slot) slot = std::move(e);
      return;
    }
  }

  std::string m_file;
  const JsonStream* m_stream;
  std::vector<Frame> m_frames;
  std::size_t m_depth = 0;
};

}  // namespace

std::expected<ParsedJson, JsonError> parse_json_object(std::string_view text, std::string_view file,
                                                       const JsonStream* stream) {
  Tracker tracker(file, stream);
  ParsedJson out;
  try {
    out.root = json::parse(text.begin(), text.end(), std::ref(tracker));
  } catch (const Stop& stop) {
    return std::unexpected(stop.error);
  } catch (const json::parse_error& e) {
    return std::unexpected(JsonError{std::string(file), {}, malformed_json_reason(e.what(), e.byte)});
  } catch (const json::out_of_range& e) {
    if (e.id != 406) return std::unexpected(JsonError{std::string(file), tracker.place(), e.what()});
    // "number overflow parsing '1e400'": named at the member being read.
    const std::string what = e.what();
    std::string literal;
    if (const auto q = what.find('\''); q != std::string::npos) {
      const auto q2 = what.find('\'', q + 1);
      literal = what.substr(q + 1, q2 == std::string::npos ? std::string::npos : q2 - q - 1);
    }
    return std::unexpected(JsonError{std::string(file), tracker.place(), number_overflow_reason(literal)});
  } catch (const json::exception& e) {
    return std::unexpected(JsonError{std::string(file), {}, e.what()});
  }
  if (!out.root.is_object())
    return std::unexpected(JsonError{std::string(file), {}, "expected a JSON object, got " + describe_json(out.root)});
  if (tracker.duplicate) return std::unexpected(*tracker.duplicate);
  out.element_error = std::move(tracker.element_error);
  out.streamed = tracker.streamed;
  return out;
}

}  // namespace bs
