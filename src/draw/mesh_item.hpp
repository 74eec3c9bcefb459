#pragma once
// A triangle mesh to draw in 3D, with its material, its placement and more placements of
// the same mesh (instances). What a shape, a clone of a container filling, an imported
// glTF mesh or anything else made of triangles is, as far as the renderer knows.
//
// Identity: `id` names the GPU copy of the mesh (unique within a frame's mesh items; a
// repeated id is drawn once, the first entry); it is uploaded again only when
// `mesh_revision` changes, and freed the first frame its id is not listed. So a caller
// moves, recolours or re-instances an item without any upload, and must bump the revision
// whenever *mesh changes.
//
// Units: mesh positions in object units, CCW outward triangles; `model` and every instance
// take object units to world units (um). Colours are linear RGB.
//
// Motion: `moving` says the item's placement (model, instances) or material will change
// from frame to frame (an animation, a dragged clone). The renderer keeps moving items out
// of its cached background and draws them over it every frame, so motion costs the movers
// only (render/renderer.hpp says what that simplifies). Everything not moving should say
// so: a change to a still item re-draws the whole cached 3D picture once.
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "mesh/tri_mesh.hpp"

namespace bs::draw {

// How a mesh looks (the illustration material of shaders/shape.frag: shading, mottling,
// pen-and-ink contour). A later per-material effect is one more member here; the renderer
// keys its cached picture on every member (render/renderer.cpp checks the size, so a new
// member cannot be forgotten there).
struct Material {
  glm::vec4 color{0.8f, 0.8f, 0.8f, 0.6f};  // linear RGB + opacity (>= 0.999: opaque)
  bool highlighted = false;                 // selected / under the pen: thicker contour, lifted colour
  // A see-through window: world centre (xyz) and radius (w); the surface is fully
  // transparent within 0.8 w and fades out up to w. w <= 0 or non-finite: none.
  glm::vec4 window{0.0f};
};

struct MeshItem {
  std::uint32_t id = 0;
  std::uint64_t mesh_revision = 0;  // bump whenever *mesh changes
  const TriMesh* mesh = nullptr;    // null or empty: not drawn (its GPU copy is freed)
  Material material;
  glm::mat4 model{1.0f};  // object units to world
  // More placements of the same mesh and material (the clones of a container filling):
  // each is drawn, culled and depth-sorted like the item itself; the mesh is uploaded once.
  std::span<const glm::mat4> instances{};
  bool moving = false;  // see "Motion" above
};

}  // namespace bs::draw
