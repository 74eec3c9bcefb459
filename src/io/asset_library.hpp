#pragma once
// Meshes imported from glTF/GLB files (content assets such as a bacterium, or a person's
// own file) for shapes that are not painted. Each file is read once through the hardened
// importer (io/gltf_import.hpp), its meshes merged into one, converted from metres to
// scene units and centred on its bounding box; shapes then place that mesh by an offset.
#include <expected>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mesh/tri_mesh.hpp"
#include "model/shape.hpp"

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

// The meshes of the document's imported shapes (Shape::asset), placed at their offsets:
// derived from the shapes like the painted ones' meshes, kept by (id, revision). Revisions
// count from 2^48 so that they never meet the GeometryService's mesh revisions (both feed
// one renderer cache keyed by shape id and mesh revision).
class ImportedMeshes {
public:
  // Brings the meshes up to date with `shapes`; a file that has gone bad since it was
  // imported leaves its shape without a mesh (logged).
  void sync(const std::vector<Shape>& shapes, AssetLibrary& assets);
  const TriMesh* mesh(std::uint32_t id) const;
  std::uint64_t mesh_revision(std::uint32_t id) const;  // 0: none

private:
  struct Entry {
    std::uint64_t shape_revision = 0;
    std::uint64_t mesh_revision = 0;
    TriMesh mesh;
  };
  std::map<std::uint32_t, Entry> m_entries;
  std::uint64_t m_next_revision = 1ull << 48;
};

// `mesh` moved by `offset` (positions only; normals are unchanged by a translation).
TriMesh translated(const TriMesh& mesh, glm::vec3 offset);

}  // namespace bs
