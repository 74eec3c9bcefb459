#include "edit/story_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/sim_clock.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "implicit/scalis_kernel.hpp"
#include "io/asset_library.hpp"

namespace bs {

namespace {

struct Sphere {
  glm::vec3 centre{0.0f};
  float radius = 0.0f;
  bool valid = false;
};

// The sphere around a painted shape's paint stamps (each a ball of its radius at its
// world centre), or an imported shape's mesh.
Sphere sphere_of(const Shape& shape, const ImportedMeshes* imported) {
  AABB box = painted_bounds(shape);  // the centre the fill tool uses too
  std::vector<std::pair<glm::vec3, float>> balls;
  for (const ShapePart& part : shape.parts)
    for (const BrushStamp& st : part.region.stamps())
      if (!st.erase) balls.push_back({part.frame.to_world(st.center), st.radius});
  if (balls.empty() && imported)
    if (const TriMesh* m = imported->mesh(shape.id); m && !m->positions.empty()) {
      for (const glm::vec3& p : m->positions) balls.push_back({p, 0.0f}), box.grow(p);
    }
  Sphere s;
  if (balls.empty()) return s;
  s.centre = box.center();
  for (const auto& [c, r] : balls) s.radius = std::max(s.radius, glm::length(c - s.centre) + r);
  s.valid = std::isfinite(s.radius) && std::isfinite(s.centre.x) && std::isfinite(s.centre.y) &&
            std::isfinite(s.centre.z);
  return s;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h;
}

}  // namespace

std::vector<anim::SimElement> story_elements(const StoryInputs& in) {
  const Document& doc = *in.doc;
  std::map<std::uint32_t, Sphere> spheres;
  for (const Shape& s : doc.shapes) spheres[s.id] = sphere_of(s, in.imported);
  std::map<std::uint32_t, const RandomMotion*> motion_of;
  for (const RandomMotion& m : doc.motions) motion_of.emplace(m.shape, &m);  // the first wins
  std::map<std::uint32_t, std::int64_t> event_step;
  for (const StoryEvent& e : doc.events) event_step[e.id] = e.step;
  const float iso = float(scalis::kIso);

  // The innermost other shape whose field holds a shape's centre: its container.
  auto container_of = [&](const Shape& shape, const Sphere& sp) -> const Field* {
    const Field* best = nullptr;
    float best_volume = std::numeric_limits<float>::infinity();
    for (const Shape& other : doc.shapes) {
      if (other.id == shape.id) continue;
      const Field* f = in.geometry->field(other.id);
      if (!f || !f->has_positive() || !(f->value(sp.centre) > iso)) continue;
      const glm::vec3 size = f->bounds().max - f->bounds().min;
      const float volume = size.x * size.y * size.z;
      if (volume < best_volume) best = f, best_volume = volume;
    }
    return best;
  };

  std::vector<anim::SimElement> out;
  auto add = [&](const ElementRef& ref, const Sphere& sp, const Field* container) {
    anim::SimElement e;
    e.ref = ref;
    e.rest_centre = sp.centre;
    e.radius = sp.radius;
    e.container = container;
    e.container_iso = iso;
    if (auto it = motion_of.find(ref.shape); it != motion_of.end()) e.motion = it->second;
    for (const Trajectory& t : doc.trajectories) {
      if (!(t.element == ref)) continue;
      std::int64_t start = t.start;
      if (t.event) {
        auto ev = event_step.find(t.event);
        if (ev == event_step.end()) continue;  // its event was removed: the motion goes with it
        start += ev->second;
      }
      e.trajectories.push_back({&t, start});
    }
    std::stable_sort(e.trajectories.begin(), e.trajectories.end(),
                     [](const auto& a, const auto& b) { return a.start < b.start; });
    out.push_back(std::move(e));
  };
  for (const Shape& s : doc.shapes) {
    const Sphere& sp = spheres[s.id];
    if (sp.valid) add({s.id, 0, 0}, sp, container_of(s, sp));
  }
  if (in.fills) {
    std::map<std::uint32_t, std::uint32_t> container_shape;
    for (const ContainerFill& f : doc.fills) container_shape[f.id] = f.container;
    for (const FillGeometry& g : *in.fills) {
      auto c = container_shape.find(g.id);
      const Field* container = c == container_shape.end() ? nullptr : in.geometry->field(c->second);
      for (std::size_t k = 0; k < g.clones.size(); ++k) {
        const CloneInstance& clone = g.clones[k];
        auto sp = spheres.find(clone.source);
        if (sp == spheres.end() || !sp->second.valid) continue;
        Sphere placed = sp->second;
        placed.centre = glm::vec3(clone.model * glm::vec4(sp->second.centre, 1.0f));
        add({clone.source, g.id, std::uint32_t(k)}, placed, container);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.ref < b.ref; });
  return out;
}

std::uint64_t story_key(const StoryInputs& in) {
  const Document& doc = *in.doc;
  std::uint64_t h = 0x5105;
  for (const Shape& s : doc.shapes) {
    h = mix(mix(h, s.id), s.revision);
    if (in.imported) h = mix(h, in.imported->mesh_revision(s.id));
  }
  for (const ContainerFill& f : doc.fills) h = mix(mix(h, f.id), f.revision);
  if (in.fills)
    for (const FillGeometry& g : *in.fills) h = mix(mix(mix(h, g.id), g.revision), g.clones.size());
  for (const RandomMotion& m : doc.motions) h = mix(mix(h, m.id), m.revision);
  for (const Trajectory& t : doc.trajectories) h = mix(mix(h, t.id), t.revision);
  for (const StoryEvent& e : doc.events) h = mix(mix(h, e.id), e.revision);
  return h;
}

glm::mat4 element_motion(const ElementState& s, const glm::vec3& c) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), c + s.offset);
  m = m * glm::mat4_cast(s.rotation);
  m = glm::scale(m, glm::vec3(s.scale));
  return glm::translate(m, -c);
}

}  // namespace bs
