#include "edit/tools/fill_tool.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "derive/geometry_service.hpp"
#include "edit/edit_context.hpp"
#include "edit/region_brush.hpp"
#include "edit/tools/region_overlay.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/ray_cast.hpp"

namespace bs {

namespace {

constexpr std::array kActions = {
    ActionInfo{"fill.run", ActionArity::none, ActionValueKind::none, {}, -1e308, false,
               "Fills the selected container with clones of the sub-shapes inside it (paper 4.2)."},
};

bool exists(const Document& d, std::uint32_t id) {
  return std::any_of(d.shapes.begin(), d.shapes.end(), [&](const Shape& s) { return s.id == id; });
}

}  // namespace

std::span<const ActionInfo> FillTool::actions() { return kActions; }

void FillTool::pointer(EditContext& ctx, const PointerEvent& e) {
  if (m_container && exists(ctx.document(), m_container)) {
    ctx.edit_region().apply(e);  // sub-shapes are painted with the region brush, in the current category
    return;
  }
  m_container = 0;
  m_window = glm::vec4(0.0f);
  if (e.phase != PointerPhase::down) return;
  // A tap picks the nearest painted shape under the pen as the container, and opens a
  // see-through window in its wall there.
  const Camera& cam = ctx.camera();
  const Ray ray = cam.ray_through(e.pos);
  float best = std::numeric_limits<float>::infinity();
  for (const Shape& shape : ctx.document().shapes) {
    const Field* f = ctx.geometry().field(shape.id);
    if (!f || !f->has_positive()) continue;
    if (auto hit = ray_cast(*f, ray); hit && hit->t < best) {
      best = hit->t;
      m_container = shape.id;
      const float depth = glm::dot(hit->point - cam.eye(), cam.forward());
      m_window = glm::vec4(hit->point, kWindowRadius * cam.world_per_view_height(depth));
    }
  }
  if (m_container) log::info("fill: container is shape " + std::to_string(m_container));
}

bool FillTool::action(EditContext& ctx, std::string_view name, const ActionValue&) {
  if (name == "fill.run") return run(ctx);
  return false;
}

bool FillTool::run(EditContext& ctx) {
  const Field* container = m_container ? ctx.geometry().field(m_container) : nullptr;
  if (!container) {
    log::warn("fill.run: no container selected (pick the fill tool and tap a shape)");
    return false;
  }
  // The exemplar: every other shape whose centre lies inside the container.
  std::vector<std::uint32_t> elements;
  for (const Shape& shape : ctx.document().shapes) {
    if (shape.id == m_container) continue;
    glm::vec3 centre = shape.asset_offset;
    if (const AABB painted = painted_bounds(shape); !painted.empty()) centre = painted.center();
    else if (shape.asset.empty()) continue;
    if (container->value(centre) > float(scalis::kIso)) elements.push_back(shape.id);
  }
  if (elements.empty()) {
    log::warn("fill.run: the container holds no sub-shape to clone (paint a few inside it first)");
    return false;
  }
  const std::uint32_t container_id = m_container;
  ctx.change([&](Document& d) {
    auto it = std::find_if(d.fills.begin(), d.fills.end(),
                           [&](const ContainerFill& f) { return f.container == container_id; });
    if (it == d.fills.end()) {
      ContainerFill f;
      f.id = d.next_fill_id++;
      f.container = container_id;
      f.seed = f.id;
      d.fills.push_back(std::move(f));
      it = d.fills.end() - 1;
    }
    it->elements = std::move(elements);
  });
  return true;
}

void FillTool::overlay(const EditContext& ctx, ToolOverlay& out) const {
  show_live_region(ctx, out);
  // The chosen container opens where it was tapped, so the sub-shapes painted into it show.
  if (m_container) out.emphasis.push_back({m_container, true, m_window});
}

}  // namespace bs
