#include "sketch/stroke_path.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace bs {
namespace {

struct RawPoint {
  glm::vec2 pos;
  float pressure;
};

bool finite(glm::vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// Arc-length resampling of a polyline with per-point pressure. Keeps the first and last
// point exactly.
std::vector<RawPoint> resample(const std::vector<RawPoint>& in, float spacing) {
  std::vector<RawPoint> out;
  if (in.empty()) return out;
  out.push_back(in.front());
  float carried = 0.0f;  // arc length walked since the last emitted point
  for (std::size_t i = 1; i < in.size(); ++i) {
    const glm::vec2 a = in[i - 1].pos;
    const glm::vec2 b = in[i].pos;
    const float seg = glm::distance(a, b);
    if (seg <= 0.0f) continue;
    float t = spacing - carried;  // distance along this segment of the next point
    while (t <= seg) {
      const float f = t / seg;
      out.push_back({a + (b - a) * f, in[i - 1].pressure + (in[i].pressure - in[i - 1].pressure) * f});
      t += spacing;
    }
    carried = seg - (t - spacing);
  }
  // The tail: the exact last sample, merged with the previous point when very close.
  const RawPoint last = in.back();
  if (out.size() > 1 && glm::distance(out.back().pos, last.pos) < 0.35f * spacing)
    out.back() = last;
  else if (glm::distance(out.back().pos, last.pos) > 0.0f)
    out.push_back(last);
  return out;
}

void smooth(std::vector<RawPoint>& p, const StrokePathSettings& s) {
  if (p.size() < 3) return;
  std::vector<RawPoint> tmp(p.size());
  auto step = [&](float w) {
    tmp.front() = p.front();
    tmp.back() = p.back();
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      const glm::vec2 lap = 0.5f * (p[i - 1].pos + p[i + 1].pos) - p[i].pos;
      const float lap_p = 0.5f * (p[i - 1].pressure + p[i + 1].pressure) - p[i].pressure;
      tmp[i] = {p[i].pos + w * lap, p[i].pressure + w * lap_p};
    }
    p.swap(tmp);
  };
  for (int k = 0; k < s.smoothing_iterations; ++k) {
    step(s.smoothing_lambda);
    step(s.smoothing_mu);
  }
  for (auto& q : p) q.pressure = std::clamp(q.pressure, 0.0f, 1.0f);
}

}  // namespace

float pressure_to_width_px(float pressure, float max_width_px, const StrokePathSettings& s) {
  const float p = std::isfinite(pressure) ? std::clamp(pressure, 0.0f, 1.0f) : 1.0f;
  const float w_min = std::max(s.min_width_px, 0.0f);
  const float w_max = std::isfinite(max_width_px) ? std::max(max_width_px, w_min) : w_min;
  const float gamma = (std::isfinite(s.pressure_gamma) && s.pressure_gamma > 0.0f) ? s.pressure_gamma : 1.0f;
  return w_min + (w_max - w_min) * std::pow(p, gamma);
}

StrokePath process_stroke(const Stroke& stroke, const StrokePathSettings& settings) {
  StrokePath path;
  const glm::vec2 view = settings.view_px;
  if (!finite(view) || view.x <= 0.0f || view.y <= 0.0f) return path;
  const float spacing =
      (std::isfinite(settings.spacing_px) && settings.spacing_px > 0.05f) ? settings.spacing_px : 2.0f;

  std::vector<RawPoint> raw;
  raw.reserve(stroke.samples.size());
  for (const StrokeSample& s : stroke.samples) {
    if (!finite(s.pos) || !std::isfinite(s.pressure)) continue;
    const RawPoint q{s.pos * view, std::clamp(s.pressure, 0.0f, 1.0f)};
    if (!finite(q.pos)) continue;
    if (!raw.empty() && glm::distance(raw.back().pos, q.pos) < 1e-3f) {
      // A pen often repeats its position while the pressure settles: keep the latest.
      raw.back().pressure = std::max(raw.back().pressure, q.pressure);
      continue;
    }
    raw.push_back(q);
  }
  if (raw.empty()) return path;

  const float max_width = stroke.width * view.y;
  auto width_at = [&](float pressure) { return pressure_to_width_px(pressure, max_width, settings); };

  float raw_length = 0.0f;
  float max_pressure = 0.0f;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (i > 0) raw_length += glm::distance(raw[i - 1].pos, raw[i].pos);
    max_pressure = std::max(max_pressure, raw[i].pressure);
  }
  // A tap, or a stroke shorter than the spacing, is a dot at its centroid.
  if (raw.size() == 1 || raw_length < 0.5f * spacing) {
    glm::vec2 c{0.0f};
    for (const RawPoint& q : raw) c += q.pos;
    c /= float(raw.size());
    path.points.push_back({c, 0.5f * width_at(max_pressure), 0.0f});
    return path;
  }

  std::vector<RawPoint> pts = resample(raw, spacing);
  smooth(pts, settings);
  pts = resample(pts, spacing);

  path.points.resize(pts.size());
  float arc = 0.0f;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i > 0) arc += glm::distance(pts[i - 1].pos, pts[i].pos);
    path.points[i] = {pts[i].pos, 0.5f * width_at(pts[i].pressure), arc};
  }
  path.length = arc;

  const float taper = std::min(std::max(settings.taper_px, 0.0f), arc / 3.0f);
  if (taper > 0.0f) {
    const float start = std::clamp(settings.taper_start, 0.0f, 1.0f);
    const float min_half = 0.5f * std::max(settings.min_width_px, 0.0f);
    for (StrokePoint& p : path.points) {
      if (p.arc >= taper) break;
      const float t = p.arc / taper;
      const float f = start + (1.0f - start) * (t * t * (3.0f - 2.0f * t));
      p.half_width = std::max(p.half_width * f, std::min(min_half, p.half_width));
    }
  }
  return path;
}

StrokePath polyline_path(const std::vector<glm::vec2>& points_px, float width_px) {
  StrokePath path;
  const float half = (std::isfinite(width_px) && width_px > 0.0f) ? 0.5f * width_px : 0.5f;
  for (const glm::vec2& p : points_px) {
    if (!finite(p)) continue;
    if (!path.points.empty() && glm::distance(path.points.back().pos, p) < 1e-3f) continue;
    const float arc = path.points.empty() ? 0.0f : path.points.back().arc + glm::distance(path.points.back().pos, p);
    path.points.push_back({p, half, arc});
  }
  path.length = path.points.empty() ? 0.0f : path.points.back().arc;
  return path;
}

}  // namespace bs
