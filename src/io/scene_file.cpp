#include "io/scene_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "core/atomic_file.hpp"
#include "core/json_reader.hpp"
#include "core/number_text.hpp"
#include "core/paths.hpp"
#include "core/read_file.hpp"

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
// Reading: values of one item (a stamp, a sample, a shape without its parts...), through
// core/json_reader.hpp's cursor. Places are relative to the item; the streaming reader
// below puts the item's own place in front.

glm::vec4 color_at(const JsonCursor& v) {
  const glm::vec4 c = v.vec4();
  for (std::size_t i = 0; i < 4; ++i)
    if (!(c[int(i)] >= 0.0f && c[int(i)] <= 1.0f)) v.at(i).fail(format_float(c[int(i)]) + " is outside [0,1]");
  return c;
}

std::uint32_t id_at(const JsonCursor& v) {
  const auto id = std::uint32_t(v.unsigned_integer(0xffffffffu));
  if (id == 0) v.fail("0 is not an id (ids start at 1)");
  return id;
}

PlaneFrame plane_at(const JsonCursor& v) {
  v.object();
  PlaneFrame p;
  p.origin = v.at("origin").vec3();
  p.x_axis = v.at("x_axis").vec3();
  p.y_axis = v.at("y_axis").vec3();
  const float tol = kScenePlaneAxisTolerance;
  for (const auto& [name, axis] : {std::pair{"x_axis", p.x_axis}, std::pair{"y_axis", p.y_axis}}) {
    const double len = glm::length(glm::dvec3(axis));
    if (!(std::abs(len - 1.0) <= tol))
      v.fail_at(name, "length " + format_float(float(len)) + " is not 1 (within " + format_float(tol) + ")");
  }
  const double dot = glm::dot(glm::dvec3(p.x_axis), glm::dvec3(p.y_axis));
  if (!(std::abs(dot) <= tol))
    v.fail("x_axis and y_axis are not perpendicular (dot product " + format_float(float(dot)) + ", allowed within " +
           format_float(tol) + ")");
  return p;
}

