#include "edit/region_brush.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "sketch/region_raster.hpp"

namespace bs {

namespace {

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// A pen held still while pressing harder paints no new stamp by distance; a new stamp is
// added when the radius has grown by more than this fraction, so the stamp reaches the
// size the pressure asks for.
constexpr float kRadiusGrowthForStamp = 0.02f;

}  // namespace

RegionBrush::RegionBrush(float aspect) : m_aspect(std::isfinite(aspect) && aspect > 0.0f ? aspect : 1.0f) {}

float RegionBrush::pressure_scale(float pressure) {
  const float p = std::isfinite(pressure) ? std::clamp(pressure, 0.0f, 1.0f) : 1.0f;
  return kMinPressureScale + (1.0f - kMinPressureScale) * p;
}

bool RegionBrush::set_aspect(float aspect) {
  if (!std::isfinite(aspect) || aspect <= 0.0f) return false;
  if (aspect == m_aspect) return true;
  const float shift = 0.5f * (aspect - m_aspect);
  for (TaggedStamp& t : m_stamps) t.stamp.center.x += shift;
  for (auto& [id, a] : m_active) a.last.x += shift;
  m_aspect = aspect;
  rebuild_region();
  return true;
}

bool RegionBrush::set_base_radius(float r) {
  if (!std::isfinite(r) || r <= 0.0f) return false;
  m_base_radius = r;
  return true;
}

double RegionBrush::event_time(double t) {
  if (std::isfinite(t)) m_last_time = t;
  return m_last_time;
}

glm::vec2 RegionBrush::to_view(glm::vec2 n) const {
  return {std::clamp(n.x, 0.0f, 1.0f) * m_aspect, std::clamp(n.y, 0.0f, 1.0f)};
}

void RegionBrush::push(std::uint32_t tag, const BrushStamp& s) {
  if (m_stamps.size() >= kMaxLiveStamps) {
    if (!m_cap_logged) {
      log::warn("brush: live region reached " + std::to_string(kMaxLiveStamps) +
                " stamps; further paint ignored until it is committed");
      m_cap_logged = true;
    }
    return;
  }
  if (!m_region.add_stamp(s)) return;
  m_stamps.push_back({tag, s});
}

void RegionBrush::paint_to(Active& a, glm::vec2 p, float scale) {
  if (!a.has_last) {
    push(a.tag, {p, m_base_radius * scale, a.erase});
    a.has_last = true;
  } else {
    const std::array<glm::vec2, 2> pts{a.last, p};
    const std::array<float, 2> pr{a.last_scale, scale};
    const std::vector<BrushStamp> stamps = stamps_from_samples(pts, pr, m_base_radius, 0.0f, a.erase);
    // The first stamp sits on the previous sample, which is already painted.
    for (std::size_t i = 1; i < stamps.size(); ++i) push(a.tag, stamps[i]);
    if (stamps.size() <= 1 && scale > a.last_scale * (1.0f + kRadiusGrowthForStamp))
      push(a.tag, {p, m_base_radius * scale, a.erase});
    else if (stamps.size() <= 1)
      return;  // same place, not larger: keep the larger earlier sample as "last"
  }
  a.last = p;
  a.last_scale = scale;
}

bool RegionBrush::apply(const PointerEvent& e) {
  if (e.source == PointerSource::touch) return false;
  const double t = event_time(e.time);
  auto it = m_active.find(e.id);
  switch (e.phase) {
    case PointerPhase::down: {
      if (it != m_active.end()) end_stroke(e.id, t);
      if (!finite(e.pos)) {
        log::warn("brush: pointer down at a non-finite position ignored");
        return true;
      }
      // Erasing an empty region has nothing to act on; the contact is still tracked so
      // its moves are not mistaken for hover and it does not start a commit timer.
      Active a;
      a.tag = m_next_tag++;
      a.erase = e.eraser;
      const float scale = pressure_scale(e.pressure);  // non-finite -> 1
      m_active.emplace(e.id, a);
      m_released_at.reset();
      if (!(a.erase && m_region.empty())) paint_to(m_active[e.id], to_view(e.pos), scale);
      return true;
    }
    case PointerPhase::move:
    case PointerPhase::up: {
      if (it == m_active.end()) return true;  // hover or an ended stroke
      Active& a = it->second;
      if (finite(e.pos) && !(a.erase && m_region.empty())) {
        const float scale = std::isfinite(e.pressure) ? pressure_scale(e.pressure) : a.last_scale;
        paint_to(a, to_view(e.pos), scale);
      }
      if (e.phase == PointerPhase::up) end_stroke(e.id, t);
      return true;
    }
    case PointerPhase::cancel: {
      if (it == m_active.end()) return true;
      const std::uint32_t tag = it->second.tag;
      const std::size_t before = m_stamps.size();
      std::erase_if(m_stamps, [tag](const TaggedStamp& s) { return s.tag == tag; });
      if (m_stamps.size() != before) rebuild_region();
      end_stroke(e.id, t);
      return true;
    }
  }
  return true;
}

void RegionBrush::end_stroke(std::int32_t id, double t) {
  m_active.erase(id);
  if (m_active.empty()) {
    if (m_region.empty())
      m_released_at.reset();
    else
      m_released_at = t;
  }
}

void RegionBrush::rebuild_region() {
  m_region.clear();
  for (const TaggedStamp& s : m_stamps) m_region.add_stamp(s.stamp);
}

std::optional<double> RegionBrush::commit_deadline() const {
  if (!m_active.empty() || !m_released_at) return std::nullopt;
  return *m_released_at + kCommitDelay;
}

bool RegionBrush::step(double now) {
  if (!std::isfinite(now)) return false;
  m_last_time = std::max(m_last_time, now);
  const auto deadline = commit_deadline();
  // A small tolerance: a fixed 1/60 s step accumulates rounding, and "0.6 s after the
  // lift" must not slip by one step depending on the lift's time.
  if (!deadline || now + 1e-9 < *deadline) return false;
  return commit_now();
}

bool RegionBrush::has_visible_paint() const {
  if (m_region.empty()) return false;
  bool any_erase = false;
  for (const BrushStamp& s : m_region.stamps()) any_erase = any_erase || s.erase;
  if (!any_erase) return true;
  // Erased regions: ask the raster region_to_skeleton itself would build.
  return rasterize_region(m_region, RegionRasterSettings{}).inside_count() > 0;
}

bool RegionBrush::commit_now() {
  m_active.clear();
  m_released_at.reset();
  const bool visible = has_visible_paint();
  if (visible) m_committed.push_back({m_region, m_aspect});
  m_stamps.clear();
  m_region.clear();
  m_cap_logged = false;
  return visible;
}

void RegionBrush::discard() {
  m_active.clear();
  m_released_at.reset();
  m_stamps.clear();
  m_region.clear();
  m_cap_logged = false;
}

std::optional<CommittedRegion> RegionBrush::take_committed() {
  if (m_committed.empty()) return std::nullopt;
  CommittedRegion c = std::move(m_committed.front());
  m_committed.pop_front();
  return c;
}

}  // namespace bs
