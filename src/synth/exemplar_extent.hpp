#pragma once
// The exemplar's own extent: the area its strokes cover, padded by half their spacing.
// The frame is where the person sketches, not the texture's tile: an exemplar drawn in
// the middle of its frame has empty margins that are not part of the texture, and one
// drawn sparse over the whole frame is sparse on purpose. Densities of the synthesis are
// per unit area of this extent (vector_texture_synthesis.hpp).
//
// Definition. hull = the convex hull of the usable strokes' finite points. spacing s =
// the median, over strokes, of the distance from a stroke's arc-length midpoint to the
// nearest other stroke that does not cross it (two crossing families: the spacing inside
// each family, not the distance to the crossing fibres); strokes that every other one
// crosses count no distance (all of them: the nearest of any). The extent is the hull
// grown by pad = s / 2 (a Minkowski sum with a disc): area = A + perimeter * pad + pi pad^2,
// which also holds for a degenerate hull (one straight stroke: a stadium).
// One elongated stroke alone: s = its arc length (its own scale is the only one there is).
// One dot alone: no scale at all; the extent is the frame.
#include <vector>

#include <glm/vec2.hpp>

#include "synth/exemplar.hpp"

namespace bs::synth {

struct ExemplarExtent {
  std::vector<glm::vec2> hull;  // counter-clockwise; 1 or 2 points when degenerate
  float spacing = 0.0f;         // s
  float pad = 0.0f;             // s / 2
  float area = 0.0f;            // of the hull grown by pad (> 0 for any usable exemplar)
  bool is_frame = false;        // the extent is the frame (one dot alone, or no stroke)

  // Inside the hull grown by pad.
  bool contains(glm::vec2 p) const;
  // Inside the hull and at least `margin` in from its boundary: the exemplar's own
  // territory, which synthesis leaves as drawn (false for a degenerate hull).
  bool inside_hull(glm::vec2 p, float margin = 0.0f) const;
};

// frame_min / frame_max: the exemplar's frame (used only for a dot alone or no stroke).
ExemplarExtent exemplar_extent(const std::vector<ExemplarStroke>& strokes, glm::vec2 frame_min, glm::vec2 frame_max);

}  // namespace bs::synth