// An asset path from the file; see docs/scene-format.md "Imported assets".
std::string asset_at(const JsonCursor& v) {
  if (v.is_null()) return {};
  if (!v.value().is_object()) v.fail("expected null or {\"path\",\"base\"}, got " + describe_json(v.value()));
  const JsonCursor path_value = v.at("path");
  const std::string& path = path_value.string();
  const JsonCursor base_value = v.at("base");
  const std::string& base = base_value.string();
  if (path.empty()) path_value.fail("empty (a painted shape has \"asset\": null)");
  if (path.size() > kMaxSceneAssetPathBytes)
    path_value.fail("longer than " + std::to_string(kMaxSceneAssetPathBytes) + " bytes");
  for (const char c : path)
    if (static_cast<unsigned char>(c) < 0x20) path_value.fail("contains a control character");
  if (base == "as_given") return path;
  if (base != "data_root") base_value.fail(quoted_excerpt(base) + " is not \"data_root\" or \"as_given\"");
  const std::filesystem::path rel(path);
  if (!rel.is_relative()) path_value.fail(quoted_excerpt(path) + " is absolute; a data_root path is relative");
  for (const auto& part : rel)
    if (part == "..") path_value.fail(quoted_excerpt(path) + " leaves the data root (\"..\")");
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
  std::optional<JsonError> first_problem;
  // A problem that ended reading at once (hostile sizes, not an object at the top).
  std::optional<JsonError> stopped;
  std::optional<JsonError> malformed;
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
      malformed = JsonError{{}, place(), number_overflow_reason(last_token)};
      return false;
    }
    malformed = JsonError{{}, {}, malformed_json_reason(ex.what(), position)};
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

  void problem(std::string where, std::string reason) {
    if (!first_problem) first_problem = JsonError{{}, std::move(where), std::move(reason)};
  }
  bool stop(std::string where, std::string reason) {
    stopped = JsonError{{}, std::move(where), std::move(reason)};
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
    if (m_frames.empty()) return stop("", "expected a JSON object at the top level, got " + describe_json(v));
    Frame& parent = m_frames.back();
    const Kind k = child_kind(parent);
    if (k == Kind::value) {
      if (parent.is_array) parent.node->push_back(std::move(v));
      else (*parent.node)[parent.key] = std::move(v);
      if (!keep_value()) return false;
    } else if (k == Kind::element) {
      if (!count_item()) return false;
      try {
        m_elements.push_back(id_at(JsonCursor(v)));
      } catch (const JsonError& e) {
        problem(place(), e.reason);
      }
    } else if (k != Kind::skip) {
      problem(place(), "expected " + expected_text(k) + ", got " + describe_json(v));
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
      } catch (const JsonError& e) {
        problem(join_json_place(place(), e.place), e.reason);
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
    // Streamed members ("samples", "parts"...) are only checked for presence here: their
    // items were read as they streamed in.
    const JsonCursor o(f.dom);
    switch (f.kind) {
      case Kind::root: root = std::move(f.dom); break;
      case Kind::sample: {
        StrokeSample s;
        s.pos = o.at("pos").vec2();
        s.pressure = o.at("pressure").float_in(0.0f, 1.0f);
        s.time = o.at("time").number();
        m_samples.push_back(s);
        break;
      }
      case Kind::stroke: {
        Stroke s;
        o.at("samples");
        s.color = color_at(o.at("color"));
        s.width = o.at("width").non_negative_float();
        s.samples = std::move(m_samples);
        doc.ink.push_back(std::move(s));
        break;
      }
      case Kind::stamp: {
        BrushStamp s;
        s.center = o.at("center").vec2();
        const JsonCursor radius = o.at("radius");
        const float r = radius.to_float();
        // BrushRegion drops stamps of radius <= 0, so no saved region holds one.
        if (!(r > 0.0f)) radius.fail(format_float(r) + " is not positive");
        s.radius = r;
        s.erase = o.at("erase").boolean();
        m_stamps.push_back(s);
        break;
      }
      case Kind::region:
        o.at("stamps");
        m_region = BrushRegion();
        for (const BrushStamp& s : m_stamps) m_region.add_stamp(s);
        m_stamps.clear();
        break;
      case Kind::part: {
        ShapePart p;
        p.frame = plane_at(o.at("frame"));
        // Optional: files written before it was saved have none (0 = not recorded).
        if (const auto vh = o.find("view_height")) p.view_height = vh->non_negative_float();
        o.at("region");
        p.region = std::move(m_region);
        m_region = BrushRegion();
        m_parts.push_back(std::move(p));
        break;
      }
      case Kind::shape: {
        Shape s;
        s.id = id_at(o.at("id"));
        const JsonCursor category_name = o.at("category");
        const auto category = category_from_name(category_name.string());
        if (!category) category_name.fail(quoted_excerpt(category_name.string()) + " is not a shape category");
        s.category = *category;
        s.color = color_at(o.at("color"));
        s.revision = o.at("revision").unsigned_integer();
        s.asset = asset_at(o.at("asset"));
        s.asset_offset = o.at("asset_offset").vec3();
        o.at("parts");
        s.parts = std::move(m_parts);
        doc.shapes.push_back(std::move(s));
        break;
      }
      case Kind::point: m_points.push_back(o.vec2()); break;
      case Kind::ex_stroke: {
        synth::ExemplarStroke s;
        o.at("points");
        if (m_points.empty()) o.fail_at("points", "empty (an exemplar stroke has at least one point)");
        s.color = color_at(o.at("color"));
        s.width = o.at("width").non_negative_float();
        s.points = std::move(m_points);
        m_ex_strokes.push_back(std::move(s));
        break;
      }
      case Kind::exemplar: {
        synth::Exemplar e;
        e.frame_min = o.at("frame_min").vec2();
        e.frame_max = o.at("frame_max").vec2();
        if (!(e.frame_min.x <= e.frame_max.x && e.frame_min.y <= e.frame_max.y))
          o.fail_at("frame_max", "is below frame_min in x or y");
        o.at("strokes");
        e.strokes = std::move(m_ex_strokes);
        m_exemplar = std::move(e);
        break;
      }
      case Kind::fibre: {
        FibreField ff;
        ff.id = id_at(o.at("id"));
        ff.plane = plane_at(o.at("plane"));
        ff.k = o.at("k").float_in(1.0f, 64.0f);  // the range texture.k allows
        ff.depth = o.at("depth").to_float();
        ff.seed = o.at("seed").unsigned_integer();
        ff.synthesized = o.at("synthesized").boolean();
        ff.revision = o.at("revision").unsigned_integer();
        o.at("exemplar");
        ff.exemplar = std::move(m_exemplar);
        doc.fibres.push_back(std::move(ff));
        break;
      }
      case Kind::fill: {
        ContainerFill fl;
        fl.id = id_at(o.at("id"));
        fl.container = id_at(o.at("container"));
        o.at("elements");
        fl.seed = o.at("seed").unsigned_integer();
        fl.revision = o.at("revision").unsigned_integer();
        fl.elements = std::move(m_elements);
        doc.fills.push_back(std::move(fl));
        break;
      }
      default: break;
    }
  }
};

