#pragma once
// A set of 3D ribbons: polylines with a colour and a width each, drawn as view-facing
// ribbons with round ends (render/fibre_pass.hpp: the inner colour, a dark outline across
// the ribbon, per-ribbon fading with distance). What a fibre field and a tool's 3D guide
// are (later: arrows, flow lines).
//
// Coordinates: strokes in the set's own coordinates (u, v, depth), taken to world by
// `to_world` (affine). A set can repeat in depth: with `wrap`, `layers` copies of the
// volume every `depth` units starting at the camera (an endless field to fly through,
// synth/depth_lift.hpp); without, the strokes once, as given, unfaded (a flat exemplar or
// a guide). A stroke of one distinct point is a disc of its width.
//
// Identity as draw::MeshItem: `id` (unique among the frame's ribbon sets) names the GPU
// copy, uploaded again only when `revision` changes (bump it whenever the strokes do);
// `to_world`, depth, layers and wrap change without upload. `moving`: as MeshItem::moving.
#include <cstdint>
#include <span>

#include <glm/mat4x4.hpp>

#include "synth/exemplar.hpp"

namespace bs::draw {

struct RibbonSet {
  std::uint32_t id = 0;
  std::uint64_t revision = 0;
  std::span<const synth::Stroke3D> strokes{};  // empty: not drawn (its GPU copy is freed)
  glm::mat4 to_world{1.0f};
  float depth = 1.0f;  // h: the depth period (wrap only)
  int layers = 4;      // visible copies in depth (wrap only)
  bool wrap = true;
  bool moving = false;
};

}  // namespace bs::draw
