#include "derive/container_cross_section.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <glm/geometric.hpp>

#include "implicit/scalis_kernel.hpp"
#include "sketch/region_raster.hpp"
#include "sketch/region_to_skeleton.hpp"

namespace bs {
namespace {

struct Section {
  const Field& field;
  const CrossSectionFrame& frame;
  bool inside(glm::vec2 p) const {
    const float v = field.value(frame.to_world(p.x, p.y));
    return std::isfinite(v) && v > float(scalis::kIso);
  }
  // Distance from p (inside) along unit dir to the iso crossing, searched up to `reach`;
  // negative when still inside there.
  float crossing(glm::vec2 p, glm::vec2 dir, float reach) const {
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
    for (int it = 0; it < 10; ++it) {  // to a thousandth of the search step
      const float m = 0.5f * (lo + hi);
      (inside(p + dir * m) ? lo : hi) = m;
    }
    return 0.5f * (lo + hi);
  }
};

// Neighbours of each point (all of them) over the valid segments.
std::vector<std::vector<std::uint32_t>> neighbours(const Skeleton2D& sk) {
  std::vector<std::vector<std::uint32_t>> nb(sk.points.size());
  for (const auto& s : sk.segments) {
    if (s[0] >= sk.points.size() || s[1] >= sk.points.size() || s[0] == s[1]) continue;
    nb[s[0]].push_back(s[1]);
    nb[s[1]].push_back(s[0]);
  }
  return nb;
}

void centre_on_field(Skeleton2D& sk, const Section& section) {
  const auto nb = neighbours(sk);
  const std::vector<glm::vec2> before = sk.points;  // directions from unmoved neighbours
  for (std::size_t i = 0; i < sk.points.size(); ++i) {
    if (nb[i].size() != 2) continue;
    const glm::vec2 t = before[nb[i][1]] - before[nb[i][0]];
    const float len = glm::length(t);
    const float r = sk.radii[i];
    if (!(len > 0.0f) || !(r > 0.0f) || !std::isfinite(r) || !section.inside(before[i])) continue;
    const glm::vec2 nrm(-t.y / len, t.x / len);
    const float a = section.crossing(before[i], nrm, 2.0f * r);
    const float b = section.crossing(before[i], -nrm, 2.0f * r);
    if (a < 0.0f || b < 0.0f) continue;
    const float width = 0.5f * (a + b);
    if (std::abs(width - r) > kCrossSectionMaxRadiusChange * r) continue;
    sk.points[i] = before[i] + nrm * (0.5f * (a - b));
    sk.radii[i] = width;
  }
}

// Splits every segment longer than its mean radius into pieces at most that long (new
// vertices interpolated), so that centring can follow a bend the raster's medial axis
// straightened.
void subdivide(Skeleton2D& sk) {
  std::vector<std::array<std::uint32_t, 2>> out;
  const std::size_t n = sk.points.size();
  for (const auto& s : sk.segments) {
    if (s[0] >= n || s[1] >= n) continue;
    const glm::vec2 a = sk.points[s[0]], b = sk.points[s[1]];
    const float ra = sk.radii[s[0]], rb = sk.radii[s[1]];
    const float r = 0.5f * (ra + rb);
    const int pieces = r > 0.0f ? std::clamp(int(std::ceil(glm::length(b - a) / r)), 1, 1024) : 1;
    std::uint32_t prev = s[0];
    for (int k = 1; k < pieces; ++k) {
      const float t = float(k) / float(pieces);
      sk.points.push_back(a + t * (b - a));
      sk.radii.push_back(ra + t * (rb - ra));
      const auto cur = std::uint32_t(sk.points.size() - 1);
      out.push_back({prev, cur});
      prev = cur;
    }
    out.push_back({prev, s[1]});
  }
  sk.segments = std::move(out);
}

// Douglas-Peucker on (position, radius) of each chain of degree-2 vertices between two
// other vertices (see the header): the chain's ends stay, and of the rest the vertex
// farthest from the chord is kept, recursively, while beyond the tolerance.
void keep_needed(const Skeleton2D& sk, const std::vector<std::uint32_t>& chain, std::size_t lo, std::size_t hi,
                 std::vector<char>& keep) {
  if (hi <= lo + 1) return;
  const glm::vec2 pa = sk.points[chain[lo]], pb = sk.points[chain[hi]];
  const float ra = sk.radii[chain[lo]], rb = sk.radii[chain[hi]];
  const glm::vec2 d = pb - pa;
  const float len2 = glm::dot(d, d);
  std::size_t worst = lo;
  float worst_excess = 0.0f;
  for (std::size_t k = lo + 1; k < hi; ++k) {
    const glm::vec2 p = sk.points[chain[k]];
    const float t = len2 > 0.0f ? std::clamp(glm::dot(p - pa, d) / len2, 0.0f, 1.0f) : 0.0f;
    const float r = sk.radii[chain[k]];
    const float tol = kCrossSectionCollinear * r;
    const float excess = std::max(glm::length(p - (pa + t * d)), std::abs(r - (ra + t * (rb - ra)))) - tol;
    if (excess > worst_excess) {
      worst_excess = excess;
      worst = k;
    }
  }
  if (worst == lo) return;
  keep[chain[worst]] = 1;
  keep_needed(sk, chain, lo, worst, keep);
  keep_needed(sk, chain, worst, hi, keep);
}

void simplify_chains(Skeleton2D& sk) {
  const std::size_t n = sk.points.size();
  const auto nb = neighbours(sk);
  std::vector<char> keep(n, 0), visited(n, 0);
  for (std::size_t i = 0; i < n; ++i) keep[i] = nb[i].size() != 2;
  // Chains from every kept vertex along each of its edges; then loops of degree-2
  // vertices only (a ring), from their lowest vertex.
  auto walk = [&](std::uint32_t start, std::uint32_t next) {
    std::vector<std::uint32_t> chain{start};
    std::uint32_t prev = start, cur = next;
    while (true) {
      chain.push_back(cur);
      if (keep[cur] || cur == start) break;
      visited[cur] = 1;
      const std::uint32_t nxt = nb[cur][0] == prev ? nb[cur][1] : nb[cur][0];
      prev = cur;
      cur = nxt;
    }
    keep_needed(sk, chain, 0, chain.size() - 1, keep);
  };
  for (std::uint32_t i = 0; i < n; ++i)
    if (keep[i])
      for (std::uint32_t j : nb[i])
        if (!keep[j] && !visited[j]) walk(i, j);
  for (std::uint32_t i = 0; i < n; ++i)
    if (!keep[i] && !visited[i]) {
      keep[i] = 1;  // a ring: keep one vertex, simplify from it both ways round
      walk(i, nb[i][0]);
    }
  // Rebuild: kept vertices, each joined to the next kept one along its chains.
  std::vector<std::uint32_t> index(n, 0);
  Skeleton2D out;
  out.component_count = sk.component_count;
  for (std::uint32_t i = 0; i < n; ++i)
    if (keep[i]) {
      index[i] = std::uint32_t(out.points.size());
      out.points.push_back(sk.points[i]);
      out.radii.push_back(sk.radii[i]);
    }
  std::vector<std::array<std::uint32_t, 2>> seen;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!keep[i]) continue;
    for (std::uint32_t j : nb[i]) {
      std::uint32_t prev = i, cur = j;
      while (!keep[cur]) {
        const std::uint32_t nxt = nb[cur][0] == prev ? nb[cur][1] : nb[cur][0];
        prev = cur;
        cur = nxt;
      }
      const std::array<std::uint32_t, 2> e{std::min(index[i], index[cur]), std::max(index[i], index[cur])};
      if (e[0] == e[1] || std::find(seen.begin(), seen.end(), e) != seen.end()) continue;
      seen.push_back(e);
      out.segments.push_back(e);
    }
  }
  sk = std::move(out);
}

}  // namespace

