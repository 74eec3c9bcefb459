#pragma once
// The document: what the person made. It holds user input (strokes, regions, exemplars,
// taps, parameters); derived geometry is rebuilt from it.
//
// Element collections are listed once, in for_each_collection: the scene file, edit.clear,
// loading and revision tracking all visit the document through it, so a new element kind
// is one member and one line there (plus its own file form in io/scene_file.cpp).
//
// Revisions. Derived data is cached by (id, revision), so revisions must change whenever
// an element's input does, and never be reused for other content. Nobody bumps them by
// hand: after a change, stamp_revisions() compares the document with its state before
// the change and gives every element that was added or differs (revision aside) a fresh
// number from a counter that only grows, and the document a fresh `revision` if anything
// at all changed (ink included, which has no ids). Undo restores a whole earlier document,
// revisions and all: those revisions still name exactly the content they were stamped on.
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
};

// The element collections, listed once: (name in the scene file, member), in file order.
inline constexpr auto kDocumentCollections =
    std::make_tuple(std::pair{std::string_view("ink"), &Document::ink},
                    std::pair{std::string_view("shapes"), &Document::shapes},
                    std::pair{std::string_view("fibres"), &Document::fibres},
                    std::pair{std::string_view("fills"), &Document::fills},
                    std::pair{std::string_view("trajectories"), &Document::trajectories},
                    std::pair{std::string_view("motions"), &Document::motions},
                    std::pair{std::string_view("events"), &Document::events});

// visit(name, collection) for every element collection of `doc`, in file order.
template <class Doc, class Visit>
  requires std::is_same_v<std::remove_const_t<Doc>, Document>
void for_each_collection(Doc& doc, Visit&& visit) {
  std::apply([&](const auto&... c) { (visit(c.first, doc.*(c.second)), ...); }, kDocumentCollections);
}
// visit(name, collection of a, same collection of b) for every element collection.
template <class Visit>
void for_each_collection_pair(Document& a, const Document& b, Visit&& visit) {
  std::apply([&](const auto&... c) { (visit(c.first, a.*(c.second), b.*(c.second)), ...); }, kDocumentCollections);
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
