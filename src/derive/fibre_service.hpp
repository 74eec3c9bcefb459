#pragma once
// Keeps the derived strokes of the document's fibre fields (model/fibre_field.hpp) in step
// with their input (paper 4.1):
//   - a synthesized field: 2D vector-texture synthesis of its exemplar over a domain k times
//     the frame (synth/vector_texture_synthesis.hpp, seeded by the field's seed), then the
//     3D lift into [0, h) (synth/depth_lift.hpp, seeded by seed + 1), drawn in depth layers;
//     its field_to_world centres that volume on the sketch plane (field z = h/2 there);
//   - a field still being sketched: its exemplar strokes, flat at depth 0, drawn once.
// Results are kept by (id, revision): an unchanged field costs a lookup. Synthesis
// plus lift of a case-study exemplar takes under a millisecond (the "3D field of fibres"
// bench step), so it runs synchronously on the editor's step: the field appears on the
// step it was asked for, on every run.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "model/fibre_field.hpp"
#include "synth/exemplar.hpp"

namespace bs {

struct FibreGeometry {
  std::uint32_t id = 0;
  std::uint64_t revision = 0;
  std::vector<synth::Stroke3D> strokes;  // field coordinates (u, v, z)
  glm::mat4 field_to_world{1.0f};
  float depth = 1.0f;                    // h
  bool synthesized = false;              // false: the flat exemplar (drawn once, no layers)
  glm::vec2 domain_min{0.0f}, domain_max{0.0f};  // u, v extent of the synthesis domain
  std::string note;                      // what synthesis repaired or capped
};

// The 2D synthesis and 3D lift of one field, as FibreService computes it (the bench
// step "3D field of fibres" times exactly this).
FibreGeometry build_fibre_geometry(const FibreField& field);

class FibreService {
public:
  // Brings the results up to date with `fields`; returns true if any changed (added,
  // rebuilt or removed). Results are in the order of `fields`.
  bool sync(const std::vector<FibreField>& fields);
  const std::vector<FibreGeometry>& fields() const { return m_out; }

private:
  std::vector<FibreGeometry> m_out;
};

}  // namespace bs
