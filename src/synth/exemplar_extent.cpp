#include "synth/exemplar_extent.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "synth/support_analysis.hpp"

namespace bs::synth {
namespace {

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

float cross(glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

std::vector<glm::vec2> convex_hull(std::vector<glm::vec2> p) {
  std::sort(p.begin(), p.end(), [](glm::vec2 a, glm::vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  // Andrew's monotone chain.
  std::vector<glm::vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

float segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float dd = glm::dot(d, d);
  const float t = dd > 0.0f ? std::clamp(glm::dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

struct Line {
  std::vector<glm::vec2> p;
  glm::vec2 lo, hi;  // bounding box
};

float line_distance(glm::vec2 q, const Line& l) {
  if (l.p.size() == 1) return glm::length(q - l.p[0]);
  float best = std::numeric_limits<float>::max();
  for (std::size_t i = 1; i < l.p.size(); ++i) best = std::min(best, segment_distance(q, l.p[i - 1], l.p[i]));
  return best;
}

// Proper crossing of two polylines (touching end points do not count).
bool lines_cross(const Line& s, const Line& t) {
  if (s.hi.x < t.lo.x || t.hi.x < s.lo.x || s.hi.y < t.lo.y || t.hi.y < s.lo.y) return false;
  for (std::size_t i = 1; i < s.p.size(); ++i)
    for (std::size_t j = 1; j < t.p.size(); ++j) {
      const glm::vec2 a = s.p[i - 1], b = s.p[i], c = t.p[j - 1], d = t.p[j];
      const float o1 = cross(a, b, c), o2 = cross(a, b, d), o3 = cross(c, d, a), o4 = cross(c, d, b);
      if (o1 * o2 < 0.0f && o3 * o4 < 0.0f) return true;
    }
  return false;
}

glm::vec2 arc_midpoint(const std::vector<glm::vec2>& p) {
  float total = 0.0f;
  for (std::size_t i = 1; i < p.size(); ++i) total += glm::length(p[i] - p[i - 1]);
  float run = 0.0f;
  for (std::size_t i = 1; i < p.size(); ++i) {
    const float l = glm::length(p[i] - p[i - 1]);
    if (l > 0.0f && run + l >= 0.5f * total) return p[i - 1] + (0.5f * total - run) / l * (p[i] - p[i - 1]);
    run += l;
  }
  return p[0];
}

}  // namespace

bool ExemplarExtent::contains(glm::vec2 p) const {
  if (inside_hull(p)) return true;
  float d = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < hull.size(); ++i) d = std::min(d, segment_distance(p, hull[i], hull[(i + 1) % hull.size()]));
  return d <= pad;
}

bool ExemplarExtent::inside_hull(glm::vec2 p, float margin) const {
  const std::size_t n = hull.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec2 a = hull[i], b = hull[(i + 1) % n];
    const float len = glm::length(b - a);
    if (cross(a, b, p) < margin * len) return false;  // signed distance to the edge below margin
  }
  return true;
}

ExemplarExtent exemplar_extent(const std::vector<ExemplarStroke>& strokes, glm::vec2 frame_min, glm::vec2 frame_max) {
  ExemplarExtent e;
  std::vector<Line> lines;
  std::vector<glm::vec2> all;
  for (const auto& s : strokes) {
    Line l;
    for (const glm::vec2 p : s.points)
      if (finite(p)) l.p.push_back(p);
    if (l.p.empty()) continue;
    l.lo = l.hi = l.p[0];
    for (const glm::vec2 p : l.p) {
      l.lo = glm::min(l.lo, p);
      l.hi = glm::max(l.hi, p);
    }
    all.insert(all.end(), l.p.begin(), l.p.end());
    lines.push_back(std::move(l));
  }
  const bool lone_dot = lines.size() == 1 && [&] {
    ExemplarStroke s;
    s.points = lines[0].p;
    return describe_element(s).point_like;
  }();
  if (lines.empty() || lone_dot) {
    e.is_frame = true;
    e.hull = {frame_min, {frame_max.x, frame_min.y}, frame_max, {frame_min.x, frame_max.y}};
    e.area = std::max((frame_max.x - frame_min.x) * (frame_max.y - frame_min.y), 1e-12f);
    return e;
  }
  e.hull = convex_hull(all);
  if (lines.size() == 1) {
    for (std::size_t i = 1; i < lines[0].p.size(); ++i) e.spacing += glm::length(lines[0].p[i] - lines[0].p[i - 1]);
  } else {
    std::vector<float> apart, any;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const glm::vec2 c = arc_midpoint(lines[i].p);
      float best = std::numeric_limits<float>::max(), best_any = best;
      for (std::size_t j = 0; j < lines.size(); ++j) {
        if (j == i) continue;
        const float d = line_distance(c, lines[j]);
        best_any = std::min(best_any, d);
        if (d < best && !lines_cross(lines[i], lines[j])) best = d;
      }
      any.push_back(best_any);
      if (best < std::numeric_limits<float>::max()) apart.push_back(best);
    }
    std::vector<float>& d = apart.empty() ? any : apart;
    std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
    e.spacing = d[d.size() / 2];
  }
  e.pad = 0.5f * e.spacing;
  float area = 0.0f, perimeter = 0.0f;
  for (std::size_t i = 0; i < e.hull.size(); ++i) {
    const glm::vec2 a = e.hull[i], b = e.hull[(i + 1) % e.hull.size()];
    area += 0.5f * (a.x * b.y - a.y * b.x);
    perimeter += glm::length(b - a);
  }
  // A degenerate hull of 2 points walks its segment twice: the perimeter of a stadium.
  e.area = std::abs(area) + perimeter * e.pad + std::numbers::pi_v<float> * e.pad * e.pad;
  if (!(e.area > 0.0f)) {  // every point in one place: a dot drawn many times over
    e.is_frame = true;
    e.hull = {frame_min, {frame_max.x, frame_min.y}, frame_max, {frame_min.x, frame_max.y}};
    e.area = std::max((frame_max.x - frame_min.x) * (frame_max.y - frame_min.y), 1e-12f);
  }
  return e;
}

}  // namespace bs::synth