// The header, before anything else: a file of another kind or version fails for that.
void check_header(const JsonCursor& root) {
  const auto fmt = root.find("format");
  if (!fmt) root.fail_at("format", "missing (not a Bio-Sketch scene file)");
  if (!fmt->value().is_string() || fmt->string() != kSceneFormatName)
    fmt->fail("expected \"" + std::string(kSceneFormatName) + "\", got " + describe_json(fmt->value()));
  const JsonCursor version = root.at("version");
  const std::int64_t v = version.integer(INT64_MIN, INT64_MAX);
  if (v != kSceneFormatVersion)
    version.fail("version " + std::to_string(v) + " is not supported (this build reads version " +
                 std::to_string(kSceneFormatVersion) + ")");
}

// Whole-document rules: members of the top level, unique ids, references, counters.
void check_document(const JsonCursor& root, Document& doc) {
  for (const char* name : {"ink", "shapes", "fibres", "fills"}) root.at(name);
  const auto counter = [&](const char* name) { return std::uint32_t(root.at(name).unsigned_integer(0xffffffffu)); };
  doc.next_shape_id = counter("next_shape_id");
  doc.next_fibre_id = counter("next_fibre_id");
  doc.next_fill_id = counter("next_fill_id");
  doc.revision = root.at("revision").unsigned_integer();

  // Ids unique within their list; the counter above all of them (the editor hands out
  // next_*_id and increments it, so a smaller counter would hand out a used id).
  const auto check_ids = [](const char* list, const auto& items, std::uint32_t next, const char* counter_name) {
    std::unordered_map<std::uint32_t, std::size_t> seen;
    std::uint32_t max_id = 0;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::uint32_t id = items[i].id;
      if (auto [it, fresh] = seen.emplace(id, i); !fresh)
        throw JsonError{{}, std::string(list) + "[" + std::to_string(i) + "].id",
                        "id " + std::to_string(id) + " is also used by " + list + "[" + std::to_string(it->second) +
                            "]"};
      max_id = std::max(max_id, id);
    }
    if (!items.empty() && next <= max_id)
      throw JsonError{{}, counter_name,
                      std::to_string(next) + " is not above the largest id in " + list + " (" +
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
      throw JsonError{{}, place + ".container", "shape " + std::to_string(f.container) + " does not exist"};
    for (std::size_t k = 0; k < f.elements.size(); ++k)
      if (!shape_ids.contains(f.elements[k]))
        throw JsonError{{}, place + ".elements[" + std::to_string(k) + "]",
                        "shape " + std::to_string(f.elements[k]) + " does not exist"};
  }
}

std::string label_of(std::string_view name) { return name.empty() ? std::string("scene") : std::string(name); }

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
  const auto refuse = [&](const JsonError& e) { return std::unexpected(JsonError{label, e.place, e.reason}.message()); };
  if (text.size() > kMaxSceneFileBytes)
    return refuse({{}, {},
                   "the scene is " + std::to_string(text.size()) + " bytes, more than the " +
                       std::to_string(kMaxSceneFileBytes >> 20) + " MiB limit"});
  SceneReader reader;
  json::sax_parse(text.begin(), text.end(), &reader, json::input_format_t::json, /*strict=*/true);
  if (reader.stopped) return refuse(*reader.stopped);
  if (reader.malformed) return refuse(*reader.malformed);
  auto checked = run_json_checks(label, [&] {
    const JsonCursor root(reader.root);
    check_header(root);
    if (reader.first_problem) throw *reader.first_problem;
    check_document(root, reader.doc);
  });
  if (!checked) return std::unexpected(checked.error().message());
  return std::move(reader.doc);
}

std::expected<Document, std::string> load_document(const std::filesystem::path& path) {
  const std::string label = label_of(path.filename().string());
  auto text = read_file_capped(path, kMaxSceneFileBytes);
  if (!text) return std::unexpected(JsonError{label, {}, std::move(text.error())}.message());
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
  return write_file_atomic(path, text);
}

}  // namespace bs
