#pragma once
// The file form of every element type of the document (inside io; the format is in
// docs/scene-format.md). The scene file (io/scene_file.cpp) walks kDocumentCollections
// (model/document.hpp) and finds each collection's form here by its element type:
//
//   put(out, element)                      writes one element (one JSON object)
//   element_reader(collection)             reads the elements of a streamed array into it
//   check_references(ids, name, elements)  rules between collections (an id that must exist)
//   kSceneVersionOf<T>                     the format version the collection appeared in
//   non_utf8_member(element)               a string of it that JSON cannot hold
//
// A new collection is one line in kDocumentCollections plus these for its element type
// (put and element_reader required; the others when it has references, is newer than
// version 1 or holds strings; without them it has none to check). Adding one changes
// the format: bump kSceneFormatVersion and set its kSceneVersionOf. The forms of the
// sketch are in scene_sketch_items.cpp, those of the story in scene_story_items.cpp.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "io/scene_stream.hpp"
#include "io/scene_values.hpp"
#include "model/document.hpp"

namespace bs::scene {

// Sketch (scene_sketch_items.cpp).
void put(std::string& out, const Stroke& s);
void put(std::string& out, const Shape& s);
void put(std::string& out, const FibreField& f);
void put(std::string& out, const ContainerFill& f);
std::unique_ptr<ItemReader> element_reader(std::vector<Stroke>& out);
std::unique_ptr<ItemReader> element_reader(std::vector<Shape>& out);
std::unique_ptr<ItemReader> element_reader(std::vector<FibreField>& out);
std::unique_ptr<ItemReader> element_reader(std::vector<ContainerFill>& out);

// Story (scene_story_items.cpp).
void put(std::string& out, const Trajectory& t);
void put(std::string& out, const RandomMotion& m);
void put(std::string& out, const StoryEvent& e);
std::unique_ptr<ItemReader> element_reader(std::vector<Trajectory>& out);
std::unique_ptr<ItemReader> element_reader(std::vector<RandomMotion>& out);
std::unique_ptr<ItemReader> element_reader(std::vector<StoryEvent>& out);

template <class T>
inline constexpr int kSceneVersionOf = 1;
template <>
inline constexpr int kSceneVersionOf<Trajectory> = 2;
template <>
inline constexpr int kSceneVersionOf<RandomMotion> = 2;
template <>
inline constexpr int kSceneVersionOf<StoryEvent> = 2;

// The ids in use in every collection with ids, by element type, each with its index.
class DocumentIds {
public:
  template <class T>
  std::unordered_map<std::uint32_t, std::size_t>& of() {
    return std::get<Index<T>>(m_indexes).at;
  }
  template <class T>
  bool has(std::uint32_t id) const {
    return std::get<Index<T>>(m_indexes).at.contains(id);
  }

private:
  template <class T>
  struct Index {
    std::unordered_map<std::uint32_t, std::size_t> at;
  };
  template <class Tuple>
  struct IndexesOf;
  template <class... C>
  struct IndexesOf<std::tuple<C...>> {
    using type = std::tuple<Index<CollectionElement<C>>...>;
  };
  typename IndexesOf<std::remove_const_t<decltype(kDocumentCollections)>>::type m_indexes;
};

// Rules between collections, checked once every collection is read and its ids are known
// unique. Throw JsonError at places like "fills[0].container". Elements without
// references have none to check.
template <class T>
void check_references(const DocumentIds&, std::string_view, const std::vector<T>&) {}
void check_references(const DocumentIds& ids, std::string_view list, const std::vector<ContainerFill>& fills);
void check_references(const DocumentIds& ids, std::string_view list, const std::vector<Trajectory>& trajectories);
void check_references(const DocumentIds& ids, std::string_view list, const std::vector<RandomMotion>& motions);
void check_references(const DocumentIds& ids, std::string_view list, const std::vector<StoryEvent>& events);

// A string the element holds that is not valid UTF-8 (JSON cannot hold it): its member's
// name, or empty. Checked by save_document before writing.
template <class T>
std::string_view non_utf8_member(const T&) {
  return {};
}
std::string_view non_utf8_member(const Shape& s);
std::string_view non_utf8_member(const StoryEvent& e);

}  // namespace bs::scene
