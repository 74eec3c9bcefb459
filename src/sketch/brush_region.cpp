#include "sketch/brush_region.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace bs {

namespace {

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

std::vector<BrushStamp> stamps_from_samples(std::span<const glm::vec2> points,
                                            std::span<const float> pressures,
                                            float base_radius, float spacing, bool erase) {
  std::vector<BrushStamp> out;
  if (!std::isfinite(base_radius) || base_radius <= 0.0f) return out;
  if (!std::isfinite(spacing)) spacing = 0.0f;

  // Clean samples first so that a NaN in the middle of a stroke joins its neighbours.
  struct Sample {
    glm::vec2 p;
    float r;
  };
  std::vector<Sample> samples;
  samples.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    float pressure = i < pressures.size() ? pressures[i] : 1.0f;
    if (!finite(points[i]) || !std::isfinite(pressure)) continue;
    pressure = std::clamp(pressure, 0.0f, 1.0f);
    const float r = base_radius * std::max(pressure, BrushRegion::kMinPressureScale);
    if (!std::isfinite(r) || r <= 0.0f) continue;
    samples.push_back({points[i], r});
  }
  if (samples.empty()) return out;

  // Steps per segment under the density rule, then a uniform stretch if over the cap.
  std::vector<std::size_t> steps(samples.size(), 0);
  double total = 1.0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const float len = glm::length(samples[i].p - samples[i - 1].p);
    if (!std::isfinite(len)) continue;
    float step = BrushRegion::kMaxStepFraction * std::min(samples[i].r, samples[i - 1].r);
    if (spacing > 0.0f) step = std::min(step, spacing);
    const double n = std::ceil(double(len) / double(step));
    steps[i] = std::size_t(std::clamp(n, 0.0, 1e12));
    total += double(steps[i]);
  }
  const double scale = total > double(BrushRegion::kMaxStampsPerStroke)
                           ? double(BrushRegion::kMaxStampsPerStroke) / total
                           : 1.0;

  out.reserve(std::size_t(std::min(total, double(BrushRegion::kMaxStampsPerStroke))) + 1);
  out.push_back({samples[0].p, samples[0].r, erase});
  for (std::size_t i = 1; i < samples.size(); ++i) {
    std::size_t n = steps[i];
    if (n == 0) continue;  // coincident samples: the previous stamp already covers it
    if (scale < 1.0) n = std::max<std::size_t>(1, std::size_t(double(n) * scale));
    const Sample& a = samples[i - 1];
    const Sample& b = samples[i];
    for (std::size_t k = 1; k <= n; ++k) {
      const float t = float(k) / float(n);
      out.push_back({a.p + (b.p - a.p) * t, a.r + (b.r - a.r) * t, erase});
    }
  }
  return out;
}

bool BrushRegion::add_stamp(const BrushStamp& s) {
  if (!finite(s.center) || !std::isfinite(s.radius) || s.radius <= 0.0f) {
    ++m_dropped;
    return false;
  }
  m_stamps.push_back(s);
  if (!s.erase) {
    ++m_paint_count;
    const glm::vec2 lo = s.center - glm::vec2(s.radius);
    const glm::vec2 hi = s.center + glm::vec2(s.radius);
    if (m_bounds.empty()) {
      m_bounds.lo = lo;
      m_bounds.hi = hi;
    } else {
      m_bounds.lo = glm::min(m_bounds.lo, lo);
      m_bounds.hi = glm::max(m_bounds.hi, hi);
    }
  }
  return true;
}

std::size_t BrushRegion::add_stroke(std::span<const glm::vec2> points,
                                    std::span<const float> pressures, float base_radius,
                                    float spacing, bool erase) {
  std::size_t added = 0;
  for (const BrushStamp& s : stamps_from_samples(points, pressures, base_radius, spacing, erase))
    added += add_stamp(s) ? 1 : 0;
  return added;
}

void BrushRegion::clear() {
  m_stamps.clear();
  m_bounds = RegionBounds{};
  m_paint_count = 0;
  m_dropped = 0;
}

}  // namespace bs