std::optional<Skeleton2D> cross_section_skeleton(const Field& field, const CrossSectionFrame& frame, glm::vec3 lo,
                                                 glm::vec3 hi, float cell, const JobControl& control) {
  const glm::vec2 size{hi.x - lo.x, hi.y - lo.y};
  if (!(size.x > 0.0f && size.y > 0.0f) || !std::isfinite(size.x) || !std::isfinite(size.y) ||
      !(cell > 0.0f) || !std::isfinite(cell))
    return Skeleton2D{};
  RegionGrid g;
  g.cell = std::max(cell, std::sqrt(size.x * size.y / float(kCrossSectionMaxCells)));
  g.w = int(std::ceil(size.x / g.cell)) + 2;
  g.h = int(std::ceil(size.y / g.cell)) + 2;
  g.origin = glm::vec2(lo.x, lo.y) - glm::vec2(g.cell);
  g.inside.assign(std::size_t(g.w) * std::size_t(g.h), 0);
  const Section section{field, frame};
  for (int j = 1; j + 1 < g.h; ++j) {
    if (control.cancelled()) return std::nullopt;
    for (int i = 1; i + 1 < g.w; ++i)
      g.inside[std::size_t(j) * std::size_t(g.w) + std::size_t(i)] = section.inside(g.cell_center(i, j));
  }
  RegionToSkeletonSettings st;
  st.control = control;
  // Keep the vertices a curve needs (the default 0.15 r chords cut a bend's axis by that
  // much); centring then puts each on the axis and drop_collinear thins straight runs.
  st.graph.tolerance = kCrossSectionChordTolerance;
  st.graph.min_tolerance = 0.25f;
  auto sk = grid_to_skeleton(g, st);
  if (!sk) return std::nullopt;
  subdivide(*sk);
  centre_on_field(*sk, section);
  simplify_chains(*sk);
  return sk;
}

}  // namespace bs
