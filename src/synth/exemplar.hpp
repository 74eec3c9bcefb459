#pragma once
// Plain data of the vector-texture pipeline (paper 4.1): the exemplar the person sketched,
// the 2D strokes synthesis makes from it, and their 3D lift. No JSON here: saving is the
// scene module's job; these are the arrays it hands over and gets back.
//
// Units: arbitrary world units of the exemplar frame; the output domain of synthesis is
// expressed in the same units (see vector_texture_synthesis.hpp for where it lies).
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/geometric.hpp>
#include <glm/common.hpp>

namespace bs::synth {

struct ExemplarStroke {
  std::vector<glm::vec2> points;               // polyline, >= 1 point
  glm::vec4 color{0.09f, 0.08f, 0.07f, 1.0f};  // linear RGBA
  float width = 1.0f;                          // full width, exemplar units
  bool operator==(const ExemplarStroke&) const = default;
};

struct Exemplar {
  std::vector<ExemplarStroke> strokes;
  // The region the person sketched in, at the centre of the output domain (k frames on a
  // side). It is not the texture's tile: densities are per unit area of what the strokes
  // cover (exemplar_extent.hpp); the frame only sizes the domain and stands in for the
  // extent of a single dot.
  glm::vec2 frame_min{0.0f}, frame_max{1.0f};
  bool operator==(const Exemplar&) const = default;
};

struct SynthStroke {
  std::vector<glm::vec2> points;
  glm::vec4 color{1.0f};
  float width = 1.0f;
  // The lowest support INSTANCE the stroke was placed along: every extended or duplicated
  // copy of an exemplar support gets its own id, so the 3D lift gives each copy its own
  // depth and slope (one id for all copies would flatten the field into one layer).
  int cluster = -1;
  // Which support of the exemplar's SupportTree that instance copies, and which exemplar
  // stroke was cloned (for tools that recolour or pick by source).
  int source_support = -1;
  int source_stroke = -1;
  // The stroke's support segment: centred at support_center, along the unit `direction`,
  // of length support_length (lg of the paper). Every point projects into it.
  float support_length = 0.0f;
  glm::vec2 support_center{0.0f};
  glm::vec2 direction{1.0f, 0.0f};
};

struct Stroke3D {
  std::vector<glm::vec3> points;  // x, y kept from the 2D stroke; z = depth, away from the viewer
  glm::vec4 color{1.0f};
  float width = 1.0f;
  int cluster = -1;
};

}  // namespace bs::synth
