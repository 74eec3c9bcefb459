#pragma once
// A set of points drawn as flat discs facing the camera, each of its own colour and size
// (render/point_pass.hpp): membrane-cell kernels, particles, markers. A disc is its colour
// exactly (no shading, no outline), antialiased at its rim; it is depth tested against
// opaque meshes, seen (tinted) through a transparent mesh in front of it and drawn over one
// behind it (as ribbons are, render/renderer.hpp), and hides nothing through the depth
// buffer (it writes no depth).
//
// Coordinates: positions in the set's own coordinates, taken to world by `to_world`
// (affine); `size` is the disc's diameter in world units (um), so points shrink with
// distance. A disc thinner than one pixel keeps a one-pixel width and loses opacity in
// proportion instead (it never flickers out between pixel centres).
//
// Identity as draw::MeshItem: `id` (unique among the frame's point sets) names the GPU
// copy, uploaded again only when `revision` changes; `to_world` changes without upload.
// `moving`: as MeshItem::moving. Bad input: a point with a non-finite position, colour or
// size, or a size <= 0, is skipped; a set with a non-finite or singular `to_world` is not
// drawn.
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace bs::draw {

struct Point {
  glm::vec3 position{0.0f};
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};  // linear RGB + opacity
  float size = 1.0f;                        // diameter, world units
};

struct PointSet {
  std::uint32_t id = 0;
  std::uint64_t revision = 0;
  std::span<const Point> points{};  // drawn in this order; empty: not drawn
  glm::mat4 to_world{1.0f};
  bool moving = false;
};

}  // namespace bs::draw
