#pragma once
// The document as binary glTF: every shape's current mesh with a material in its colour
// (opacity < 1 gives alpha blending), named "<category> <id>"; the clones of container
// fillings as nodes instancing their source shape's mesh ("clone <fill>.<n> of <id>");
// each fibre field as line sets, one per stroke colour ("fibres <id> <colour index>"),
// and its dots (strokes of one point) as point sets ("fibres <id> dots <colour index>"),
// its strokes as polylines in world space - the base volume [0, h) of a synthesized field
// (the layer copies drawn in depth are a rendering effect, not geometry), or the exemplar
// strokes of one still being sketched. Positions in metres (the scene unit is one
// micrometre; see io/gltf_export.hpp for the file's unit record). Shapes whose mesh is
// still being computed are exported as they are now; call Editor::wait_for_geometry()
// first to get them all (Editor::export_gltf does).
//
// The story (io/story_animation.hpp for the length, the sampling and the key tolerance)
// becomes one glTF animation named "story", LINEAR, times in seconds: an element that is
// not at rest all story long (a shape or one clone; each clone is its own node) is placed
// by two nodes, "<name>" at rest_centre + offset with the state's rotation and scale
// (the animated one: a channel per part that changes) and its child "<name> mesh" at
// -rest_centre holding the mesh (a clone's child also carries the clone's placement), so
// that the mesh gets exactly element_motion(state, rest_centre) and a viewer turns it
// about its rest centre between keys. A hidden element has scale 0. Opacity is not
// exported. Elements at rest throughout keep one node as before; a story where nothing
// moves exports no animation. The same document and geometry give the same bytes.
#include <expected>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "anim/simulation.hpp"
#include "model/document.hpp"

namespace bs {

struct TriMesh;
struct FibreGeometry;
struct FillGeometry;

inline constexpr double kSceneUnitToMetres = 1e-6;

struct SceneGeometry {
  std::function<const TriMesh*(std::uint32_t)> mesh_of;  // the shape's current mesh, or null
  std::span<const FibreGeometry> fibres;
  std::span<const FillGeometry> fills;
  // The story's elements as the player has them (Editor::story_elements(): sorted by ref);
  // empty: no animation.
  std::span<const anim::SimElement> story;
};

std::expected<void, std::string> export_scene_glb(const std::filesystem::path& path, const Document& doc,
                                                  const SceneGeometry& geometry);

}  // namespace bs
