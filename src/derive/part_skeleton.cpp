#include "derive/part_skeleton.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

#include <glm/geometric.hpp>

#include "implicit/scalis_kernel.hpp"

namespace bs {

LocalRegion::LocalRegion(const BrushRegion& region, glm::vec2 centre, float reach) {
  for (const BrushStamp& s : region.stamps()) {
    const glm::vec2 d = s.center - centre;
    const float m = reach + s.radius;
    if (d.x * d.x + d.y * d.y <= m * m) m_stamps.push_back(s);
  }
}

bool LocalRegion::inside(glm::vec2 q) const {
  for (std::size_t i = m_stamps.size(); i-- > 0;) {
    const glm::vec2 d = q - m_stamps[i].center;
    if (d.x * d.x + d.y * d.y <= m_stamps[i].radius * m_stamps[i].radius) return !m_stamps[i].erase;
  }
  return false;
}

float LocalRegion::boundary(glm::vec2 p, glm::vec2 dir, float reach) const {
  float lo = 0.0f, hi = -1.0f;
  for (int k = 1; k <= 12; ++k) {
    const float s = reach * float(k) / 12.0f;
    if (!inside(p + dir * s)) {
      hi = s;
      break;
    }
    lo = s;
  }
  if (hi < 0.0f) return -1.0f;
  for (int it = 0; it < 24; ++it) {
    const float m = 0.5f * (lo + hi);
    (inside(p + dir * m) ? lo : hi) = m;
  }
  return 0.5f * (lo + hi);
}

float LocalRegion::first_inside(glm::vec2 p, glm::vec2 dir, float reach) const {
  float lo = 0.0f, hi = -1.0f;
  for (int k = 1; k <= 64; ++k) {
    const float s = reach * float(k) / 64.0f;
    if (inside(p + dir * s)) {
      hi = s;
      break;
    }
    lo = s;
  }
  if (hi < 0.0f) return -1.0f;
  for (int it = 0; it < 24; ++it) {
    const float m = 0.5f * (lo + hi);
    (inside(p + dir * m) ? hi : lo) = m;
  }
  return 0.5f * (lo + hi);
}

namespace {

struct Adjacency {
  std::vector<int> degree;
  std::vector<std::array<std::uint32_t, 2>> nb;  // the first two neighbours
};

Adjacency adjacency(const Skeleton2D& sk) {
  Adjacency a;
  const std::size_t n = sk.points.size();
  a.degree.assign(n, 0);
  a.nb.assign(n, {0, 0});
  for (const auto& s : sk.segments) {
    if (s[0] >= n || s[1] >= n || s[0] == s[1]) continue;
    if (a.degree[s[0]] < 2) a.nb[s[0]][std::size_t(a.degree[s[0]])] = s[1];
    if (a.degree[s[1]] < 2) a.nb[s[1]][std::size_t(a.degree[s[1]])] = s[0];
    ++a.degree[s[0]];
    ++a.degree[s[1]];
  }
  return a;
}

// The band's cross-section through p across unit direction `along`, expected radius r:
// the offset of its middle along the normal and its half-width; false when p is outside
// or the section is no band's (see kCentreMaxRadiusChange).
bool cross_section(const BrushRegion& region, glm::vec2 p, glm::vec2 along, float r, glm::vec2& nrm,
                   float& offset, float& half_width) {
  if (!(r > 0.0f) || !std::isfinite(r)) return false;
  const LocalRegion local(region, p, 2.0f * r);
  if (!local.inside(p)) return false;
  nrm = glm::vec2(-along.y, along.x);
  const float a = local.boundary(p, nrm, 2.0f * r), b = local.boundary(p, -nrm, 2.0f * r);
  if (a < 0.0f || b < 0.0f) return false;
  half_width = 0.5f * (a + b);
  offset = 0.5f * (a - b);
  return std::abs(half_width - r) <= kCentreMaxRadiusChange * r;
}

// Step 1 (header); marks the vertices it centred.
void centre_vertices(Skeleton2D& sk, const BrushRegion& region, std::vector<char>& band) {
  const Adjacency adj = adjacency(sk);
  const std::vector<glm::vec2> before = sk.points;  // directions from unmoved neighbours
  for (std::size_t i = 0; i < sk.points.size(); ++i) {
    if (adj.degree[i] != 2) continue;
    const glm::vec2 t = before[adj.nb[i][1]] - before[adj.nb[i][0]];
    const float len = glm::length(t);
    if (!(len > 0.0f)) continue;
    glm::vec2 nrm;
    float offset, width;
    if (!cross_section(region, before[i], t / len, sk.radii[i], nrm, offset, width)) continue;
    sk.points[i] = before[i] + nrm * offset;
    sk.radii[i] = width;
    band[i] = 1;
  }
}

// Step 2; sag[s] is what is left of segment s's sag (the painted axis's offset from its
// midpoint), zero where its midpoint is no band cross-section.
void split_sagging_chords(Skeleton2D& sk, const BrushRegion& region, std::vector<char>& band,
                          std::vector<glm::vec2>& sag) {
  sag.assign(sk.segments.size(), glm::vec2(0.0f));
  std::deque<std::size_t> todo;
  for (std::size_t s = 0; s < sk.segments.size(); ++s) todo.push_back(s);
  while (!todo.empty()) {
    const std::size_t s = todo.front();
    todo.pop_front();
    const std::uint32_t a = sk.segments[s][0], b = sk.segments[s][1];
    if (a >= sk.points.size() || b >= sk.points.size() || a == b) continue;
    const glm::vec2 pa = sk.points[a], pb = sk.points[b];
    const float r = 0.5f * (sk.radii[a] + sk.radii[b]);
    const float len = glm::length(pb - pa);
    if (!(len >= kMinSplitRadii * r)) continue;
    const glm::vec2 m = 0.5f * (pa + pb);
    glm::vec2 nrm;
    float offset, width;
    if (!cross_section(region, m, (pb - pa) / len, r, nrm, offset, width)) continue;
    sag[s] = nrm * offset;
    if (std::abs(offset) <= kChordSagRadii * r) continue;
    sag[s] = glm::vec2(0.0f);
    const std::uint32_t c = std::uint32_t(sk.points.size());
    sk.points.push_back(m + nrm * offset);
    sk.radii.push_back(width);
    band.push_back(1);
    sk.segments[s] = {a, c};
    sk.segments.push_back({c, b});
    sag.push_back(glm::vec2(0.0f));
    todo.push_back(s);
    todo.push_back(sk.segments.size() - 1);
  }
}

// Steps 2 (the sag left) and 3, from the centred positions.
void offset_vertices(Skeleton2D& sk, const std::vector<char>& band, const std::vector<glm::vec2>& sag) {
  const Adjacency adj = adjacency(sk);
  const std::size_t n = sk.points.size();
  // A chord that sags by s at its middle is off the painted axis by 2 s / 3 on average:
  // each band vertex moves by 2/3 of the mean sag of its two chords.
  std::vector<glm::vec2> sag_sum(n, glm::vec2(0.0f));
  for (std::size_t s = 0; s < sk.segments.size(); ++s) {
    sag_sum[sk.segments[s][0]] += sag[s];
    sag_sum[sk.segments[s][1]] += sag[s];
  }
  const double shift = 1.0 / (2.0 * std::abs(scalis::infinite_segment_slope(1.0)));
  // The point about `length` along the chain from v through its neighbour `first`,
  // stopping at a junction or free end.
  auto walk = [&](std::uint32_t v, std::uint32_t first, float length) {
    std::uint32_t prev = v, cur = first;
    float acc = glm::length(sk.points[cur] - sk.points[prev]);
    for (std::size_t steps = 0; acc < length && adj.degree[cur] == 2 && steps < n; ++steps) {
      const std::uint32_t next = adj.nb[cur][0] == prev ? adj.nb[cur][1] : adj.nb[cur][0];
      if (next == v) break;  // around a closed loop
      prev = cur;
      cur = next;
      acc += glm::length(sk.points[cur] - sk.points[prev]);
    }
    return sk.points[cur];
  };
  std::vector<glm::vec2> moved = sk.points;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (adj.degree[v] != 2 || !band[v]) continue;
    moved[v] += sag_sum[v] * (1.0f / 3.0f);
    const float r = sk.radii[v];
    const glm::vec2 p = walk(v, adj.nb[v][0], r), q = walk(v, adj.nb[v][1], r), c = sk.points[v];
    const glm::vec2 u = c - p, w = q - p;
    const float twice_area = std::abs(u.x * w.y - u.y * w.x);
    const float lu = glm::length(u), lv = glm::length(q - c), lw = glm::length(w);
    if (!(lu > 0.0f && lv > 0.0f && lw > 0.0f) || !(twice_area > 0.0f)) continue;
    const float k = 2.0f * twice_area / (lu * lv * lw);  // 1 / circumradius
    const glm::vec2 in = 0.5f * (p + q) - c;
    if (!(glm::dot(in, in) > 0.0f)) continue;
    const float kc = std::min(k, kMaxCurvatureRadius / r);
    moved[v] -= glm::normalize(in) * float(shift * double(kc) * double(r) * double(r));
  }
  sk.points = std::move(moved);
}

}  // namespace

void fit_part_skeleton(Skeleton2D& sk, const BrushRegion& region) {
  std::vector<char> band(sk.points.size(), 0);
  std::vector<glm::vec2> sag;
  centre_vertices(sk, region, band);
  split_sagging_chords(sk, region, band, sag);
  offset_vertices(sk, band, sag);
}

}  // namespace bs
