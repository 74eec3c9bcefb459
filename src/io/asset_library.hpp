#pragma once
// Meshes imported from glTF/GLB files (content assets such as a bacterium, or a person's
// own file) for shapes that are not painted. Each file is read once through the hardened
// importer (io/gltf_import.hpp), its meshes merged into one, converted from metres to
// scene units and centred on its bounding box; shapes then place that mesh by an offset.
#include <expected>
#include <filesystem>
#include <map>
#include <string>

#include "mesh/tri_mesh.hpp"

namespace bs {

class AssetLibrary {
public:
  // A path as given, or a name under content/assets/ ("bacterium.glb"). Never refers
  // outside those two places by itself; the importer refuses external URIs inside files.
  static std::filesystem::path resolve(const std::string& name_or_path);

  // The centred mesh of the file, or why it was refused ("file: place: reason").
  std::expected<const TriMesh*, std::string> get(const std::filesystem::path& path);

private:
  std::map<std::string, TriMesh> m_meshes;
};

// `mesh` moved by `offset` (positions only; normals are unchanged by a translation).
TriMesh translated(const TriMesh& mesh, glm::vec3 offset);

}  // namespace bs
