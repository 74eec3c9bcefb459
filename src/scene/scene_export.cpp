#include "scene/scene_export.hpp"

#include "scene/gltf_export.hpp"

namespace bs {

std::expected<void, std::string> export_scene_glb(const std::filesystem::path& path, const Document& doc,
                                                  const std::function<const TriMesh*(std::uint32_t)>& mesh_of) {
  if (const auto dir = path.parent_path(); !dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return std::unexpected("cannot create the folder " + dir.string() + ": " + ec.message());
  }
  ExportScene scene;
  scene.unit_to_metres = kSceneUnitToMetres;
  for (const auto& shape : doc.shapes) {
    const TriMesh* mesh = mesh_of(shape.id);
    if (!mesh || mesh->empty()) continue;
    ExportMesh m;
    m.name = std::string(category_info(shape.category).name) + " " + std::to_string(shape.id);
    m.mesh = mesh;
    m.color = shape.color;
    // Transparent membranes are seen from inside too (cells in a vessel).
    m.double_sided = shape.color.a < 1.0f;
    scene.meshes.push_back(std::move(m));
  }
  return export_glb(path, scene);
}

}  // namespace bs
