#pragma once
// Fields of fibres in the document (paper 4.1): what the person sketched with the texture
// tool, kept as user input. The 2D synthesis and the 3D lift are derived from it
// (derive/fibre_service.hpp) and never saved; the exemplar strokes are the source of truth.
//
// Coordinates. The exemplar is drawn in a plane facing the viewer (PlaneFrame, world units
// = micrometres): a point (u, v) of the exemplar is plane.to_world({u, v}). The field's
// depth axis points away from that viewer (-plane.normal()): a lifted stroke point
// (u, v, z) lies at plane.to_world({u, v}) + z * depth_axis(). The exemplar frame
// (Exemplar::frame_min/max, in u, v) is the square the tool shows while sketching.
#include <cstdint>

#include <glm/mat4x4.hpp>

#include "model/shape.hpp"
#include "synth/exemplar.hpp"

namespace bs {

struct FibreField {
  std::uint32_t id = 0;
  PlaneFrame plane;
  synth::Exemplar exemplar;
  float k = 4.0f;            // synthesis domain = k x the frame in each direction
  float depth = 0.0f;        // h of the lifted volume; <= 0: the frame's larger side
  std::uint64_t seed = 1;
  // The person asked for the field (texture.synthesize): it is shown synthesized and lifted.
  // Before that only the exemplar strokes are shown, flat in their frame.
  bool synthesized = false;
  std::uint64_t revision = 0;  // stamped when this field's input changes (model/document.hpp)
  bool operator==(const FibreField&) const = default;

  float effective_depth() const;   // depth, or the frame's larger side
  glm::vec3 depth_axis() const;    // unit, away from the viewer who sketched it
  // Field coordinates (u, v, z) to world: columns plane.x_axis, plane.y_axis, depth_axis(),
  // plane.origin.
  glm::mat4 field_to_world() const;
};

}  // namespace bs
