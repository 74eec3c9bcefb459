#include "io/scene_file.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/json_reader.hpp"
#include "core/number_text.hpp"
#include "core/read_file.hpp"
#include "io/scene_items.hpp"
#include "io/scene_stream.hpp"

namespace bs {

namespace {

// Everything below visits the document's collections through kDocumentCollections
// (model/document.hpp) and finds each one's file form by its element type
// (io/scene_items.hpp): no collection is named here.

// ---------------------------------------------------------------------------------------
// Writing

template <class T>
void put_array(std::string& out, std::string_view name, const std::vector<T>& items) {
  out += ",\n\"";
  out += name;
  out += "\":[";
  for (std::size_t i = 0; i < items.size(); ++i) {
    out += i ? ",\n" : "\n";
    scene::put(out, items[i]);
  }
  out += items.empty() ? "]" : "\n]";
}

// ---------------------------------------------------------------------------------------
// Reading

// The top level: the header, the document's revision and the id counters are values;
// each collection is a streamed array read by its element type's reader, straight into
// the document being built.
class RootReader final : public scene::ItemReader {
public:
  explicit RootReader(Document& doc) {
    for_each_collection(doc, [&](std::string_view name, auto& collection) {
      m_collections.emplace_back(name, scene::element_reader(collection));
    });
    for_each_id_counter(doc, [&](std::string_view name, std::uint32_t&) { m_counters.push_back(name); });
  }
  scene::Member member(std::string_view key) override {
    for (const auto& [name, reader] : m_collections)
      if (key == name) return scene::stream_member(*reader);
    for (const std::string_view name : m_counters)
      if (key == name) return scene::value_member();
    return scene::value_member_if(key, {"format", "version", "revision"});
  }
  void finish(const JsonCursor&) override {}  // checked as a whole once the file is read

private:
  std::vector<std::pair<std::string_view, std::unique_ptr<scene::ItemReader>>> m_collections;
  std::vector<std::string_view> m_counters;
};

// The header, before anything else: a file of another kind or version fails for that.
// Returns the file's version.
int check_header(const JsonCursor& root) {
  const auto fmt = root.find("format");
  if (!fmt) root.fail_at("format", "missing (not a Bio-Sketch scene file)");
  if (!fmt->value().is_string() || fmt->string() != kSceneFormatName)
    fmt->fail("expected \"" + std::string(kSceneFormatName) + "\", got " + describe_json(fmt->value()));
  const JsonCursor version = root.at("version");
  const std::int64_t v = version.integer(INT64_MIN, INT64_MAX);
  if (v < kSceneFormatOldestVersion || v > kSceneFormatVersion)
    version.fail("version " + std::to_string(v) + " is not supported (this build reads versions " +
                 std::to_string(kSceneFormatOldestVersion) + " to " + std::to_string(kSceneFormatVersion) + ")");
  return int(v);
}

// Ids unique within their list, each indexed; the counter above all of them (the editor
// hands out next_*_id and increments it, so a smaller counter would hand out a used id).
template <class T>
void index_ids(std::string_view list, const std::vector<T>& items, std::uint32_t next, std::string_view counter_name,
               std::unordered_map<std::uint32_t, std::size_t>& seen) {
  std::uint32_t max_id = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::uint32_t id = items[i].id;
    if (auto [it, fresh] = seen.emplace(id, i); !fresh)
      throw JsonError{{}, scene::item_place(list, i, "id"),
                      "id " + std::to_string(id) + " is also used by " + scene::item_place(list, it->second)};
    max_id = std::max(max_id, id);
  }
  if (!items.empty() && next <= max_id)
    throw JsonError{{}, std::string(counter_name),
                    std::to_string(next) + " is not above the largest id in " + std::string(list) + " (" +
                        std::to_string(max_id) + ")"};
}

// Whole-document rules: members of the top level, counters, unique ids, references.
// A collection (and its counter) that the file's version did not have may be absent:
// it is empty (and its counter 1).
void check_document(const JsonCursor& root, int version, Document& doc) {
  const auto in_version = [version](const auto& c) {
    return version >= scene::kSceneVersionOf<CollectionElement<std::remove_cvref_t<decltype(c)>>>;
  };
  const auto each = [](auto&& f) { std::apply([&](const auto&... c) { (f(c), ...); }, kDocumentCollections); };
  each([&](const auto& c) {
    if (in_version(c)) root.at(c.name);
  });
  each([&](const auto& c) {
    if constexpr (kHasIdCounter<std::remove_cvref_t<decltype(c)>>)
      if (in_version(c) || root.has(c.counter_name))
        doc.*(c.counter) = std::uint32_t(root.at(c.counter_name).unsigned_integer(0xffffffffu));
  });
  doc.revision = root.at("revision").unsigned_integer();

  scene::DocumentIds ids;
  each([&](const auto& c) {
    using C = std::remove_cvref_t<decltype(c)>;
    if constexpr (kHasIdCounter<C>)
      index_ids(c.name, doc.*(c.member), doc.*(c.counter), c.counter_name, ids.of<CollectionElement<C>>());
  });
  each([&](const auto& c) { scene::check_references(ids, c.name, doc.*(c.member)); });
}

std::string label_of(std::string_view name) { return name.empty() ? std::string("scene") : std::string(name); }

}  // namespace

std::string serialize_document(const Document& doc) {
  std::string out = "{\"format\":\"";
  out += kSceneFormatName;
  out += "\",\"version\":" + std::to_string(kSceneFormatVersion) + ",\n";
  bool first = true;
  for_each_id_counter(doc, [&](std::string_view name, std::uint32_t next) {
    out += first ? "\"" : ",\"";
    out += name;
    out += "\":" + std::to_string(next);
    first = false;
  });
  out += ",\"revision\":" + std::to_string(doc.revision);
  for_each_collection(doc, [&](std::string_view name, const auto& items) { put_array(out, name, items); });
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
  // Read into a document of its own: nothing reaches the caller unless all of it passes.
  Document doc;
  RootReader root_reader(doc);
  scene::StreamedScene read = scene::stream_scene(text, root_reader);
  if (read.stopped) return refuse(*read.stopped);
  if (read.malformed) return refuse(*read.malformed);
  auto checked = run_json_checks(label, [&] {
    const JsonCursor root(read.root);
    const int version = check_header(root);
    if (read.first_problem) throw *read.first_problem;
    check_document(root, version, doc);
  });
  if (!checked) return std::unexpected(checked.error().message());
  return doc;
}

std::expected<Document, std::string> load_document(const std::filesystem::path& path) {
  const std::string label = label_of(path.filename().string());
  auto text = read_file_capped(path, kMaxSceneFileBytes);
  if (!text) return std::unexpected(JsonError{label, {}, std::move(text.error())}.message());
  return parse_document(*text, label);
}

std::expected<void, std::string> save_document(const std::filesystem::path& path, const Document& doc) {
  std::optional<std::string> refused;
  for_each_collection(doc, [&](std::string_view name, const auto& items) {
    for (std::size_t i = 0; i < items.size() && !refused; ++i)
      if (const std::string_view member = scene::non_utf8_member(items[i]); !member.empty())
        refused = "not saved: " + scene::item_place(name, i, member) +
                  ": the text is not valid UTF-8, which a JSON file cannot hold";
  });
  if (refused) return std::unexpected(*refused);
  const std::string text = serialize_document(doc);
  // A document that would not load back is refused here, while the person still has it.
  if (auto back = parse_document(text, "document"); !back)
    return std::unexpected("not saved, the document would not load back: " + back.error());
  return write_file_atomic(path, text);
}

}  // namespace bs
