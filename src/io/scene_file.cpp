#include "io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/paths.hpp"
#include "core/read_file.hpp"
#include "input/json_describe.hpp"
#include "input/number_text.hpp"
#include "input/trace.hpp"

namespace bs {

using nlohmann::json;

namespace {

// ---------------------------------------------------------------------------------------
// Writing

// Shortest exact spelling. -0 gets a ".0" because "-0" is an integer token to a JSON
// reader and would come back as +0. A non-finite value (never in a valid document) is
// written as null, which the loader (and so save's own check) refuses by its place.
void put(std::string& out, float v) {
  if (!std::isfinite(v)) out += "null";
  else if (v == 0.0f && std::signbit(v)) out += "-0.0";
  else out += format_float(v);
}

void put(std::string& out, double v) {
  if (!std::isfinite(v)) out += "null";
  else if (v == 0.0 && std::signbit(v)) out += "-0.0";
  else out += format_double(v);
}

template <int N>
void put(std::string& out, const glm::vec<N, float, glm::defaultp>& v) {
  out += '[';
  for (int i = 0; i < N; ++i) {
    if (i) out += ',';
    put(out, v[i]);
  }
  out += ']';
}

void put_string(std::string& out, std::string_view s) {
  // Replacement keeps serialising total; save_document refuses non-UTF-8 paths first.
  out += json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

void put_plane(std::string& out, const PlaneFrame& p) {
  out += "{\"origin\":";
  put(out, p.origin);
  out += ",\"x_axis\":";
  put(out, p.x_axis);
  out += ",\"y_axis\":";
  put(out, p.y_axis);
  out += '}';
}

// An imported shape's path as it goes into the file: relative to the data root when the
// editor stored data_root()/rel (bundled assets, so a scene survives moving the install),
// otherwise exactly as given. Only a relative form that maps back to the very same
// string is used, so loading gives the saved Shape::asset again.
std::pair<std::string, const char*> asset_in_file(const std::string& asset) {
  const std::filesystem::path root = data_root();
  const std::filesystem::path rel = std::filesystem::path(asset).lexically_relative(root);
  bool inside = !rel.empty() && rel.is_relative() && rel != ".";
  for (const auto& part : rel)
    if (part == "..") inside = false;
  if (inside && (root / rel).string() == asset) return {rel.generic_string(), "data_root"};
  return {asset, "as_given"};
}

void put_stroke(std::string& out, const Stroke& s) {
  out += "{\"color\":";
  put(out, s.color);
  out += ",\"width\":";
  put(out, s.width);
  out += ",\"samples\":[";
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const StrokeSample& p = s.samples[i];
    out += i ? ",\n " : "\n ";
    out += "{\"pos\":";
    put(out, p.pos);
    out += ",\"pressure\":";
    put(out, p.pressure);
    out += ",\"time\":";
    put(out, p.time);
    out += '}';
  }
  out += "]}";
}

void put_shape(std::string& out, const Shape& s) {
  out += "{\"id\":" + std::to_string(s.id) + ",\"category\":";
  put_string(out, category_info(s.category).name);
  out += ",\"color\":";
  put(out, s.color);
  out += ",\"revision\":" + std::to_string(s.revision) + ",\"asset\":";
  if (s.asset.empty()) {
    out += "null";
  } else {
    const auto [path, base] = asset_in_file(s.asset);
    out += "{\"path\":";
    put_string(out, path);
    out += ",\"base\":\"";
    out += base;
    out += "\"}";
  }
  out += ",\"asset_offset\":";
  put(out, s.asset_offset);
  out += ",\"parts\":[";
  for (std::size_t i = 0; i < s.parts.size(); ++i) {
    const ShapePart& part = s.parts[i];
    out += i ? ",\n {\"frame\":" : "\n {\"frame\":";
    put_plane(out, part.frame);
    out += ",\"region\":{\"stamps\":[";
    const auto& stamps = part.region.stamps();
    for (std::size_t k = 0; k < stamps.size(); ++k) {
      out += k ? ",\n  {\"center\":" : "\n  {\"center\":";
      put(out, stamps[k].center);
      out += ",\"radius\":";
      put(out, stamps[k].radius);
      out += stamps[k].erase ? ",\"erase\":true}" : ",\"erase\":false}";
    }
    out += "]},\"view_height\":";
    put(out, part.view_height);
    out += "}";
  }
  out += "]}";
}

void put_fibre(std::string& out, const FibreField& f) {
  out += "{\"id\":" + std::to_string(f.id) + ",\"plane\":";
  put_plane(out, f.plane);
  out += ",\"k\":";
  put(out, f.k);
  out += ",\"depth\":";
  put(out, f.depth);
  out += ",\"seed\":" + std::to_string(f.seed);
  out += f.synthesized ? ",\"synthesized\":true" : ",\"synthesized\":false";
  out += ",\"revision\":" + std::to_string(f.revision) + ",\"exemplar\":{\"frame_min\":";
  put(out, f.exemplar.frame_min);
  out += ",\"frame_max\":";
  put(out, f.exemplar.frame_max);
  out += ",\"strokes\":[";
  for (std::size_t i = 0; i < f.exemplar.strokes.size(); ++i) {
    const synth::ExemplarStroke& s = f.exemplar.strokes[i];
    out += i ? ",\n {\"color\":" : "\n {\"color\":";
    put(out, s.color);
    out += ",\"width\":";
    put(out, s.width);
    out += ",\"points\":[";
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      if (k) out += ',';
      put(out, s.points[k]);
    }
    out += "]}";
  }
  out += "]}}";
}

void put_fill(std::string& out, const ContainerFill& f) {
  out += "{\"id\":" + std::to_string(f.id) + ",\"container\":" + std::to_string(f.container) +
         ",\"elements\":[";
  for (std::size_t i = 0; i < f.elements.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(f.elements[i]);
  }
  out += "],\"seed\":" + std::to_string(f.seed) + ",\"revision\":" + std::to_string(f.revision) + "}";
}

template <class T, class Put>
void put_array(std::string& out, const char* name, const std::vector<T>& items, Put put_item) {
  out += ",\n\"";
  out += name;
  out += "\":[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i ? ",\n" : "\n";
    put_item(out, items[i]);
  }
  out += items.empty() ? "]" : "\n]";
}

