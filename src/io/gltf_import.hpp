#pragma once
// glTF 2.0 import (.glb and .gltf) of triangle geometry, hardened against hostile files.
//
// Output (ImportedAsset): one ImportedMesh per placed triangle primitive (a node of the
// chosen scene that has a mesh, times each of that mesh's triangle primitives), with the
// node's world transform applied: positions in METRES (glTF's unit) as n x vec3, unit
// normals n x vec3 (the file's NORMAL transformed by the inverse transpose, or empty when
// the file has none), indices 3 x t, counter-clockwise seen from outside (triangles are
// flipped under a mirroring transform so that they stay so). TRIANGLE_STRIP and
// TRIANGLE_FAN are converted to triangles (degenerate strip joins dropped); POINTS and
// LINES primitives are skipped with a warning. Also the material's base colour
// (baseColorFactor, linear RGBA; white without a material), alphaMode and doubleSided.
// scene_unit_to_metres is the scene unit a Bio-Sketch export recorded in
// asset.extras.biosketch (so positions / scene_unit_to_metres are scene units again), or
// nullopt for other files.
//
// Scene: the file's "scene", else scenes[0], else every node that has no parent.
//
// What is refused, always with the file, the place ("GLB header", "buffers[0]",
// "accessors[3]", "meshes[1].primitives[0]", "nodes[4]", ...) and the reason:
//   - files over limits.max_file_bytes; a GLB whose header, chunk lengths or chunk types
//     do not fit the file; JSON nested deeper than limits.max_json_depth;
//   - every URI that is not embedded base64 data (data:application/octet-stream or
//     data:application/gltf-buffer): external files are never opened at all, so "..",
//     absolute paths and http(s) cannot reach anything; images are never loaded
//     (textures are not used; image, texture and sampler entries are ignored);
//   - a buffer byteLength that differs from its data, a bufferView outside its buffer,
//     an accessor whose offset + (count - 1) * stride + element size passes its view,
//     strides that are not valid, index references (bufferView, accessor, mesh, material,
//     node, scene) out of range or not integers, component types or accessor types that
//     do not fit the attribute (POSITION/NORMAL float VEC3; indices unsigned scalars),
//     sparse accessors and accessors without a bufferView where they are used, any
//     extensionsRequired (none are supported);
//   - an index value at or past the vertex count, a triangle count that is not whole;
//   - counts over the limits: max_vertices and max_triangles over ALL output meshes
//     (instancing multiplies), max_nodes; node hierarchies deeper than max_node_depth,
//     nodes with several parents, cycles;
//   - NaN or infinite positions, transforms, or positions that overflow once transformed.
// Ignored, with a warning: images, textures, samplers, animations, skins, cameras; morph
// targets and attributes other than POSITION and NORMAL are dropped silently.
// Everything is checked by this code before any offset or pointer is used; tinygltf only
// ever sees a JSON document reduced to the validated subset and a GLB container that has
// already been checked (tinygltf 2.7 is not safe on hostile input by itself: its GLB
// chunk check can read 8 bytes past the end and its image path indexes buffers unchecked).
#include <cstddef>
#include <cstdint>
#include <expected>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "mesh/tri_mesh.hpp"

namespace bs {

struct ImportLimits {
  std::uint64_t max_file_bytes = 256ull << 20;  // 256 MiB
  std::size_t max_vertices = 5'000'000;         // over all output meshes
  std::size_t max_triangles = 10'000'000;       // over all output meshes
  std::size_t max_nodes = 100'000;
  std::size_t max_node_depth = 64;
  std::size_t max_json_depth = 64;
};

struct ImportedMesh {
  std::string name;  // "<node name>/<mesh name>" (either may be empty)
  TriMesh mesh;      // world space, metres
  glm::vec4 base_color{1.0f};
  bool blend = false;  // alphaMode BLEND
  bool double_sided = false;
};

struct ImportedAsset {
  std::vector<ImportedMesh> meshes;
  std::optional<double> scene_unit_to_metres;
  std::string generator;
  std::vector<std::string> warnings;  // what was skipped (lines, points, images, ...)
};

struct ImportError {
  std::string file;
  std::string place;   // where in the file, e.g. "accessors[3]"; "file" for the whole file
  std::string reason;
  std::string message() const { return file + ": " + place + ": " + reason; }
};

std::expected<ImportedAsset, ImportError> import_gltf(const std::filesystem::path& path,
                                                      const ImportLimits& limits = {});

}  // namespace bs
