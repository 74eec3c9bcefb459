#include "render/ink_batch.hpp"

#include <bit>
#include <cstring>

namespace bs {
namespace {

struct Fnv {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  }
  void f(float v) { bytes(&v, sizeof v); }
};

}  // namespace

std::uint64_t stroke_hash(const Stroke& s) {
  Fnv h;
  for (const StrokeSample& q : s.samples) {
    h.f(q.pos.x);
    h.f(q.pos.y);
    h.f(q.pressure);
  }
  for (int i = 0; i < 4; ++i) h.f(s.color[i]);
  h.f(s.width);
  return h.h;
}

void tessellate_stroke(const Stroke& stroke, glm::vec2 view_px, const StrokePathSettings& path_settings,
                       const RibbonSettings& ribbon, InkMesh& out) {
  StrokePathSettings ps = path_settings;
  ps.view_px = view_px;
  const StrokePath path = process_stroke(stroke, ps);
  append_ribbon(path, pack_rgba8(linear_to_srgb(stroke.color)), ribbon, out);
}

std::optional<InkBatch::Dirty> InkBatch::sync(std::span<const Stroke> strokes, glm::vec2 view_px) {
  m_last_tessellated = 0;
  if (view_px != m_view) {
    m_view = view_px;
    m_entries.clear();
    m_mesh.clear();
    if (strokes.empty()) return Dirty{};
  }
  std::size_t first = 0;
  while (first < m_entries.size() && first < strokes.size() && m_entries[first].samples == strokes[first].samples.size() &&
         m_entries[first].hash == stroke_hash(strokes[first]))
    ++first;
  if (first == m_entries.size() && first == strokes.size()) return std::nullopt;

  Dirty d;
  if (first < m_entries.size()) {
    d.vertex_from = m_entries[first].vertex_first;
    d.index_from = m_entries[first].index_first;
    m_mesh.vertices.resize(d.vertex_from);
    m_mesh.indices.resize(d.index_from);
    m_entries.resize(first);
  } else {
    d.vertex_from = m_mesh.vertices.size();
    d.index_from = m_mesh.indices.size();
  }
  for (std::size_t i = first; i < strokes.size(); ++i) {
    Entry e;
    e.samples = strokes[i].samples.size();
    e.hash = stroke_hash(strokes[i]);
    e.vertex_first = m_mesh.vertices.size();
    e.index_first = m_mesh.indices.size();
    tessellate_stroke(strokes[i], view_px, path_settings, ribbon_settings, m_mesh);
    m_entries.push_back(e);
    ++m_last_tessellated;
  }
  return d;
}

}  // namespace bs