// ---------------------------------------------------------------------------------------
// Reading: values of one item (a stamp, a sample, a shape without its parts...)

// A problem with a place relative to the item being read ("radius", "color[3]", "").
struct FieldError {
  std::string place;
  std::string reason;
};

std::string join_place(std::string_view base, std::string_view rel) {
  if (base.empty()) return std::string(rel);
  if (rel.empty()) return std::string(base);
  if (rel.front() == '[') return std::string(base) + std::string(rel);
  return std::string(base) + "." + std::string(rel);
}

std::string describe(const json& v) { return describe_json(v); }

const json& member(const json& obj, const char* name) {
  const auto it = obj.find(name);
  if (it == obj.end()) throw FieldError{name, "missing"};
  return *it;
}

// Finite by construction: the parser refuses numbers beyond a double, and JSON has no
// NaN or infinity literals.
double number_at(const json& v, const std::string& place) {
  if (!v.is_number()) throw FieldError{place, "expected a number, got " + describe(v)};
  return v.get<double>();
}

float float_at(const json& v, const std::string& place) {
  const double d = number_at(v, place);
  const float f = static_cast<float>(d);
  if (!std::isfinite(f)) throw FieldError{place, format_double(d) + " is beyond the range of a float"};
  return f;
}

float float_in(const json& v, const std::string& place, float lo, float hi) {
  const float f = float_at(v, place);
  if (!(f >= lo && f <= hi))
    throw FieldError{place, format_float(f) + " is outside [" + format_float(lo) + "," + format_float(hi) + "]"};
  return f;
}

float non_negative(const json& v, const std::string& place) {
  const float f = float_at(v, place);
  if (f < 0.0f) throw FieldError{place, format_float(f) + " is negative"};
  return f;
}

template <int N>
glm::vec<N, float, glm::defaultp> vec_at(const json& v, const std::string& place) {
  if (!v.is_array() || v.size() != std::size_t(N))
    throw FieldError{place, "expected an array of " + std::to_string(N) + " numbers, got " + describe(v)};
  glm::vec<N, float, glm::defaultp> out;
  for (int i = 0; i < N; ++i) out[i] = float_at(v[std::size_t(i)], place + "[" + std::to_string(i) + "]");
  return out;
}

glm::vec4 color_at(const json& v, const std::string& place) {
  const glm::vec4 c = vec_at<4>(v, place);
  for (int i = 0; i < 4; ++i)
    if (!(c[i] >= 0.0f && c[i] <= 1.0f))
      throw FieldError{place + "[" + std::to_string(i) + "]", format_float(c[i]) + " is outside [0,1]"};
  return c;
}

std::uint64_t unsigned_at(const json& v, const std::string& place, std::uint64_t max) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > max) throw FieldError{place, std::to_string(u) + " is above " + std::to_string(max)};
    return u;
  }
  if (v.is_number_integer()) throw FieldError{place, std::to_string(v.get<std::int64_t>()) + " is negative"};
  throw FieldError{place, "expected a non-negative integer, got " + describe(v)};
}

