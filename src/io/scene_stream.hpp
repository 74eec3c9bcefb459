#pragma once
// The scene file's streaming reader (inside io; io/scene_file.hpp is the interface).
//
// nlohmann's SAX events drive a stack of frames, one per open JSON container. What each
// container is comes from the ItemReaders: an item (a stroke, a stamp, a trajectory, an
// event's recorded state...) says which of its members are plain values, which are nested
// items and which are streamed arrays of items (and whose reader reads those). Streamed
// arrays are never built as trees: each of their elements is collected as a small tree of
// its own, handed to its reader when it closes (ItemReader::finish) and then dropped. So
// memory is the document plus one item, whatever the file declares, and the place of
// every value is known for messages. The limits of io/scene_file.hpp (items, values per
// item, nesting) are enforced here, while reading.
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/json_error.hpp"
#include "core/json_reader.hpp"

namespace bs::scene {

enum class JsonShape : std::uint8_t { object, array, scalar };

class ItemReader;

// What a member of an object item is to the streaming reader.
struct Member {
  enum class Kind : std::uint8_t {
    skip,    // not part of the item (an unknown member: ignored, never kept)
    value,   // kept in the item's own tree (a colour, a plane, an id...)
    item,    // a nested object item, read by `reader` (a part's region)
    stream,  // an array whose elements are items of `reader` (a stroke's samples)
  };
  Kind kind = Kind::skip;
  ItemReader* reader = nullptr;
};

inline Member value_member() { return {Member::Kind::value, nullptr}; }
inline Member item_member(ItemReader& r) { return {Member::Kind::item, &r}; }
inline Member stream_member(ItemReader& r) { return {Member::Kind::stream, &r}; }
// A value member when `key` is one of `values`, else skipped.
Member value_member_if(std::string_view key, std::initializer_list<std::string_view> values);

// The reader of one kind of item. It owns what it has read (its output, or a pointer to
// the collection it appends to) and the readers of its streamed members, whose outputs
// it takes when it finishes.
class ItemReader {
public:
  virtual ~ItemReader() = default;
  // What the item is in JSON (most are objects; an exemplar point is [u, v], a fill
  // element a bare id), and how that is named in a refusal ("an object", "[u, v]").
  virtual JsonShape shape() const { return JsonShape::object; }
  virtual std::string expected() const { return "an object"; }
  // What member `key` of an object item is.
  virtual Member member(std::string_view key) = 0;
  // A new item starts: forget the streamed children of the previous one.
  virtual void begin() {}
  // The item has closed: `item` is its own tree (its streamed members are only markers,
  // their elements having been handed to their readers already). Throws JsonError at a
  // place relative to the item.
  virtual void finish(const JsonCursor& item) = 0;
};

struct StreamedScene {
  nlohmann::json root;  // the top-level object's own tree (streamed members are markers)
  // A problem that ended reading at once (hostile sizes, not an object at the top).
  std::optional<JsonError> stopped;
  std::optional<JsonError> malformed;
  // The first problem inside an item (reading goes on, so that a malformed file or a
  // wrong version is reported first, as the more useful message).
  std::optional<JsonError> first_problem;
};

// Reads `text` with `root` as the reader of the top-level object. Errors carry no file.
StreamedScene stream_scene(std::string_view text, ItemReader& root);

}  // namespace bs::scene
