#include "synth/segment_grid.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bs::synth {

SegmentGrid::SegmentGrid(glm::vec2 lo, glm::vec2 hi, float cell) : m_lo(lo) {
  const glm::vec2 size = glm::max(hi - lo, glm::vec2(1e-12f));
  m_cell = std::max({std::isfinite(cell) ? cell : 0.0f, size.x / 256.0f, size.y / 256.0f});
  m_w = std::clamp(int(std::ceil(size.x / m_cell)), 1, 256);
  m_h = std::clamp(int(std::ceil(size.y / m_cell)), 1, 256);
  m_cells.resize(std::size_t(m_w) * std::size_t(m_h));
}

int SegmentGrid::cell_x(float x) const { return std::clamp(int(std::floor((x - m_lo.x) / m_cell)), 0, m_w - 1); }
int SegmentGrid::cell_y(float y) const { return std::clamp(int(std::floor((y - m_lo.y) / m_cell)), 0, m_h - 1); }

void SegmentGrid::add(glm::vec2 a, glm::vec2 b) {
  if (!std::isfinite(a.x + a.y + b.x + b.y)) return;
  const auto id = std::uint32_t(m_a.size());
  m_a.push_back(a);
  m_b.push_back(b);
  const int i0 = cell_x(std::min(a.x, b.x)), i1 = cell_x(std::max(a.x, b.x));
  const int j0 = cell_y(std::min(a.y, b.y)), j1 = cell_y(std::max(a.y, b.y));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) m_cells[std::size_t(j) * std::size_t(m_w) + std::size_t(i)].push_back(id);
}

float SegmentGrid::clearance(glm::vec2 p, float cap) const {
  float best = cap;
  const int i0 = cell_x(p.x - cap), i1 = cell_x(p.x + cap), j0 = cell_y(p.y - cap), j1 = cell_y(p.y + cap);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      for (const std::uint32_t id : m_cells[std::size_t(j) * std::size_t(m_w) + std::size_t(i)]) {
        const glm::vec2 a = m_a[id], d = m_b[id] - a;
        const float dd = glm::dot(d, d);
        const float t = dd > 0.0f ? std::clamp(glm::dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
        best = std::min(best, glm::length(p - (a + t * d)));
      }
  return best;
}

}  // namespace bs::synth