std::uint32_t id_at(const json& v, const std::string& place) {
  const auto id = std::uint32_t(unsigned_at(v, place, 0xffffffffu));
  if (id == 0) throw FieldError{place, "0 is not an id (ids start at 1)"};
  return id;
}

bool bool_at(const json& v, const std::string& place) {
  if (!v.is_boolean()) throw FieldError{place, "expected true or false, got " + describe(v)};
  return v.get<bool>();
}

const std::string& string_at(const json& v, const std::string& place) {
  if (!v.is_string()) throw FieldError{place, "expected a string, got " + describe(v)};
  return v.get_ref<const std::string&>();
}

PlaneFrame plane_at(const json& v, const std::string& place) {
  if (!v.is_object()) throw FieldError{place, "expected an object, got " + describe(v)};
  PlaneFrame p;
  p.origin = vec_at<3>(member(v, "origin"), place + ".origin");
  p.x_axis = vec_at<3>(member(v, "x_axis"), place + ".x_axis");
  p.y_axis = vec_at<3>(member(v, "y_axis"), place + ".y_axis");
  const float tol = kScenePlaneAxisTolerance;
  for (const auto& [name, axis] : {std::pair{"x_axis", p.x_axis}, std::pair{"y_axis", p.y_axis}}) {
    const double len = glm::length(glm::dvec3(axis));
    if (!(std::abs(len - 1.0) <= tol))
      throw FieldError{place + "." + name, "length " + format_float(float(len)) + " is not 1 (within " +
                                               format_float(tol) + ")"};
  }
  const double dot = glm::dot(glm::dvec3(p.x_axis), glm::dvec3(p.y_axis));
  if (!(std::abs(dot) <= tol))
    throw FieldError{place, "x_axis and y_axis are not perpendicular (dot product " + format_float(float(dot)) +
                                ", allowed within " + format_float(tol) + ")"};
  return p;
}

// An asset path from the file; see docs/scene-format.md "Imported assets".
std::string asset_at(const json& v, const std::string& place) {
  if (v.is_null()) return {};
  if (!v.is_object()) throw FieldError{place, "expected null or {\"path\",\"base\"}, got " + describe(v)};
  const std::string& path = string_at(member(v, "path"), place + ".path");
  const std::string& base = string_at(member(v, "base"), place + ".base");
  if (path.empty()) throw FieldError{place + ".path", "empty (a painted shape has \"asset\": null)"};
  if (path.size() > kMaxSceneAssetPathBytes)
    throw FieldError{place + ".path", "longer than " + std::to_string(kMaxSceneAssetPathBytes) + " bytes"};
  for (const char c : path)
    if (static_cast<unsigned char>(c) < 0x20)
      throw FieldError{place + ".path", "contains a control character"};
  if (base == "as_given") return path;
  if (base != "data_root")
    throw FieldError{place + ".base", quoted_excerpt(base) + " is not \"data_root\" or \"as_given\""};
  const std::filesystem::path rel(path);
  if (!rel.is_relative())
    throw FieldError{place + ".path", quoted_excerpt(path) + " is absolute; a data_root path is relative"};
  for (const auto& part : rel)
    if (part == "..") throw FieldError{place + ".path", quoted_excerpt(path) + " leaves the data root (\"..\")"};
  return (data_root() / rel).string();
}

// ---------------------------------------------------------------------------------------
// Reading: the streaming reader
//
// nlohmann's SAX events drive a stack of frames, one per open JSON container, each knowing
// what it is by its place in the schema. The big arrays (ink, samples, shapes, parts,
// stamps, fibres, exemplar strokes, points, fills, elements) are never built as trees:
// each of their items is collected as a small tree of its own, converted when it closes
// and appended to the item being read around it. So memory is the Document plus one item,
// whatever the file declares, and the place of every value is known for messages.

enum class Kind : std::uint8_t {
  skip,   // an unknown member (ignored, not kept) or a member already refused
  value,  // part of an item's own tree (a colour, a plane...)
  // items, each converted when it closes
  root, stroke, sample, shape, part, region, stamp, fibre, exemplar, ex_stroke, point, fill, element,
  // the streamed arrays holding them
  ink, samples, shapes, parts, stamps, fibres, ex_strokes, points, fills, elements,
};

bool is_item(Kind k) { return k >= Kind::root && k <= Kind::element; }
bool is_stream(Kind k) { return k >= Kind::ink; }

