#pragma once
// Line segments bucketed on a uniform grid over a box, for "how far is the nearest one"
// queries within a bounded radius: the neighbourhood synthesis places a new copy against
// (vector_texture_synthesis.hpp). A segment is listed in every cell its bounding box
// overlaps; segments outside the box are clamped to its border cells. Deterministic: no
// hashing, cells in row order.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace bs::synth {

class SegmentGrid {
public:
  // cell > 0: the cell side; at most 256 cells per axis (the cell grows to fit).
  SegmentGrid(glm::vec2 lo, glm::vec2 hi, float cell);

  void add(glm::vec2 a, glm::vec2 b);
  // Distance from p to the nearest segment added, or `cap` when none is nearer.
  float clearance(glm::vec2 p, float cap) const;
  std::size_t size() const { return m_a.size(); }

private:
  int cell_x(float x) const;
  int cell_y(float y) const;

  glm::vec2 m_lo;
  float m_cell = 1.0f;
  int m_w = 1, m_h = 1;
  std::vector<std::vector<std::uint32_t>> m_cells;
  std::vector<glm::vec2> m_a, m_b;
};

}  // namespace bs::synth
