#pragma once
// The document as binary glTF: every shape's current mesh with a material in its colour
// (opacity < 1 gives alpha blending), named "<category> <id>". Positions in metres (the
// scene unit is one micrometre; see scene/gltf_export.hpp for the file's unit record).
// Shapes whose mesh is still being computed are exported as they are now; call
// Editor::wait_for_geometry() first to get them all (Editor::export_gltf does).
#include <expected>
#include <filesystem>
#include <functional>
#include <string>

#include "scene/document.hpp"

namespace bs {

struct TriMesh;

inline constexpr double kSceneUnitToMetres = 1e-6;

// `mesh_of(id)`: the shape's current mesh, or null when it has none yet.
std::expected<void, std::string> export_scene_glb(const std::filesystem::path& path, const Document& doc,
                                                  const std::function<const TriMesh*(std::uint32_t)>& mesh_of);

}  // namespace bs
