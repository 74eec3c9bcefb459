#include "io/asset_library.hpp"

#include <glm/common.hpp>

#include "core/log.hpp"
#include "core/paths.hpp"
#include "io/gltf_import.hpp"
#include "io/scene_export.hpp"

namespace bs {

std::filesystem::path AssetLibrary::resolve(const std::string& name) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(name, ec)) return name;
  return content_path("assets") / name;
}

std::expected<const TriMesh*, std::string> AssetLibrary::get(const std::filesystem::path& path) {
  const std::string key = path.lexically_normal().string();
  if (auto it = m_meshes.find(key); it != m_meshes.end()) return &it->second;
  auto asset = import_gltf(path);
  if (!asset) return std::unexpected(asset.error().message());
  TriMesh merged;
  for (const auto& m : asset->meshes) {
    const auto base = std::uint32_t(merged.positions.size());
    for (const auto& p : m.mesh.positions) merged.positions.push_back(p / float(kSceneUnitToMetres));
    if (m.mesh.normals.size() == m.mesh.positions.size())
      merged.normals.insert(merged.normals.end(), m.mesh.normals.begin(), m.mesh.normals.end());
    else
      merged.normals.resize(merged.positions.size(), glm::vec3(0, 0, 1));
    for (auto i : m.mesh.indices) merged.indices.push_back(base + i);
  }
  if (merged.empty()) return std::unexpected(path.filename().string() + ": the file has no triangle mesh");
  glm::vec3 lo(merged.positions[0]), hi(merged.positions[0]);
  for (const auto& p : merged.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre = 0.5f * (lo + hi);
  for (auto& p : merged.positions) p -= centre;
  return &(m_meshes[key] = std::move(merged));
}

void ImportedMeshes::sync(const std::vector<Shape>& shapes, AssetLibrary& assets) {
  std::map<std::uint32_t, Entry> next;
  for (const auto& shape : shapes) {
    if (shape.asset.empty()) continue;
    if (auto it = m_entries.find(shape.id); it != m_entries.end() && it->second.shape_revision == shape.revision) {
      next[shape.id] = std::move(it->second);
      continue;
    }
    // Files were checked when imported; one that has since gone bad leaves the shape empty.
    auto mesh = assets.get(shape.asset);
    if (!mesh) {
      log::error("imported shape " + std::to_string(shape.id) + ": " + mesh.error());
      continue;
    }
    next[shape.id] = Entry{shape.revision, m_next_revision++, translated(**mesh, shape.asset_offset)};
  }
  m_entries = std::move(next);
}

const TriMesh* ImportedMeshes::mesh(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? nullptr : &it->second.mesh;
}

std::uint64_t ImportedMeshes::mesh_revision(std::uint32_t id) const {
  auto it = m_entries.find(id);
  return it == m_entries.end() ? 0 : it->second.mesh_revision;
}

TriMesh translated(const TriMesh& mesh, glm::vec3 offset) {
  TriMesh out = mesh;
  for (auto& p : out.positions) p += offset;
  return out;
}

}  // namespace bs
