#include "io/scene_stream.hpp"

#include <deque>
#include <utility>
#include <vector>

#include "io/scene_file.hpp"

namespace bs::scene {

using nlohmann::json;

Member value_member_if(std::string_view key, std::initializer_list<std::string_view> values) {
  for (const std::string_view v : values)
    if (key == v) return value_member();
  return {};
}

namespace {

enum class FrameKind : std::uint8_t { skip, value, item, stream };

struct Child {
  FrameKind kind = FrameKind::skip;
  ItemReader* reader = nullptr;  // item: its reader; stream: its elements' reader
};

struct Frame {
  FrameKind kind = FrameKind::skip;
  ItemReader* reader = nullptr;
  bool is_array = false;
  std::size_t index = 0;  // arrays: the element being read
  std::string key;        // objects: the member being read
  json dom;               // items: the item's own tree
  json* node = nullptr;   // where children are kept (items and values), else null
  std::size_t values = 0; // items: values kept in `dom`
  bool repeated = false;  // objects: the member being read was given before (skipped)
};

JsonShape shape_of(const Child& c) { return c.kind == FrameKind::stream ? JsonShape::array : c.reader->shape(); }
std::string expected_text(const Child& c) { return c.kind == FrameKind::stream ? "an array" : c.reader->expected(); }

class SceneSax {
public:
  static constexpr std::size_t kMaxDepth = 64;

  explicit SceneSax(ItemReader& root) : m_root(root) {}
  StreamedScene result;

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
      result.malformed = JsonError{{}, place(), number_overflow_reason(last_token)};
      return false;
    }
    result.malformed = JsonError{{}, {}, malformed_json_reason(ex.what(), position)};
    return false;
  }

private:
  ItemReader& m_root;
  std::deque<Frame> m_frames;  // a deque: pointers into frames stay valid on push/pop
  std::vector<std::size_t> m_items;  // indices of the item frames, innermost last
  std::size_t m_item_count = 0;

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
    if (!result.first_problem) result.first_problem = JsonError{{}, std::move(where), std::move(reason)};
  }
  bool stop(std::string where, std::string reason) {
    result.stopped = JsonError{{}, std::move(where), std::move(reason)};
    return false;
  }

  static Child child_of(const Frame& parent) {
    switch (parent.kind) {
      case FrameKind::skip: return {};
      case FrameKind::value: return {FrameKind::value, nullptr};
      case FrameKind::stream: return {FrameKind::item, parent.reader};  // its elements
      case FrameKind::item: {
        if (parent.is_array) return {FrameKind::value, nullptr};  // [u, v]: the item's own numbers
        if (parent.repeated) return {};
        const Member m = parent.reader->member(parent.key);
        switch (m.kind) {
          case Member::Kind::skip: return {};
          case Member::Kind::value: return {FrameKind::value, nullptr};
          case Member::Kind::item: return {FrameKind::item, m.reader};
          case Member::Kind::stream: return {FrameKind::stream, m.reader};
        }
      }
    }
    return {};
  }

  // Counts a value kept in the innermost item's tree.
  bool keep_value() {
    if (m_items.empty()) return true;
    if (++m_frames[m_items.back()].values > kMaxSceneValuesPerItem)
      return stop(place(), "more than " + std::to_string(kMaxSceneValuesPerItem) +
                               " JSON values in one item: not a scene file");
    return true;
  }

  // Elements of streamed arrays count toward the document's size; the top level and the
  // nested objects (a region, an exemplar, a recorded state) are one per item around them.
  bool count_item() {
    if (++m_item_count > kMaxSceneItems)
      return stop(place(), "more than " + std::to_string(kMaxSceneItems) +
                               " items (elements of the scene's arrays: strokes, samples, shapes, stamps, "
                               "points, fill elements, states...) in one scene");
    return true;
  }

  static void advance(Frame& f) {
    if (f.is_array) ++f.index;
  }

  bool scalar(json v) {
    if (m_frames.empty()) return stop("", "expected a JSON object at the top level, got " + describe_json(v));
    Frame& parent = m_frames.back();
    const Child c = child_of(parent);
    if (c.kind == FrameKind::value) {
      if (parent.is_array) parent.node->push_back(std::move(v));
      else (*parent.node)[parent.key] = std::move(v);
      if (!keep_value()) return false;
    } else if (c.kind == FrameKind::item && c.reader->shape() == JsonShape::scalar) {
      // A bare value as an item of its own (a fill element's id).
      if (parent.kind == FrameKind::stream && !count_item()) return false;
      c.reader->begin();
      try {
        c.reader->finish(JsonCursor(v));
      } catch (const JsonError& e) {
        problem(join_json_place(place(), e.place), e.reason);
      }
    } else if (c.kind != FrameKind::skip) {
      problem(place(), "expected " + expected_text(c) + ", got " + describe_json(v));
    }
    advance(parent);
    return true;
  }

  bool open(bool is_array) {
    if (m_frames.empty()) {
      if (is_array) return stop("", "expected a JSON object at the top level, got an array");
      Frame& f = m_frames.emplace_back();
      f.kind = FrameKind::item;
      f.reader = &m_root;
      f.dom = json::object();
      f.node = &f.dom;
      m_items.push_back(0);
      m_root.begin();
      return true;
    }
    // The schema is 9 levels deep; a deeper file is hostile (a frame per level).
    if (m_frames.size() >= kMaxDepth) return stop(place(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    Frame& parent = m_frames.back();
    Child c = child_of(parent);
    if (c.kind == FrameKind::item || c.kind == FrameKind::stream) {
      if (shape_of(c) != (is_array ? JsonShape::array : JsonShape::object)) {
        problem(place(), "expected " + expected_text(c) + ", got " + (is_array ? "an array" : "an object"));
        c = {};
      }
    }
    json* slot = nullptr;
    if (c.kind != FrameKind::skip && parent.node) {
      // A value's own slot, or a marker for a streamed member or nested item (so
      // "missing" and "appears twice" are told from the item's tree alone).
      json fresh = is_array ? json::array() : json::object();
      if (parent.is_array) {
        parent.node->push_back(std::move(fresh));
        slot = &parent.node->back();
      } else {
        slot = &((*parent.node)[parent.key] = std::move(fresh));
      }
      if (!keep_value()) return false;
    }
    if (c.kind == FrameKind::item) {
      if (parent.kind == FrameKind::stream && !count_item()) return false;
      c.reader->begin();
    }
    Frame& f = m_frames.emplace_back();
    f.kind = c.kind;
    f.reader = c.reader;
    f.is_array = is_array;
    if (c.kind == FrameKind::value) {
      f.node = slot;
    } else if (c.kind == FrameKind::item) {
      f.dom = is_array ? json::array() : json::object();
      f.node = &f.dom;
      m_items.push_back(m_frames.size() - 1);
    }
    return true;
  }

  bool close() {
    Frame f = std::move(m_frames.back());
    m_frames.pop_back();
    if (f.kind == FrameKind::item) {
      m_items.pop_back();
      try {
        f.reader->finish(JsonCursor(f.dom));
      } catch (const JsonError& e) {
        problem(join_json_place(place(), e.place), e.reason);
      }
      if (m_frames.empty()) result.root = std::move(f.dom);
    }
    if (!m_frames.empty()) advance(m_frames.back());
    return true;
  }
};

}  // namespace

StreamedScene stream_scene(std::string_view text, ItemReader& root) {
  SceneSax sax(root);
  json::sax_parse(text.begin(), text.end(), &sax, json::input_format_t::json, /*strict=*/true);
  return std::move(sax.result);
}

}  // namespace bs::scene