// Which kind a member `key` of a `parent` object is.
Kind member_kind(Kind parent, const std::string& key) {
  switch (parent) {
    case Kind::skip: return Kind::skip;
    case Kind::root:
      if (key == "ink") return Kind::ink;
      if (key == "shapes") return Kind::shapes;
      if (key == "fibres") return Kind::fibres;
      if (key == "fills") return Kind::fills;
      if (key == "format" || key == "version" || key == "next_shape_id" || key == "next_fibre_id" ||
          key == "next_fill_id" || key == "revision")
        return Kind::value;
      return Kind::skip;
    case Kind::stroke:
      if (key == "samples") return Kind::samples;
      return key == "color" || key == "width" ? Kind::value : Kind::skip;
    case Kind::sample: return key == "pos" || key == "pressure" || key == "time" ? Kind::value : Kind::skip;
    case Kind::shape:
      if (key == "parts") return Kind::parts;
      return key == "id" || key == "category" || key == "color" || key == "revision" || key == "asset" ||
                     key == "asset_offset"
                 ? Kind::value
                 : Kind::skip;
    case Kind::part:
      if (key == "region") return Kind::region;
      return key == "frame" || key == "view_height" ? Kind::value : Kind::skip;
    case Kind::region: return key == "stamps" ? Kind::stamps : Kind::skip;
    case Kind::stamp: return key == "center" || key == "radius" || key == "erase" ? Kind::value : Kind::skip;
    case Kind::fibre:
      if (key == "exemplar") return Kind::exemplar;
      return key == "id" || key == "plane" || key == "k" || key == "depth" || key == "seed" ||
                     key == "synthesized" || key == "revision"
                 ? Kind::value
                 : Kind::skip;
    case Kind::exemplar:
      if (key == "strokes") return Kind::ex_strokes;
      return key == "frame_min" || key == "frame_max" ? Kind::value : Kind::skip;
    case Kind::ex_stroke:
      if (key == "points") return Kind::points;
      return key == "color" || key == "width" ? Kind::value : Kind::skip;
    case Kind::fill:
      if (key == "elements") return Kind::elements;
      return key == "id" || key == "container" || key == "seed" || key == "revision" ? Kind::value : Kind::skip;
    case Kind::value: return Kind::value;
    default: return Kind::skip;  // points and elements are not objects; refused on opening
  }
}

Kind element_kind(Kind array) {
  switch (array) {
    case Kind::ink: return Kind::stroke;
    case Kind::samples: return Kind::sample;
    case Kind::shapes: return Kind::shape;
    case Kind::parts: return Kind::part;
    case Kind::stamps: return Kind::stamp;
    case Kind::fibres: return Kind::fibre;
    case Kind::ex_strokes: return Kind::ex_stroke;
    case Kind::points: return Kind::point;
    case Kind::fills: return Kind::fill;
    case Kind::elements: return Kind::element;
    case Kind::point:  // [u, v]: its numbers are the item's own tree
    case Kind::value: return Kind::value;
    default: return Kind::skip;
  }
}

enum class JsonShape : std::uint8_t { object, array, scalar };

JsonShape shape_of(Kind k) {
  if (is_stream(k) || k == Kind::point) return JsonShape::array;
  if (k == Kind::element) return JsonShape::scalar;
  return JsonShape::object;
}

std::string expected_text(Kind k) {
  if (k == Kind::point) return "[u, v]";
  if (k == Kind::element) return "a shape id";
  return shape_of(k) == JsonShape::array ? "an array" : "an object";
}

struct Problem {
  std::string place;
  std::string reason;
};

struct Frame {
  Kind kind = Kind::skip;
  bool is_array = false;
  std::size_t index = 0;  // arrays: the element being read
  std::string key;        // objects: the member being read
  json dom;               // items: the item's own tree
  json* node = nullptr;   // where children are kept (items and values), else null
  std::size_t values = 0; // items: values kept in `dom`
  bool repeated = false;  // objects: the member being read was given before (skipped)
};

class SceneReader {
public:
  static constexpr std::size_t kMaxDepth = 64;

  // The first problem in an item (reading goes on, so that a malformed file or a wrong
  // version is reported first, as the more useful message).
  std::optional<Problem> first_problem;
  // A problem that ended reading at once (hostile sizes, not an object at the top).
  std::optional<Problem> stopped;
  std::optional<Problem> malformed;
  json root;
  Document doc;

