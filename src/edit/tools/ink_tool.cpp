#include "edit/tools/ink_tool.hpp"

#include <algorithm>
#include <cmath>

#include "edit/edit_context.hpp"

namespace bs {

void InkTool::pointer(EditContext& ctx, const PointerEvent& e) {
  const float pressure = std::isfinite(e.pressure) ? std::clamp(e.pressure, 0.0f, 1.0f) : 1.0f;
  const StrokeSample sample{e.pos, pressure, e.time};
  switch (e.phase) {
    case PointerPhase::down: {
      Stroke s;
      s.samples.push_back(sample);
      m_live[e.id] = std::move(s);
      return;
    }
    case PointerPhase::move:
      if (auto it = m_live.find(e.id); it != m_live.end()) it->second.samples.push_back(sample);
      return;
    case PointerPhase::up: {
      auto it = m_live.find(e.id);
      if (it == m_live.end()) return;
      it->second.samples.push_back(sample);
      Stroke done = std::move(it->second);
      m_live.erase(it);
      ctx.change([&](Document& d) { d.ink.push_back(std::move(done)); });
      return;
    }
    case PointerPhase::cancel:
      m_live.erase(e.id);
      return;
  }
}

void InkTool::overlay(const EditContext&, ToolOverlay& out) const {
  for (const auto& [id, s] : m_live) out.live_ink.push_back(s);
}

}  // namespace bs
