#pragma once
// The document: what the person made. It holds user input (strokes, regions, exemplars,
// taps, parameters); derived geometry is rebuilt from it.
//
// Element collections are listed once, in kDocumentCollections: the scene file, edit.clear,
// loading and revision tracking all visit the document through it (for_each_collection,
// for_each_id_counter), so a new element kind is one member (and its id counter) and one
// line there, plus its own file form in io/scene_items*.cpp.
//
// Revisions. Derived data is cached by (id, revision), so revisions must change whenever
// an element's input does, and never be reused for other content. Nobody bumps them by
// hand: after a change, stamp_revisions() compares the document with its state before
// the change and gives every element that was added or differs (revision aside) a fresh
// number from a counter that only grows, and the document a fresh `revision` if anything
// at all changed (ink included, which has no ids). Undo restores a whole earlier document,
// revisions and all: those revisions still name exactly the content they were stamped on.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "model/container_fill.hpp"
#include "model/fibre_field.hpp"
#include "model/shape.hpp"
#include "model/story.hpp"
#include "sketch/stroke.hpp"

namespace bs {

struct Document {
  std::vector<Stroke> ink;             // finished ink strokes, in drawing order
  std::vector<Shape> shapes;           // painted and imported shapes, in creation order
  std::vector<FibreField> fibres;      // texture-tool exemplars, in creation order
  std::vector<ContainerFill> fills;    // container fillings, in creation order
  std::vector<Trajectory> trajectories;  // arrows (paper 5.1), in creation order
  std::vector<RandomMotion> motions;     // random motion of elements, in creation order
  std::vector<StoryEvent> events;        // timeline events (paper 5.3), in creation order
  std::uint32_t next_shape_id = 1;
  std::uint32_t next_fibre_id = 1;
  std::uint32_t next_fill_id = 1;
  std::uint32_t next_trajectory_id = 1;
  std::uint32_t next_motion_id = 1;
  std::uint32_t next_event_id = 1;
  std::uint64_t revision = 0;          // changes with every change of any element

  bool empty() const;  // no element in any collection
  void clear();        // every collection emptied (ids keep counting, revision untouched)
  bool operator==(const Document&) const = default;  // every member, revisions included
};

// One element collection: its name in the scene file and its member; for elements with
// ids, the counter that hands out the next id and that counter's name in the file.
template <class Member, class Counter>
struct DocumentCollection {
  std::string_view name;
  Member member;
  std::string_view counter_name;  // empty: no ids (ink)
  Counter counter;                // std::uint32_t Document::*, or nullptr (no ids)
};
template <class Member>
constexpr auto document_collection(std::string_view name, Member member) {
  return DocumentCollection<Member, std::nullptr_t>{name, member, {}, nullptr};
}
template <class Member>
constexpr auto document_collection(std::string_view name, Member member, std::string_view counter_name,
                                   std::uint32_t Document::*counter) {
  return DocumentCollection<Member, std::uint32_t Document::*>{name, member, counter_name, counter};
}
template <class C>
inline constexpr bool kHasIdCounter = !std::is_null_pointer_v<decltype(C::counter)>;

// The element collections, listed once, in file order.
inline constexpr auto kDocumentCollections = std::make_tuple(
    document_collection("ink", &Document::ink),
    document_collection("shapes", &Document::shapes, "next_shape_id", &Document::next_shape_id),
    document_collection("fibres", &Document::fibres, "next_fibre_id", &Document::next_fibre_id),
    document_collection("fills", &Document::fills, "next_fill_id", &Document::next_fill_id),
    document_collection("trajectories", &Document::trajectories, "next_trajectory_id", &Document::next_trajectory_id),
    document_collection("motions", &Document::motions, "next_motion_id", &Document::next_motion_id),
    document_collection("events", &Document::events, "next_event_id", &Document::next_event_id));

// The element type of collection entry C (Stroke, Shape, ...).
template <class C>
using CollectionElement = typename std::remove_cvref_t<decltype(std::declval<Document&>().*(C::member))>::value_type;

// visit(name, collection) for every element collection of `doc`, in file order.
template <class Doc, class Visit>
  requires std::is_same_v<std::remove_const_t<Doc>, Document>
void for_each_collection(Doc& doc, Visit&& visit) {
  std::apply([&](const auto&... c) { (visit(c.name, doc.*(c.member)), ...); }, kDocumentCollections);
}
// visit(name, collection of a, same collection of b) for every element collection.
template <class Visit>
void for_each_collection_pair(Document& a, const Document& b, Visit&& visit) {
  std::apply([&](const auto&... c) { (visit(c.name, a.*(c.member), b.*(c.member)), ...); }, kDocumentCollections);
}
// visit(counter name, counter) for the id counter of every collection whose elements have ids.
template <class Doc, class Visit>
  requires std::is_same_v<std::remove_const_t<Doc>, Document>
void for_each_id_counter(Doc& doc, Visit&& visit) {
  std::apply(
      [&](const auto&... c) {
        const auto one = [&](const auto& entry) {
          if constexpr (kHasIdCounter<std::remove_cvref_t<decltype(entry)>>) visit(entry.counter_name, doc.*(entry.counter));
        };
        (one(c), ...);
      },
      kDocumentCollections);
}

// Elements with an id and a revision (shapes, fibre fields, fills); ink strokes have neither.
template <class T>
concept RevisedElement = requires(T t) {
  { t.id };
  { t.revision };
};

// See above. `counter` is the last revision handed out; returns whether anything changed.
bool stamp_revisions(Document& after, const Document& before, std::uint64_t& counter);
// Gives every element and the document a fresh revision (a document that comes from
// elsewhere - a file - whose revisions belong to another editing history).
void restamp_all(Document& doc, std::uint64_t& counter);
// The largest revision in the document (elements and the document itself).
std::uint64_t max_revision(const Document& doc);

}  // namespace bs