  // nlohmann SAX interface.
  bool null() { return scalar(json(nullptr)); }
  bool boolean(bool b) { return scalar(json(b)); }
  bool number_integer(json::number_integer_t v) { return scalar(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return scalar(json(v)); }
  bool string(json::string_t& s) { return scalar(json(std::move(s))); }
  bool binary(json::binary_t&) { return scalar(json(nullptr)); }  // not produced by JSON text
  bool start_object(std::size_t) { return open(false); }
  bool start_array(std::size_t) { return open(true); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = m_frames.back();
    f.key = std::move(k);
    f.repeated = f.node && f.node->contains(f.key);
    if (f.repeated) problem(place(), "appears twice");
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) {
      // "number overflow parsing '1e999'": name the member being read.
      malformed = Problem{place(), "the number " + last_token + " is too large for a double"};
      return false;
    }
    std::string what = ex.what();
    std::string where;
    if (const auto at = what.find(" at line "); at != std::string::npos) {
      if (const auto colon = what.find(": ", at); colon != std::string::npos) {
        where = what.substr(at + 1, colon - at - 1);
        what = what.substr(colon + 2);
      }
    } else if (const auto br = what.find("] "); br != std::string::npos) {
      what = what.substr(br + 2);
    }
    malformed = Problem{"", "malformed JSON" + (where.empty() ? std::string() : " " + where) + " (byte " +
                                std::to_string(position) + "): " + what};
    return false;
  }

private:
  std::deque<Frame> m_frames;  // a deque: pointers into frames stay valid on push/pop
  std::vector<std::size_t> m_items;  // indices of the item frames, innermost last
  std::size_t m_item_count = 0;
  // The streamed children of the items being read.
  std::vector<StrokeSample> m_samples;
  std::vector<ShapePart> m_parts;
  std::vector<BrushStamp> m_stamps;
  BrushRegion m_region;
  std::vector<synth::ExemplarStroke> m_ex_strokes;
  std::vector<glm::vec2> m_points;
  synth::Exemplar m_exemplar;
  std::vector<std::uint32_t> m_elements;

