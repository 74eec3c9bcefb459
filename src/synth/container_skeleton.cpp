#include "synth/container_skeleton.hpp"

#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace bs::synth {
namespace {

bool finite3(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

const std::vector<int> kNone;

}  // namespace

ContainerSkeleton::ContainerSkeleton(const std::vector<SkeletonSegment>& segments, int run) {
  for (const SkeletonSegment& s : segments) {
    if (!finite3(s.a) || !finite3(s.b) || !finite3(s.normal)) continue;
    if (!(s.ra > 0.0f) || !(s.rb > 0.0f) || !std::isfinite(s.ra) || !std::isfinite(s.rb)) continue;
    const float nl = glm::length(s.normal);
    if (!(nl > 1e-6f)) continue;
    Segment g;
    g.a = s.a;
    const glm::vec3 d = s.b - s.a;
    g.len3 = glm::length(d);
    // A segment shorter than a thousandth of its radius is a point (a painted dot).
    const float tiny = 1e-3f * std::min(s.ra, s.rb);
    if (g.len3 > tiny) g.u = d / g.len3; else g.len3 = 0.0f;
    g.a2 = {s.a.x, s.a.y};
    const glm::vec2 d2{d.x, d.y};
    g.len2 = glm::length(d2);
    if (g.len2 > tiny) g.u2 = d2 / g.len2; else g.len2 = 0.0f;
    g.ra = s.ra;
    g.rb = s.rb;
    g.normal = s.normal / nl;
    g.va = s.va;
    g.vb = s.vb;
    g.run = s.run;
    g.own = s.run == run;
    if (g.own) m_own.push_back(int(m_segments.size()));
    m_segments.push_back(g);
  }
  for (int i : m_own)
    for (int v : {m_segments[std::size_t(i)].va, m_segments[std::size_t(i)].vb})
      if (v >= 0) m_vertex_ids.push_back(v);
  std::sort(m_vertex_ids.begin(), m_vertex_ids.end());
  m_vertex_ids.erase(std::unique(m_vertex_ids.begin(), m_vertex_ids.end()), m_vertex_ids.end());
  m_incident.resize(m_vertex_ids.size());
  for (int i : m_own) {
    const Segment& g = m_segments[std::size_t(i)];
    for (int v : {g.va, g.vb}) {
      if (v < 0) continue;
      auto& list = m_incident[std::size_t(std::lower_bound(m_vertex_ids.begin(), m_vertex_ids.end(), v) - m_vertex_ids.begin())];
      if (list.empty() || list.back() != i) list.push_back(i);  // a point segment once
    }
  }
}

const std::vector<int>& ContainerSkeleton::incident(int v) const {
  auto it = std::lower_bound(m_vertex_ids.begin(), m_vertex_ids.end(), v);
  if (it == m_vertex_ids.end() || *it != v) return kNone;
  return m_incident[std::size_t(it - m_vertex_ids.begin())];
}

std::optional<ContainerSkeleton::PlaneFoot> ContainerSkeleton::nearest(glm::vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  std::optional<PlaneFoot> best;
  for (int i : m_own) {
    const Segment& g = m_segments[std::size_t(i)];
    const float t = g.len2 > 0.0f ? std::clamp(glm::dot(p - g.a2, g.u2), 0.0f, g.len2) : 0.0f;
    const glm::vec2 foot = g.point2(t);
    const glm::vec2 d = p - foot;
    const float h = glm::length(d);
    const float r = g.radius_at2(t);
    const float level = 1.0f - h / r;
    if (best && level <= best->level) continue;
    PlaneFoot f;
    f.segment = i;
    f.t = t;
    f.foot = foot;
    f.h = h;
    f.radius = r;
    f.level = level;
    if (h > 0.0f) {
      f.gradient = -(d / h) / r;
      // The radius grows along the segment where the foot is interior: deeper there.
      if (g.len2 > 0.0f && t > 0.0f && t < g.len2) f.gradient += (h / (r * r)) * ((g.rb - g.ra) / g.len2) * g.u2;
    }
    best = f;
  }
  return best;
}

float ContainerSkeleton::level(glm::vec2 p) const {
  const auto f = nearest(p);
  return f ? f->level : -std::numeric_limits<float>::infinity();
}

std::optional<ContainerSkeleton::Home> ContainerSkeleton::home(glm::vec3 p, int run) const {
  if (!finite3(p)) return std::nullopt;
  if (run >= 0 && std::none_of(m_segments.begin(), m_segments.end(), [&](const Segment& g) { return g.run == run; }))
    run = -1;
  std::optional<Home> best;
  float best_rel = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < m_segments.size(); ++i) {
    const Segment& g = m_segments[i];
    if (run >= 0 && g.run != run) continue;
    const float t = g.len3 > 0.0f ? std::clamp(glm::dot(p - g.a, g.u), 0.0f, g.len3) : 0.0f;
    const glm::vec3 foot = g.a + t * g.u;
    const float r = g.len3 > 0.0f ? g.ra + (g.rb - g.ra) * (t / g.len3) : std::max(g.ra, g.rb);
    const glm::vec3 d = p - foot;
    const float rel = glm::length(d) / r;
    if (rel >= best_rel) continue;
    best_rel = rel;
    Home h;
    h.segment = int(i);
    h.foot = foot;
    h.radius = r;
    h.depth = glm::dot(d, g.normal);
    const glm::vec3 lateral = d - h.depth * g.normal;
    h.h = glm::length(lateral);
    h.side = glm::dot(glm::cross(g.u, lateral), g.normal) >= 0.0f ? 1 : -1;
    h.direction = g.u;
    h.own = g.own;
    best = h;
  }
  return best;
}

}  // namespace bs::synth
