#include "edit/tools/eraser_tool.hpp"

#include <cmath>

#include "edit/edit_context.hpp"
#include "edit/region_brush.hpp"
#include "edit/tools/region_overlay.hpp"

namespace bs {

namespace {

float dist_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = ab.x * ab.x + ab.y * ab.y;
  float t = len2 > 0 ? ((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / len2 : 0.0f;
  t = std::fmax(0.0f, std::fmin(1.0f, t));
  const glm::vec2 d = p - (a + t * ab);
  return std::sqrt(d.x * d.x + d.y * d.y);
}

bool touches(const Stroke& stroke, glm::vec2 pos) {
  const auto& s = stroke.samples;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const glm::vec2 b = s[k].pos, a = k ? s[k - 1].pos : b;
    if (dist_to_segment(pos, a, b) <= EraserTool::kRadius + 0.5f * stroke.width) return true;
  }
  return false;
}

}  // namespace

void EraserTool::pointer(EditContext& ctx, const PointerEvent& e) {
  if (ctx.region().has_live_region()) {
    PointerEvent carve = e;
    carve.eraser = true;
    ctx.edit_region().apply(carve);
    return;
  }
  switch (e.phase) {
    case PointerPhase::down:
      m_contacts[e.id] = false;
      [[fallthrough]];
    case PointerPhase::move: {
      auto it = m_contacts.find(e.id);
      if (it == m_contacts.end()) return;  // hover
      bool hit = false;
      for (const Stroke& s : ctx.document().ink) hit = hit || touches(s, e.pos);
      if (!hit) return;
      const bool removed = ctx.change(
          [&](Document& d) { std::erase_if(d.ink, [&](const Stroke& s) { return touches(s, e.pos); }); },
          it->second ? UndoStep::join_last : UndoStep::new_step);
      if (removed) it->second = true;
      return;
    }
    case PointerPhase::up:
    case PointerPhase::cancel:
      m_contacts.erase(e.id);
      return;
  }
}

void EraserTool::overlay(const EditContext& ctx, ToolOverlay& out) const { show_live_region(ctx, out); }

}  // namespace bs
