#include "edit/element_pick.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"
#include "edit/story_scene.hpp"
#include "mesh/ray_cast.hpp"

namespace bs {

glm::mat4 element_placement(const EditContext& ctx, std::size_t i) {
  const anim::SimElement& e = ctx.story_elements()[i];
  glm::mat4 placement(1.0f);
  if (e.ref.is_clone())
    for (const FillGeometry& g : ctx.fill_geometry())
      if (g.id == e.ref.fill && e.ref.clone < g.clones.size()) placement = g.clones[e.ref.clone].model;
  const auto& states = ctx.story_state().elements;
  const ElementState s = i < states.size() && states[i].first == e.ref ? states[i].second : ElementState{};
  return element_motion(s, e.rest_centre) * placement;
}

std::optional<ElementPick> pick_element(const EditContext& ctx, glm::vec2 view_pos) {
  const Ray world = ctx.camera().ray_through(view_pos);
  struct Hit {
    float distance;
    bool translucent;
    ElementPick pick;
  };
  std::vector<Hit> hits;
  const auto& elements = ctx.story_elements();
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const anim::SimElement& e = elements[i];
    const glm::mat4 placement = element_placement(ctx, i);
    const glm::mat4 inverse = glm::inverse(placement);
    Ray local;
    local.origin = glm::vec3(inverse * glm::vec4(world.origin, 1.0f));
    local.direction = glm::vec3(inverse * glm::vec4(world.direction, 0.0f));
    std::optional<RayHit> hit;
    if (const Field* f = ctx.geometry().field(e.ref.shape); f && f->has_positive())
      hit = ray_cast(*f, local);
    else if (const TriMesh* m = ctx.shape_mesh(e.ref.shape); m && !m->empty())
      hit = ray_cast(*m, local);
    if (!hit) continue;
    const glm::vec3 p = glm::vec3(placement * glm::vec4(hit->point, 1.0f));
    bool translucent = false;
    for (const Shape& s : ctx.document().shapes)
      if (s.id == e.ref.shape) translucent = s.color.a < 0.999f;
    // The rest centre is already where the clone was placed: the motion alone moves it.
    const auto& states = ctx.story_state().elements;
    const glm::vec3 offset = i < states.size() && states[i].first == e.ref ? states[i].second.offset : glm::vec3(0.0f);
    ElementPick pick{i, p, e.rest_centre + offset, placement};
    hits.push_back({glm::length(p - world.origin), translucent, pick});
  }
  if (hits.empty()) return std::nullopt;
  std::sort(hits.begin(), hits.end(), [](const Hit& a, const Hit& b) {
    return a.distance != b.distance ? a.distance < b.distance : a.pick.index < b.pick.index;
  });
  // The first opaque element hit; before it, a translucent element that is smaller than
  // the others hit (a white cell, itself translucent, inside a vessel) wins over its
  // container's wall.
  const Hit* best = nullptr;
  for (const Hit& h : hits) {
    const float r = elements[h.pick.index].radius;
    if (!best || r < elements[best->pick.index].radius) best = &h;
    if (!h.translucent) break;
  }
  return best->pick;
}

}  // namespace bs
