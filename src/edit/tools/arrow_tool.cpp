#include "edit/tools/arrow_tool.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "core/sim_clock.hpp"
#include "edit/arrow_drawing.hpp"
#include "edit/edit_context.hpp"
#include "edit/element_pick.hpp"
#include "input/view_units.hpp"

namespace bs {

namespace {

constexpr std::array kActions = {
    ActionInfo{"arrow.delete", ActionArity::none, ActionValueKind::none, {}, -1e308, false,
               "Removes the arrow selected with the arrow tool (its element no longer follows it)."},
};

// Where the view ray through `pos` meets the plane through `point` facing the camera.
std::optional<glm::vec3> on_view_plane(const Camera& cam, const glm::vec3& point, glm::vec2 pos) {
  const Ray ray = cam.ray_through(pos);
  const glm::vec3 n = cam.forward();
  const float denom = glm::dot(ray.direction, n);
  if (!(std::fabs(denom) > 1e-6f)) return std::nullopt;
  const float t = glm::dot(point - ray.origin, n) / denom;
  if (!(t > 0.0f) || !std::isfinite(t)) return std::nullopt;
  return ray.origin + t * ray.direction;
}

// The last story step an element's trajectories move it at (0 when it has none).
std::int64_t motion_end(const EditContext& ctx, const ElementRef& ref) {
  std::int64_t end = 0;
  for (const anim::SimElement& e : ctx.story_elements())
    if (e.ref == ref)
      for (const auto& m : e.trajectories)
        end = std::max(end, m.start + std::int64_t(std::ceil(m.trajectory->duration() * kSimHz)));
  return end;
}

}  // namespace

std::span<const ActionInfo> ArrowTool::actions() { return kActions; }

void ArrowTool::deselect(EditContext&) {
  m_strokes.clear();
  m_erasing.clear();
  m_selected = 0;
}

std::uint32_t ArrowTool::arrow_at(const EditContext& ctx, glm::vec2 pos) const {
  std::uint32_t best = 0;
  float best_d = kPickDistance;
  for (const Trajectory& t : ctx.document().trajectories) {
    const float d = arrow_view_distance(t, ctx.camera(), pos);
    if (d < best_d) best = t.id, best_d = d;
  }
  return best;
}

void ArrowTool::pointer(EditContext& ctx, const PointerEvent& e) {
  if (e.eraser) {
    // The eraser end removes the arrows it crosses: one undo step per contact.
    switch (e.phase) {
      case PointerPhase::down:
        m_erasing[e.id] = false;
        [[fallthrough]];
      case PointerPhase::move: {
        auto it = m_erasing.find(e.id);
        if (it == m_erasing.end()) return;
        const std::uint32_t id = arrow_at(ctx, e.pos);
        if (!id) return;
        if (m_selected == id) m_selected = 0;
        if (ctx.change([&](Document& d) { std::erase_if(d.trajectories, [&](const Trajectory& t) { return t.id == id; }); },
                       it->second ? UndoStep::join_last : UndoStep::new_step))
          it->second = true;
        return;
      }
      case PointerPhase::up:
      case PointerPhase::cancel:
        m_erasing.erase(e.id);
        return;
    }
  }
  switch (e.phase) {
    case PointerPhase::down: {
      m_strokes.erase(e.id);
      const auto pick = pick_element(ctx, e.pos);
      if (!pick) {
        if (const std::uint32_t id = arrow_at(ctx, e.pos)) {
          m_selected = id;
          return;
        }
        m_selected = 0;
        ctx.hint("Start the arrow on a cell or a shape: it shows where that one goes.");
        return;
      }
      Stroke s;
      s.element = ctx.story_elements()[pick->index].ref;
      s.centre = pick->centre;
      s.samples.push_back({e.pos, e.time});
      m_strokes[e.id] = std::move(s);
      return;
    }
    case PointerPhase::move:
      if (auto it = m_strokes.find(e.id); it != m_strokes.end()) it->second.samples.push_back({e.pos, e.time});
      return;
    case PointerPhase::cancel:
      m_strokes.erase(e.id);
      return;
    case PointerPhase::up: {
      auto it = m_strokes.find(e.id);
      if (it == m_strokes.end()) return;
      it->second.samples.push_back({e.pos, e.time});
      const Stroke s = std::move(it->second);
      m_strokes.erase(it);
      finish(ctx, s);
      return;
    }
  }
}

void ArrowTool::finish(EditContext& ctx, const Stroke& s) {
  const Camera& cam = ctx.camera();
  float travel = 0.0f;
  for (std::size_t i = 1; i < s.samples.size(); ++i)
    travel += glm::length(to_view_widths(s.samples[i].first - s.samples[i - 1].first, cam.aspect));
  const double duration = s.samples.back().second - s.samples.front().second;
  if (travel < kTapMove && duration < kTapSeconds) {
    // A tap: random motion on or off for this shape (and its clones).
    const std::uint32_t shape = s.element.shape;
    const bool on = std::none_of(ctx.document().motions.begin(), ctx.document().motions.end(),
                                 [&](const RandomMotion& m) { return m.shape == shape; });
    ctx.change([&](Document& d) {
      if (!on) {
        std::erase_if(d.motions, [&](const RandomMotion& m) { return m.shape == shape; });
        return;
      }
      RandomMotion m;
      m.id = d.next_motion_id++;
      m.shape = shape;
      m.seed = 0x6d6f74696f6eULL ^ (std::uint64_t(shape) << 20) ^ m.id;  // "motion"
      d.motions.push_back(m);
    });
    ctx.hint(on ? "Random motion on: it wanders while the story plays." : "Random motion off.");
    return;
  }
  // The stroke's samples in drawing time, on the plane through the element facing the view.
  Trajectory t;
  t.element = s.element;
  const double t0 = s.samples.front().second;
  glm::vec3 p0(0.0f);
  bool first = true;
  for (const auto& [pos, time] : s.samples) {
    const auto p = on_view_plane(cam, s.centre, pos);
    if (!p || !std::isfinite(time)) continue;
    if (first) {
      p0 = *p;
      first = false;
    }
    const double dt = time - t0;
    if (!t.samples.empty() && !(dt > t.samples.back().t)) {
      t.samples.back().d = *p - p0;  // samples of one step: the latest position wins
      continue;
    }
    t.samples.push_back({dt, *p - p0});
  }
  if (t.samples.size() < 2) {
    ctx.hint("Draw the arrow a little longer: it is the path the element follows.");
    return;
  }
  t.origin = s.centre;
  // It starts at the playhead - attached to the event there, if any - or after the
  // element's previous arrow ends.
  const std::int64_t playhead = ctx.timeline().step();
  const std::int64_t start = std::max(playhead, motion_end(ctx, s.element));
  for (const StoryEvent& ev : ctx.document().events)
    if (ev.step == playhead) t.event = ev.id;
  std::int64_t event_step = 0;
  for (const StoryEvent& ev : ctx.document().events)
    if (ev.id == t.event) event_step = ev.step;
  t.start = start - event_step;
  std::uint32_t id = 0;
  ctx.change([&](Document& d) {
    t.id = id = d.next_trajectory_id++;
    d.trajectories.push_back(t);
  });
  m_selected = id;
}

bool ArrowTool::action(EditContext& ctx, std::string_view name, const ActionValue&) {
  if (name != "arrow.delete") return false;
  if (!m_selected) {
    log::warn("arrow.delete: no arrow is selected (tap one with the arrow tool)");
    return false;
  }
  const std::uint32_t id = m_selected;
  m_selected = 0;
  return ctx.change([&](Document& d) { std::erase_if(d.trajectories, [&](const Trajectory& t) { return t.id == id; }); });
}

void ArrowTool::overlay(const EditContext& ctx, ToolOverlay& out) const {
  // The editor draws every arrow while editing; the selected one is drawn again, highlighted.
  for (const Trajectory& t : ctx.document().trajectories)
    if (t.id == m_selected) {
      ToolOverlay::Guide g = arrow_guide(t, 1.4f * arrow_width(t, ctx.camera()), true);
      g.id += 1u << 20;  // its own guide id, over the plain one
      out.guides.push_back(std::move(g));
    }
}

}  // namespace bs
