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
#include <expected>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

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
};

std::expected<void, std::string> export_scene_glb(const std::filesystem::path& path, const Document& doc,
                                                  const SceneGeometry& geometry);

}  // namespace bs
