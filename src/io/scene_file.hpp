#pragma once
// The scene file: the document (model/document.hpp) saved as JSON and read back. Only user
// input is written - every collection of kDocumentCollections (ink, painted regions,
// imported asset paths, fibre exemplars, container fills, and the story: trajectories,
// random motions, events with their recorded states) and the id counters; meshes,
// synthesized strokes and clones are derived and rebuilt after loading. Each element
// type's file form is in io/scene_items.hpp. The format, its limits and its error
// messages are documented in docs/scene-format.md.
//
// Guarantees:
// - load_document(save_document(doc)) == doc member by member: floats are written in
//   their shortest exact spelling (core/number_text.hpp), so they read back bit for bit.
// - save is atomic (core/atomic_file.hpp): the target holds the old file or the whole
//   new one. A document that would not load back is not saved (the check runs
//   the loader on the text before writing), so a saved scene always opens.
// - load is strict and never trusts sizes: the first problem is reported as
//   "file: place: reason" (place like shapes[2].parts[0].region.stamps[17].radius; the
//   values are checked through core/json_reader.hpp's cursor), and
//   a hostile file is refused by the caps below while it is read, before its arrays are
//   held in memory (the reader streams, io/scene_stream.hpp; only one small item is ever a
//   JSON tree). The document is only returned once the whole file has passed, so a
//   refused file changes nothing.
// - files of every version from kSceneFormatOldestVersion load: a collection a version did
//   not have yet (the story, before version 2) loads empty.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

#include "model/document.hpp"

namespace bs {

inline constexpr std::string_view kSceneFormatName = "bio-sketch-scene";
inline constexpr int kSceneFormatVersion = 2;        // written; 2 added the story
inline constexpr int kSceneFormatOldestVersion = 1;  // the oldest still read
// Refused before reading (a 256 MiB scene is ~4 million brush stamps: far past any sketch).
inline constexpr std::uintmax_t kMaxSceneFileBytes = std::uintmax_t(256) << 20;
// Elements of the file's arrays at any depth, all together: strokes and their samples,
// shapes, parts and stamps, fibre fields, exemplar strokes and points, fills and their
// elements, trajectories and their samples, motions, events and their recorded states.
inline constexpr std::size_t kMaxSceneItems = 5'000'000;
// JSON values inside one item outside its streamed arrays (a stamp has 4, a shape ~20);
// more means the file is not a scene, and refusing keeps one item's tree small.
inline constexpr std::size_t kMaxSceneValuesPerItem = 1024;
// Longest asset path accepted (PATH_MAX on Linux).
inline constexpr std::size_t kMaxSceneAssetPathBytes = 4096;
// The latest story step a scene may hold (event steps, trajectory starts): 2^53 steps,
// millions of years at 60 Hz - past any story, exact as a double, and a start plus an
// event's step never overflows. (The timeline seeks up to 24 h, but a story left
// playing goes on past that, and what is recorded there must still save.)
inline constexpr std::int64_t kMaxSceneStoryStep = std::int64_t(1) << 53;
// The longest trajectory, in seconds of drawing time (about 32 years: no stroke lasts
// that long, and its duration in steps stays far inside an int64).
inline constexpr double kMaxSceneTrajectorySeconds = 1e9;
// Longest event label accepted.
inline constexpr std::size_t kMaxSceneLabelBytes = 4096;
// |length - 1| and |x_axis . y_axis| allowed for a plane's axes.
inline constexpr float kScenePlaneAxisTolerance = 1e-3f;
// |length - 1| allowed for a rotation quaternion (refused beyond, never renormalised:
// that would change the bits the file holds).
inline constexpr float kSceneRotationTolerance = 1e-3f;

std::expected<void, std::string> save_document(const std::filesystem::path& path, const Document& doc);
std::expected<Document, std::string> load_document(const std::filesystem::path& path);

// The text forms behind the two, for callers that already hold the text (tests, undo
// snapshots). Messages start with `file_label` ("scene" when empty).
std::string serialize_document(const Document& doc);
std::expected<Document, std::string> parse_document(std::string_view text, std::string_view file_label);

}  // namespace bs
