#pragma once
// glTF 2.0 binary (.glb) export of a finished scene, for viewers and other tools.
//
// Input (ExportScene), all coordinates in SCENE UNITS:
//   meshes[i]  triangle meshes: TriMesh positions (n x vec3), normals (n x vec3 or empty),
//              indices (3 x t, counter-clockwise seen from outside), a linear RGBA colour,
//              double_sided. Colour alpha < 1 gives alphaMode BLEND, otherwise OPAQUE.
//   lines[i]   line sets: positions (n x vec3), indices (2 x s, one pair per segment),
//              colour -> one primitive of mode LINES.
//   points[i]  point sets: positions (n x vec3), colour -> one primitive of mode POINTS.
//   nodes[i]   instances: a geometry reference (kind + index into meshes/lines/points, or
//              kind none for a node that only carries a placement for its children) and
//              a TRS placement, relative to its parent (an earlier node, or -1: a root of
//              the scene); several nodes may reference one geometry (clones of a cell
//              are nodes pointing at one glTF mesh). When `nodes` is empty, every geometry
//              gets one root node with the identity placement.
//   animations[i]  node animations: per channel a node, the property it drives
//              (translation in scene units, rotation, scale), key times in seconds and
//              one value per key; every channel is written with LINEAR interpolation
//              (rotations: spherical, as glTF defines it), one sampler per channel, key
//              times shared between channels that have the same ones.
//   unit_to_metres  the length of one scene unit in metres (1 unit = 1 micrometre -> 1e-6).
//
// Output: glTF requires metres, so every position and node translation is written
// multiplied by unit_to_metres (scales and rotations are unit-free). The scene unit is
// recorded in asset.extras.biosketch = {"scene_unit_to_metres": <unit_to_metres>,
// "positions": "metres"} so an importer can map the file back to scene units.
// asset.generator is "Bio-Sketch <version>".
//
// The file gets: per geometry one glTF mesh with POSITION (float VEC3, with the min/max the
// spec requires), NORMAL for triangles (float VEC3, unit length: given normals are
// normalised, missing or zero ones are recomputed from area-weighted face normals, a
// vertex touching only degenerate faces gets +Z), indices as UNSIGNED_SHORT when the
// vertex count allows (< 65535, so the primitive-restart value never appears), otherwise
// UNSIGNED_INT; one buffer (the GLB BIN chunk), one bufferView per attribute with its
// target, every view starting on a 4-byte boundary; one PBR material per distinct
// (colour, double_sided) pair: baseColorFactor, metallic 0, roughness 1.
//
// Animation data (key times, values) lives in buffer views with no target, times as float
// SCALAR accessors with their min/max, values as float VEC3 (translation in metres, scale)
// or VEC4 (rotation as x, y, z, w, normalised).
//
// Geometry with nothing to draw (no triangles / segments / points) is left out together
// with the nodes that reference it, their descendants and the animation channels that
// drive any of them (an animation left with no channel is left out too), so that the
// file stays valid; everything else that is wrong is refused with a message naming the
// element: non-finite positions (the mesh and the vertex index), indices past the vertex
// count, an index count that is not a multiple of 3 (triangles) or 2 (lines), a node
// referencing missing geometry or a parent that is not an earlier node, a non-finite node
// placement or colour, a unit that is not a finite positive number; a channel with no
// keys, key times that are negative, not finite or not strictly increasing, a value count
// that differs from the key count, a non-finite value or a zero quaternion, a missing
// node, or a node and property that another channel of the same animation drives.
//
// The write is atomic (core/atomic_file.hpp): the target holds the old file or the whole
// new one, never half a file.
#include <cstddef>
#include <expected>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "mesh/tri_mesh.hpp"

namespace bs {

struct ExportMesh {
  std::string name;
  const TriMesh* mesh = nullptr;  // not owned; must outlive the export_glb call
  glm::vec4 color{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA, each in [0, 1]
  bool double_sided = false;
};

struct ExportLines {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // 2 per segment
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

struct ExportPoints {
  std::string name;
  std::vector<glm::vec3> positions;
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

enum class ExportGeometry { mesh, lines, points, none };

struct ExportNode {
  std::string name;
  ExportGeometry kind = ExportGeometry::mesh;
  std::size_t index = 0;  // into ExportScene::meshes, lines or points, by kind (not for none)
  glm::vec3 translation{0.0f};                       // scene units
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};        // w, x, y, z; normalised on export
  glm::vec3 scale{1.0f};
  int parent = -1;  // an earlier node of ExportScene::nodes, or -1: a root of the scene
};

enum class ExportPath { translation, rotation, scale };

struct ExportChannel {
  std::size_t node = 0;  // into ExportScene::nodes
  ExportPath path = ExportPath::translation;
  std::vector<float> times;       // seconds, >= 0, strictly increasing
  std::vector<glm::vec3> vectors;  // translation (scene units) or scale: one per key
  std::vector<glm::quat> rotations;  // rotation: one per key; normalised on export
};

struct ExportAnimation {
  std::string name;
  std::vector<ExportChannel> channels;
};

struct ExportScene {
  std::vector<ExportMesh> meshes;
  std::vector<ExportLines> lines;
  std::vector<ExportPoints> points;
  std::vector<ExportNode> nodes;  // empty: one identity node per geometry
  std::vector<ExportAnimation> animations;
  double unit_to_metres = 1e-6;   // 1 scene unit = 1 micrometre
};

// Writes `scene` as a .glb file at `path` (atomically). The error names the element at
// fault, e.g. "mesh 'vessel' (meshes[2]): vertex 17 has a non-finite position".
std::expected<void, std::string> export_glb(const std::filesystem::path& path,
                                            const ExportScene& scene);

}  // namespace bs