  // The place being read: the path through the open frames to their current members.
  std::string place() const {
    std::string p;
    for (const Frame& f : m_frames) {
      if (f.is_array) p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }

  void problem(std::string where, std::string reason) {
    if (!first_problem) first_problem = Problem{std::move(where), std::move(reason)};
  }
  bool stop(std::string where, std::string reason) {
    stopped = Problem{std::move(where), std::move(reason)};
    return false;
  }

  Kind child_kind(const Frame& parent) const {
    if (parent.is_array) return element_kind(parent.kind);
    return parent.repeated ? Kind::skip : member_kind(parent.kind, parent.key);
  }

  // Counts a value kept in the innermost item's tree.
  bool keep_value() {
    if (m_items.empty()) return true;
    if (++m_frames[m_items.back()].values > kMaxSceneValuesPerItem)
      return stop(place(), "more than " + std::to_string(kMaxSceneValuesPerItem) +
                               " JSON values in one item: not a scene file");
    return true;
  }

  bool count_item() {
    if (++m_item_count > kMaxSceneItems)
      return stop(place(), "more than " + std::to_string(kMaxSceneItems) +
                               " items (strokes, samples, shapes, stamps, points, fill elements) in one scene");
    return true;
  }

  static void advance(Frame& f) {
    if (f.is_array) ++f.index;
  }

  bool scalar(json v) {
    if (m_frames.empty()) return stop("", "expected a JSON object at the top level, got " + describe(v));
    Frame& parent = m_frames.back();
    const Kind k = child_kind(parent);
    if (k == Kind::value) {
      if (parent.is_array) parent.node->push_back(std::move(v));
      else (*parent.node)[parent.key] = std::move(v);
      if (!keep_value()) return false;
    } else if (k == Kind::element) {
      if (!count_item()) return false;
      try {
        m_elements.push_back(id_at(v, ""));
      } catch (const FieldError& e) {
        problem(place(), e.reason);
      }
    } else if (k != Kind::skip) {
      problem(place(), "expected " + expected_text(k) + ", got " + describe(v));
    }
    advance(parent);
    return true;
  }

  bool open(bool is_array) {
    if (m_frames.empty()) {
      if (is_array) return stop("", "expected a JSON object at the top level, got an array");
      Frame& f = m_frames.emplace_back();
      f.kind = Kind::root;
      f.dom = json::object();
      f.node = &f.dom;
      m_items.push_back(0);
      return true;
    }
    // The schema is 9 levels deep; a deeper file is hostile (a frame per level).
    if (m_frames.size() >= kMaxDepth) return stop(place(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    Frame& parent = m_frames.back();
    Kind k = child_kind(parent);
    if (k != Kind::skip && k != Kind::value) {
      const JsonShape want = shape_of(k);
      if (want != (is_array ? JsonShape::array : JsonShape::object)) {
        problem(place(), "expected " + expected_text(k) + ", got " + (is_array ? "an array" : "an object"));
        k = Kind::skip;
      }
    }
    json* slot = nullptr;
    if (k != Kind::skip && parent.node) {
      // A value's own slot, or a marker for a streamed member (so "missing" and
      // "appears twice" are told from the item's tree alone).
      json fresh = is_array ? json::array() : json::object();
      if (parent.is_array) {
        parent.node->push_back(std::move(fresh));
        slot = &parent.node->back();
      } else {
        slot = &((*parent.node)[parent.key] = std::move(fresh));
      }
      if (!keep_value()) return false;
    }
    if (is_item(k) && !begin_item(k)) return false;
    Frame& f = m_frames.emplace_back();
    f.kind = k;
    f.is_array = is_array;
    if (k == Kind::value) {
      f.node = slot;
    } else if (is_item(k)) {
      f.dom = is_array ? json::array() : json::object();
      f.node = &f.dom;
      m_items.push_back(m_frames.size() - 1);
    }
    return true;
  }

  bool close() {
    Frame f = std::move(m_frames.back());
    m_frames.pop_back();
    if (is_item(f.kind)) {
      m_items.pop_back();
      try {
        finish_item(f);
      } catch (const FieldError& e) {
        problem(join_place(place(), e.place), e.reason);
      }
    }
    if (!m_frames.empty()) advance(m_frames.back());
    return true;
  }

  bool begin_item(Kind k) {
    switch (k) {
      case Kind::stroke: m_samples.clear(); break;
      case Kind::shape: m_parts.clear(); break;
      case Kind::part: m_region = BrushRegion(); break;
      case Kind::region: m_stamps.clear(); break;
      case Kind::fibre: m_exemplar = synth::Exemplar(); break;
      case Kind::exemplar: m_ex_strokes.clear(); break;
      case Kind::ex_stroke: m_points.clear(); break;
      case Kind::fill: m_elements.clear(); break;
      default: break;
    }
    if (k == Kind::root || k == Kind::region || k == Kind::exemplar) return true;
    return count_item();
  }

  void finish_item(Frame& f) {
    const json& o = f.dom;
    switch (f.kind) {
      case Kind::root: root = std::move(f.dom); break;
      case Kind::sample: {
        StrokeSample s;
        s.pos = vec_at<2>(member(o, "pos"), "pos");
        s.pressure = float_in(member(o, "pressure"), "pressure", 0.0f, 1.0f);
        s.time = number_at(member(o, "time"), "time");
        m_samples.push_back(s);
        break;
      }
      case Kind::stroke: {
        Stroke s;
        member(o, "samples");
        s.color = color_at(member(o, "color"), "color");
        s.width = non_negative(member(o, "width"), "width");
        s.samples = std::move(m_samples);
        doc.ink.push_back(std::move(s));
        break;
      }
      case Kind::stamp: {
        BrushStamp s;
        s.center = vec_at<2>(member(o, "center"), "center");
        const float r = float_at(member(o, "radius"), "radius");
        // BrushRegion drops stamps of radius <= 0, so no saved region holds one.
        if (!(r > 0.0f)) throw FieldError{"radius", format_float(r) + " is not positive"};
        s.radius = r;
        s.erase = bool_at(member(o, "erase"), "erase");
        m_stamps.push_back(s);
        break;
      }
      case Kind::region:
        member(o, "stamps");
        m_region = BrushRegion();
        for (const BrushStamp& s : m_stamps) m_region.add_stamp(s);
        m_stamps.clear();
        break;
      case Kind::part: {
        ShapePart p;
        p.frame = plane_at(member(o, "frame"), "frame");
        // Optional: files written before it was saved have none (0 = not recorded).
        if (const auto vh = o.find("view_height"); vh != o.end()) p.view_height = non_negative(*vh, "view_height");
        member(o, "region");
        p.region = std::move(m_region);
        m_region = BrushRegion();
        m_parts.push_back(std::move(p));
        break;
      }
      case Kind::shape: {
        Shape s;
        s.id = id_at(member(o, "id"), "id");
        const std::string& name = string_at(member(o, "category"), "category");
        const auto category = category_from_name(name);
        if (!category) throw FieldError{"category", quoted_excerpt(name) + " is not a shape category"};
        s.category = *category;
        s.color = color_at(member(o, "color"), "color");
        s.revision = unsigned_at(member(o, "revision"), "revision", UINT64_MAX);
        s.asset = asset_at(member(o, "asset"), "asset");
        s.asset_offset = vec_at<3>(member(o, "asset_offset"), "asset_offset");
        member(o, "parts");
        s.parts = std::move(m_parts);
        doc.shapes.push_back(std::move(s));
        break;
      }
      case Kind::point: m_points.push_back(vec_at<2>(o, "")); break;
      case Kind::ex_stroke: {
        synth::ExemplarStroke s;
        member(o, "points");
        if (m_points.empty()) throw FieldError{"points", "empty (an exemplar stroke has at least one point)"};
        s.color = color_at(member(o, "color"), "color");
        s.width = non_negative(member(o, "width"), "width");
        s.points = std::move(m_points);
        m_ex_strokes.push_back(std::move(s));
        break;
      }
      case Kind::exemplar: {
        synth::Exemplar e;
        e.frame_min = vec_at<2>(member(o, "frame_min"), "frame_min");
        e.frame_max = vec_at<2>(member(o, "frame_max"), "frame_max");
        if (!(e.frame_min.x <= e.frame_max.x && e.frame_min.y <= e.frame_max.y))
          throw FieldError{"frame_max", "is below frame_min in x or y"};
        member(o, "strokes");
        e.strokes = std::move(m_ex_strokes);
        m_exemplar = std::move(e);
        break;
      }
      case Kind::fibre: {
        FibreField ff;
        ff.id = id_at(member(o, "id"), "id");
        ff.plane = plane_at(member(o, "plane"), "plane");
        ff.k = float_in(member(o, "k"), "k", 1.0f, 64.0f);  // the range texture.k allows
        ff.depth = float_at(member(o, "depth"), "depth");
        ff.seed = unsigned_at(member(o, "seed"), "seed", UINT64_MAX);
        ff.synthesized = bool_at(member(o, "synthesized"), "synthesized");
        ff.revision = unsigned_at(member(o, "revision"), "revision", UINT64_MAX);
        member(o, "exemplar");
        ff.exemplar = std::move(m_exemplar);
        doc.fibres.push_back(std::move(ff));
        break;
      }
      case Kind::fill: {
        ContainerFill fl;
        fl.id = id_at(member(o, "id"), "id");
        fl.container = id_at(member(o, "container"), "container");
        member(o, "elements");
        fl.seed = unsigned_at(member(o, "seed"), "seed", UINT64_MAX);
        fl.revision = unsigned_at(member(o, "revision"), "revision", UINT64_MAX);
        fl.elements = std::move(m_elements);
        doc.fills.push_back(std::move(fl));
        break;
      }
      default: break;
    }
  }
};

// The header, before anything else: a file of another kind or version fails for that.
void check_header(const json& root) {
  const auto fmt = root.find("format");
  if (fmt == root.end()) throw FieldError{"format", "missing (not a Bio-Sketch scene file)"};
  if (!fmt->is_string() || fmt->get_ref<const std::string&>() != kSceneFormatName)
    throw FieldError{"format", "expected \"" + std::string(kSceneFormatName) + "\", got " + describe(*fmt)};
  const auto ver = root.find("version");
  if (ver == root.end()) throw FieldError{"version", "missing"};
  if (!ver->is_number_integer()) throw FieldError{"version", "expected an integer, got " + describe(*ver)};
  if (!ver->is_number_unsigned() || ver->get<std::uint64_t>() != std::uint64_t(kSceneFormatVersion))
    throw FieldError{"version", "version " + ver->dump() + " is not supported (this build reads version " +
                                    std::to_string(kSceneFormatVersion) + ")"};
}

// Whole-document rules: members of the top level, unique ids, references, counters.
void check_document(const json& root, Document& doc) {
  for (const char* name : {"ink", "shapes", "fibres", "fills"}) member(root, name);
  const auto counter = [&](const char* name) {
    return std::uint32_t(unsigned_at(member(root, name), name, 0xffffffffu));
  };
  doc.next_shape_id = counter("next_shape_id");
  doc.next_fibre_id = counter("next_fibre_id");
  doc.next_fill_id = counter("next_fill_id");
  doc.revision = unsigned_at(member(root, "revision"), "revision", UINT64_MAX);

  // Ids unique within their list; the counter above all of them (the editor hands out
  // next_*_id and increments it, so a smaller counter would hand out a used id).
  const auto check_ids = [](const char* list, const auto& items, std::uint32_t next, const char* counter_name) {
    std::unordered_map<std::uint32_t, std::size_t> seen;
    std::uint32_t max_id = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::uint32_t id = items[i].id;
      const std::string place = std::string(list) + "[" + std::to_string(i) + "].id";
      if (auto [it, fresh] = seen.emplace(id, i); !fresh)
        throw FieldError{place, "id " + std::to_string(id) + " is also used by " + list + "[" +
                                    std::to_string(it->second) + "]"};
      max_id = std::max(max_id, id);
    }
    if (!items.empty() && next <= max_id)
      throw FieldError{counter_name, std::to_string(next) + " is not above the largest id in " + list + " (" +
                                         std::to_string(max_id) + ")"};
    return seen;
  };
  const auto shape_ids = check_ids("shapes", doc.shapes, doc.next_shape_id, "next_shape_id");
  check_ids("fibres", doc.fibres, doc.next_fibre_id, "next_fibre_id");
  check_ids("fills", doc.fills, doc.next_fill_id, "next_fill_id");

  for (std::size_t i = 0; i < doc.fills.size(); ++i) {
    const ContainerFill& f = doc.fills[i];
    const std::string place = "fills[" + std::to_string(i) + "]";
    if (!shape_ids.contains(f.container))
      throw FieldError{place + ".container", "shape " + std::to_string(f.container) + " does not exist"};
    for (std::size_t k = 0; k < f.elements.size(); ++k)
      if (!shape_ids.contains(f.elements[k]))
        throw FieldError{place + ".elements[" + std::to_string(k) + "]",
                         "shape " + std::to_string(f.elements[k]) + " does not exist"};
  }
}

std::string label_of(std::string_view name) { return name.empty() ? std::string("scene") : std::string(name); }

std::string message(const std::string& label, const std::string& place, const std::string& reason) {
  return label + ": " + (place.empty() ? "" : place + ": ") + reason;
}

}  // namespace

std::string serialize_document(const Document& doc) {
  std::string out = "{\"format\":\"";
  out += kSceneFormatName;
  out += "\",\"version\":" + std::to_string(kSceneFormatVersion);
  out += ",\n\"next_shape_id\":" + std::to_string(doc.next_shape_id) +
         ",\"next_fibre_id\":" + std::to_string(doc.next_fibre_id) +
         ",\"next_fill_id\":" + std::to_string(doc.next_fill_id) + ",\"revision\":" + std::to_string(doc.revision);
  put_array(out, "ink", doc.ink, put_stroke);
  put_array(out, "shapes", doc.shapes, put_shape);
  put_array(out, "fibres", doc.fibres, put_fibre);
  put_array(out, "fills", doc.fills, put_fill);
  out += "}\n";
  return out;
}

std::expected<Document, std::string> parse_document(std::string_view text, std::string_view file_label) {
  const std::string label = label_of(file_label);
  if (text.size() > kMaxSceneFileBytes)
    return std::unexpected(message(label, "", "the scene is " + std::to_string(text.size()) +
                                                  " bytes, more than the " +
                                                  std::to_string(kMaxSceneFileBytes >> 20) + " MiB limit"));
  SceneReader reader;
  json::sax_parse(text.begin(), text.end(), &reader, json::input_format_t::json, /*strict=*/true);
  if (reader.stopped) return std::unexpected(message(label, reader.stopped->place, reader.stopped->reason));
  if (reader.malformed) return std::unexpected(message(label, reader.malformed->place, reader.malformed->reason));
  try {
    check_header(reader.root);
    if (reader.first_problem)
      return std::unexpected(message(label, reader.first_problem->place, reader.first_problem->reason));
    check_document(reader.root, reader.doc);
  } catch (const FieldError& e) {
    return std::unexpected(message(label, e.place, e.reason));
  }
  return std::move(reader.doc);
}

std::expected<Document, std::string> load_document(const std::filesystem::path& path) {
  const std::string label = label_of(path.filename().string());
  const auto fail = [&](std::string reason) { return std::unexpected(message(label, "", std::move(reason))); };
  auto text = read_file_capped(path, kMaxSceneFileBytes);
  if (!text) return fail(std::move(text.error()));
  return parse_document(*text, label);
}

std::expected<void, std::string> save_document(const std::filesystem::path& path, const Document& doc) {
  for (std::size_t i = 0; i < doc.shapes.size(); ++i)
    if (!is_valid_utf8(doc.shapes[i].asset))
      return std::unexpected("not saved: shapes[" + std::to_string(i) +
                             "].asset: the path is not valid UTF-8, which a JSON file cannot hold");
  const std::string text = serialize_document(doc);
  // A document that would not load back is refused here, while the person still has it.
  if (auto back = parse_document(text, "document"); !back)
    return std::unexpected("not saved, the document would not load back: " + back.error());
  return save_text_atomic(path, text);
}

}  // namespace bs
