#pragma once
// The one JSON reader: how every file format of ours (traces, scene files, UI specs) reads
// JSON and refuses what it does not allow. A refusal is a JsonError naming the file, the
// place (the JSON path of the offending value) and the reason:
//
//   bad.json: events[3].x: 1.7 is outside [0,1]
//   scene.json: shapes[0].parts[2].region.stamps[5].radius: -1 is not positive
//   layout.json: toolbox.groups[1].buttons[2].action: "tool.x" is not a known action (docs/actions.md)
//
// JsonCursor is a view of one value of an nlohmann::json tree that knows its place; its
// getters check what a format expects (required and optional members, finite numbers
// in ranges, floats, integers, strings, names from a list, arrays with length caps,
// unknown members) and throw JsonError at the place of the value at fault. A format's
// reader runs its checks inside read_json_guarded / run_json_checks (or catches
// JsonError itself) and gets the first problem as a value.
//
// parse_json_object parses a whole document and refuses what a tree cannot show: members
// given twice (nlohmann would keep the last), nesting past kMaxJsonDepth, numbers beyond
// a double (with their place). It can stream one top-level array: each element is handed
// to a callback as a small tree of its own and then dropped, so a large trace costs its
// events, not a JSON tree of them. (The scene file streams arrays at every depth with a
// SAX reader of its own, io/scene_stream.hpp, and reads each small item through the cursor.)
//
// Place syntax: members joined by ".", array elements as "[i]"; the top level is the
// empty place (the message is then "file: reason").
#include <cstddef>
#include <cstdint>
#include <expected>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>

#include "core/json_error.hpp"

namespace bs {

inline constexpr std::size_t kMaxJsonDepth = 64;

// JsonError (core/json_error.hpp) is thrown by JsonCursor's getters and by a format's
// own checks; it is also the error value of parse_json_object and run_json_checks.

// "a" + "b" -> "a.b", "a" + "[3]" -> "a[3]", "" + "b" -> "b", "a" + "" -> "a".
std::string join_json_place(std::string_view base, std::string_view rel);

// How a JSON value is named in a refusal: `string "abc"` (an excerpt of a long one),
// `number 2.5`, `true`, `null`, `an object`, `an array of 3`.
std::string describe_json(const nlohmann::json& v);

// The reason for a malformed document from nlohmann's parse error text and byte offset:
// "malformed JSON at line 3, column 1 (byte 95): syntax error while parsing ...".
std::string malformed_json_reason(std::string_view parser_message, std::size_t byte);
// "the number 1e999 is too large for a double" (nlohmann refuses such numbers; JSON has
// no infinity, so no finite-number check would ever see them).
std::string number_overflow_reason(std::string_view literal);

class JsonCursor {
public:
  // `value` must outlive the cursor and every cursor made from it.
  explicit JsonCursor(const nlohmann::json& value, std::string place = {});

  const nlohmann::json& value() const { return *m_value; }
  const std::string& place() const { return m_place; }
  std::string place_of(std::string_view key) const;  // this place + ".key"
  std::string place_of(std::size_t index) const;     // this place + "[index]"

  // Refusals at this value, or at its member `key` (present or not).
  [[noreturn]] void fail(std::string reason) const;
  [[noreturn]] void fail_at(std::string_view key, std::string reason) const;

  bool is_null() const;

  // Objects. Each refuses a value that is not an object: "expected an object, got ...".
  const JsonCursor& object() const;
  bool has(std::string_view key) const;
  JsonCursor at(std::string_view key) const;                   // required: "missing"
  std::optional<JsonCursor> find(std::string_view key) const;  // optional member
  // Refuses the first member whose name is not in `allowed`, with `reason` ("unknown
  // field for an action"), at that member's place.
  void allow_only(std::initializer_list<std::string_view> allowed, std::string_view reason) const;
  // Members in the order nlohmann keeps them (sorted by name).
  void for_each_member(const std::function<void(const std::string& key, const JsonCursor& value)>& f) const;

  // Arrays. array() checks this is an array of min_size..max_size elements and returns
  // its size; `expected` names what is wanted in the refusal ("[width,height] in pixels"),
  // else it is said from the bounds ("an array of 2 to 8 elements").
  std::size_t array(std::size_t min_size = 0, std::size_t max_size = SIZE_MAX,
                    std::string_view expected = {}) const;
  JsonCursor at(std::size_t index) const;  // an element of an array already checked

  // Scalars. Numbers are refused unless finite; ranges are closed.
  double number() const;
  double number_in(double lo, double hi) const;
  float to_float() const;                  // a number within the range of a float
  float float_in(float lo, float hi) const;  // checked after narrowing to float
  float non_negative_float() const;
  // A JSON integer token in [lo, hi]: 2.0 is refused, so ids and sizes stay integers on
  // every writer.
  std::int64_t integer(std::int64_t lo, std::int64_t hi) const;
  // A JSON integer >= 0 and <= max ("-4 is negative", "... is above 4294967295").
  std::uint64_t unsigned_integer(std::uint64_t max = UINT64_MAX) const;
  bool boolean() const;
  const std::string& string() const;
  // A string that is one of `names`; its index. Refused as `"x" is not one of a|b|c`.
  std::size_t one_of(std::initializer_list<std::string_view> names) const;
  // Arrays of exactly N floats: "expected an array of 3 numbers, got ...".
  glm::vec2 vec2() const;
  glm::vec3 vec3() const;
  glm::vec4 vec4() const;

private:
  const nlohmann::json* m_value;
  std::string m_place;
};

// Runs `checks` (which throw JsonError) and gives the first refusal with `file` filled
// in. nlohmann exceptions (a reader bug: a tree used as the wrong type) become errors too
// rather than escaping.
std::expected<void, JsonError> run_json_checks(std::string_view file, const std::function<void()>& checks);
// The same for a reader that returns what it read.
template <class T, class F>
std::expected<T, JsonError> read_json_guarded(std::string_view file, F&& read) {
  std::optional<T> out;
  if (auto r = run_json_checks(file, [&] { out.emplace(read()); }); !r) return std::unexpected(r.error());
  return std::move(*out);
}

// A top-level array member whose elements are read one at a time while parsing.
struct JsonStream {
  std::string member;       // "events"
  std::size_t max_elements;  // more is refused at once: "events: more than N events"
  std::string noun;         // "events", for that message
  // Called with each element and its place ("events[3]"); throws JsonError to refuse it.
  // After the first refused element the rest are only counted: a format's checks may
  // depend on the elements before, and the first problem is the one to fix.
  std::function<void(const JsonCursor& element)> on_element;
};

struct ParsedJson {
  nlohmann::json root;                      // the document; a streamed array is left empty
  std::optional<JsonError> element_error;   // the first streamed element refused
  std::size_t streamed = 0;                 // elements seen in the streamed array
};

// Parses `text` (the whole file) as a JSON object. Errors, in this order of precedence:
// a hostile size (too deep, too many streamed elements; reading stops there), malformed
// JSON or a number beyond a double, a top level that is not an object, a member given
// twice outside a streamed element (a repeat inside one refuses that element). The
// caller checks its header next and only then reports element_error, so that a file of
// another version fails for that reason.
std::expected<ParsedJson, JsonError> parse_json_object(std::string_view text, std::string_view file,
                                                       const JsonStream* stream = nullptr);

}  // namespace bs
