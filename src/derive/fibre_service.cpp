#include "derive/fibre_service.hpp"

#include "core/log.hpp"
#include "synth/depth_lift.hpp"
#include "synth/vector_texture_synthesis.hpp"

namespace bs {

FibreGeometry build_fibre_geometry(const FibreField& field) {
  FibreGeometry g;
  g.id = field.id;
  g.revision = field.revision;
  g.field_to_world = field.field_to_world();
  g.depth = field.effective_depth();
  g.synthesized = field.synthesized;
  g.domain_min = field.exemplar.frame_min;
  g.domain_max = field.exemplar.frame_max;
  if (!field.synthesized) {
    for (const auto& s : field.exemplar.strokes) {
      synth::Stroke3D flat;
      flat.points.reserve(s.points.size());
      for (const glm::vec2 p : s.points) flat.points.push_back({p.x, p.y, 0.0f});
      flat.color = s.color;
      flat.width = s.width;
      g.strokes.push_back(std::move(flat));
    }
    return g;
  }
  // The lifted volume [0, h) is centred on the sketch plane, so the fibres surround what
  // lies in it (the vessel they were sketched around) instead of all lying behind it.
  g.field_to_world = g.field_to_world * glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, 1, 0),
                                                  glm::vec4(0, 0, -0.5f * g.depth, 1));
  synth::VectorTextureSettings vs;
  vs.k = field.k;
  vs.seed = field.seed;
  auto tex = synth::synthesize_vector_texture(field.exemplar, vs);
  if (!tex) return g;  // not cancellable here: never happens
  g.domain_min = tex->domain_min;
  g.domain_max = tex->domain_max;
  g.note = tex->note;
  synth::DepthLiftSettings ls;
  ls.depth = g.depth;
  ls.seed = field.seed + 1;  // its own stream: depths do not follow the 2D draws
  if (auto lifted = synth::lift_to_3d(tex->strokes, ls)) g.strokes = std::move(*lifted);
  return g;
}

bool FibreService::sync(const std::vector<FibreField>& fields) {
  std::map<std::uint32_t, std::size_t> held;
  for (std::size_t j = 0; j < m_out.size(); ++j) held[m_out[j].id] = j;
  bool changed = fields.size() != m_out.size();
  std::vector<FibreGeometry> next;
  next.reserve(fields.size());
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const FibreField& f = fields[i];
    if (auto it = held.find(f.id); it != held.end() && m_out[it->second].revision == f.revision) {
      changed |= it->second != i;
      next.push_back(std::move(m_out[it->second]));
      continue;
    }
    changed = true;
    FibreGeometry g = build_fibre_geometry(f);
    if (!g.note.empty()) log::info("fibre field " + std::to_string(f.id) + ": " + g.note);
    next.push_back(std::move(g));
  }
  m_out = std::move(next);
  return changed;
}

}  // namespace bs
