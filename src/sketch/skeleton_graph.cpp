#include "sketch/skeleton_graph.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include <glm/geometric.hpp>

namespace bs {

namespace {

constexpr uint32_t kNone = 0xffffffffu;
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kOpposite[8] = {4, 5, 6, 7, 0, 1, 2, 3};

float arc_length(const std::vector<glm::vec2>& p) {
  float l = 0.0f;
  for (std::size_t i = 1; i < p.size(); ++i) l += glm::length(p[i] - p[i - 1]);
  return l;
}

void reverse_branch(SkeletonGraph::Branch& b) {
  std::reverse(b.points.begin(), b.points.end());
  std::reverse(b.radii.begin(), b.radii.end());
  std::swap(b.a, b.b);
}

}  // namespace

std::vector<int> SkeletonGraph::degrees() const {
  std::vector<int> d(nodes.size(), 0);
  for (const Branch& b : branches) {
    if (!b.alive) continue;
    ++d[b.a];
    ++d[b.b];
  }
  return d;
}

SkeletonGraph build_skeleton_graph(std::span<const uint8_t> skeleton, std::span<const float> radius,
                                   int w, int h) {
  SkeletonGraph g;
  if (w <= 0 || h <= 0 || skeleton.size() < std::size_t(w) * h || radius.size() < std::size_t(w) * h)
    return g;
  const std::size_t n = std::size_t(w) * h;
  auto on = [&](int i, int j) { return i >= 0 && j >= 0 && i < w && j < h && skeleton[std::size_t(j) * w + i] != 0; };

  // m-adjacency as a bit mask of directions per cell.
  std::vector<uint8_t> adj(n, 0);
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      if (!on(i, j)) continue;
      uint8_t m = 0;
      for (int d = 0; d < 8; ++d) {
        if (!on(i + kDx[d], j + kDy[d])) continue;
        if ((d & 1) && (on(i + kDx[d], j) || on(i, j + kDy[d]))) continue;
        m |= uint8_t(1u << d);
      }
      adj[std::size_t(j) * w + i] = m;
    }
  auto degree = [&](std::size_t k) { return std::popcount(unsigned(adj[k])); };
  auto step = [&](std::size_t k, int d) {
    return std::size_t(std::ptrdiff_t(k) + std::ptrdiff_t(kDy[d]) * w + kDx[d]);
  };
  auto cell_pos = [&](std::size_t k) { return glm::vec2(float(k % std::size_t(w)), float(k / std::size_t(w))); };

  // Nodes: junction clusters, ends, isolated cells.
  std::vector<uint32_t> node_of(n, kNone);
  std::vector<std::size_t> rep;  // node -> representative cell
  for (std::size_t k = 0; k < n; ++k) {
    if (!skeleton[k] || node_of[k] != kNone) continue;
    const int dk = degree(k);
    if (dk == 2) continue;
    const uint32_t id = uint32_t(rep.size());
    rep.push_back(k);
    node_of[k] = id;
    if (dk < 3) continue;
    std::vector<std::size_t> stack{k};
    while (!stack.empty()) {
      const std::size_t c = stack.back();
      stack.pop_back();
      if (radius[c] > radius[rep[id]]) rep[id] = c;
      for (int d = 0; d < 8; ++d) {
        if (!(adj[c] >> d & 1)) continue;
        const std::size_t q = step(c, d);
        if (node_of[q] != kNone || degree(q) < 3) continue;
        node_of[q] = id;
        stack.push_back(q);
      }
    }
  }
  for (std::size_t r : rep) g.nodes.push_back({cell_pos(r), radius[r], true});

  std::vector<uint8_t> used(n, 0);  // directions already traced
  auto trace = [&](std::size_t from, int d, SkeletonGraph::Branch& br) {
    std::size_t prev = from, cur = step(from, d);
    used[prev] |= uint8_t(1u << d);
    used[cur] |= uint8_t(1u << kOpposite[d]);
    while (node_of[cur] == kNone) {
      br.points.push_back(cell_pos(cur));
      br.radii.push_back(radius[cur]);
      int next = -1;
      for (int e = 0; e < 8; ++e)
        if ((adj[cur] >> e & 1) && !(used[cur] >> e & 1)) {
          next = e;
          break;
        }
      if (next < 0) break;  // back at the start of a closed chain
      prev = cur;
      cur = step(cur, next);
      used[prev] |= uint8_t(1u << next);
      used[cur] |= uint8_t(1u << kOpposite[next]);
    }
    return cur;
  };

  for (std::size_t k = 0; k < n; ++k) {
    if (!skeleton[k] || node_of[k] == kNone) continue;
    const uint32_t a = node_of[k];
    for (int d = 0; d < 8; ++d) {
      if (!(adj[k] >> d & 1) || (used[k] >> d & 1)) continue;
      const std::size_t q = step(k, d);
      if (node_of[q] == a) continue;  // inside one junction cluster
      SkeletonGraph::Branch br;
      br.a = a;
      br.points.push_back(cell_pos(rep[a]));
      br.radii.push_back(radius[rep[a]]);
      if (k != rep[a]) {
        br.points.push_back(cell_pos(k));
        br.radii.push_back(radius[k]);
      }
      const std::size_t end = trace(k, d, br);
      br.b = node_of[end];
      if (br.b == kNone) continue;  // cannot happen: chains from a node end at a node
      if (end != rep[br.b]) {
        br.points.push_back(cell_pos(end));
        br.radii.push_back(radius[end]);
      }
      br.points.push_back(cell_pos(rep[br.b]));
      br.radii.push_back(radius[rep[br.b]]);
      g.branches.push_back(std::move(br));
    }
  }

  // Closed chains of degree-2 cells (no node on them): a node of their own at the first
  // cell in scan order, which keeps the result deterministic.
  for (std::size_t k = 0; k < n; ++k) {
    if (!skeleton[k] || node_of[k] != kNone || used[k]) continue;
    SkeletonGraph::Branch br;
    const uint32_t id = uint32_t(g.nodes.size());
    node_of[k] = id;
    g.nodes.push_back({cell_pos(k), radius[k], true});
    br.a = br.b = id;
    br.points.push_back(cell_pos(k));
    br.radii.push_back(radius[k]);
    int d0 = std::countr_zero(unsigned(adj[k]));
    trace(k, d0, br);
    br.points.push_back(cell_pos(k));
    br.radii.push_back(radius[k]);
    g.branches.push_back(std::move(br));
  }
  return g;
}

namespace {

// Joins the two branches at a node of degree 2; returns whether anything changed.
bool merge_degree_two(SkeletonGraph& g) {
  bool changed = false;
  std::vector<int> deg = g.degrees();
  std::vector<std::vector<uint32_t>> at(g.nodes.size());
  for (uint32_t e = 0; e < g.branches.size(); ++e) {
    const auto& b = g.branches[e];
    if (!b.alive) continue;
    at[b.a].push_back(e);
    if (b.b != b.a) at[b.b].push_back(e);
  }
  for (uint32_t v = 0; v < g.nodes.size(); ++v) {
    if (!g.nodes[v].alive || deg[v] != 2) continue;
    std::vector<uint32_t> es;
    for (uint32_t e : at[v])
      if (g.branches[e].alive) es.push_back(e);
    if (es.size() != 2) continue;  // a loop through v alone: nothing to merge
    auto& e1 = g.branches[es[0]];
    auto& e2 = g.branches[es[1]];
    if (e1.b != v) reverse_branch(e1);
    if (e2.a != v) reverse_branch(e2);
    if (e1.b != v || e2.a != v) continue;
    e1.points.insert(e1.points.end(), e2.points.begin() + 1, e2.points.end());
    e1.radii.insert(e1.radii.end(), e2.radii.begin() + 1, e2.radii.end());
    e1.b = e2.b;
    e2.alive = false;
    g.nodes[v].alive = false;
    // Keep the bookkeeping valid for the rest of this pass.
    const uint32_t other = e1.b;
    auto& lst = at[other];
    std::replace(lst.begin(), lst.end(), es[1], es[0]);
    if (other == e1.a) {
      // e1 became a loop on one node; its degree there stays 2 (counted twice).
      lst.erase(std::unique(lst.begin(), lst.end()), lst.end());
    }
    changed = true;
  }
  return changed;
}

// The branch's end at node `end` (0 = front / node a, 1 = back / node b) trimmed while
// its end disc is nested in the disc of a vertex further in.
void trim_end(SkeletonGraph::Branch& b, bool back, float tol, float window) {
  if (back) reverse_branch(b);
  std::size_t cut = 0;
  const std::size_t n = b.points.size();
  while (n - cut > 2) {
    const glm::vec2 p = b.points[cut];
    const float r = b.radii[cut];
    bool nested = false;
    for (std::size_t i = cut + 1; i < n; ++i) {
      const float d = glm::length(b.points[i] - p);
      if (d > window) break;
      if (r + d <= b.radii[i] + tol) {
        nested = true;
        break;
      }
    }
    if (!nested) break;
    ++cut;
  }
  if (cut > 0) {
    b.points.erase(b.points.begin(), b.points.begin() + std::ptrdiff_t(cut));
    b.radii.erase(b.radii.begin(), b.radii.begin() + std::ptrdiff_t(cut));
  }
  if (back) reverse_branch(b);
}

// The free end of branch b (front when !back) loses its corner tail, if it has one (see
// the header); returns whether it did. The tail beyond vertex j is judged against the
// disc at j and the branch's direction there (the chord from the vertex r_j further in).
bool cut_corner_tail(SkeletonGraph::Branch& b, bool back, const SkeletonGraphSettings& s) {
  if (back) reverse_branch(b);
  const std::size_t n = b.points.size();
  std::size_t cut = 0;
  float arc = 0.0f;
  for (std::size_t j = 1; j + 1 < n; ++j) {
    arc += glm::length(b.points[j] - b.points[j - 1]);
    const float rj = b.radii[j];
    if (arc > s.corner_window * rj) break;
    std::size_t m = j;
    float back_len = 0.0f;
    while (m + 1 < n && back_len < rj) {
      back_len += glm::length(b.points[m + 1] - b.points[m]);
      ++m;
    }
    const glm::vec2 chord = b.points[j] - b.points[m];
    if (!(glm::dot(chord, chord) > 0.0f)) continue;
    const glm::vec2 u = glm::normalize(chord);
    float ahead = -1e30f, reach = -1e30f;
    for (std::size_t k = 0; k < j; ++k) {
      const glm::vec2 d = b.points[k] - b.points[j];
      ahead = std::max(ahead, glm::dot(d, u) + b.radii[k]);
      reach = std::max(reach, glm::length(d) + b.radii[k]);
    }
    const float excess = reach - rj, forward = ahead - rj;
    if (excess < s.prune_fraction * rj && forward <= s.corner_side_ratio * excess &&
        forward <= s.corner_forward_tolerance * rj)
      cut = j;
  }
  if (cut > 0) {
    b.points.erase(b.points.begin(), b.points.begin() + std::ptrdiff_t(cut));
    b.radii.erase(b.radii.begin(), b.radii.begin() + std::ptrdiff_t(cut));
  }
  if (back) reverse_branch(b);
  return cut > 0;
}

// Corner tails of every free end; returns whether any was cut.
bool cut_corner_tails(SkeletonGraph& g, const SkeletonGraphSettings& s) {
  const std::vector<int> deg = g.degrees();
  bool changed = false;
  for (auto& b : g.branches) {
    if (!b.alive || b.a == b.b) continue;
    for (int end = 0; end < 2; ++end) {
      const uint32_t v = end == 0 ? b.a : b.b;
      if (deg[v] != 1 || !cut_corner_tail(b, end == 1, s)) continue;
      changed = true;
      g.nodes[v].pos = end == 0 ? b.points.front() : b.points.back();
      g.nodes[v].radius = end == 0 ? b.radii.front() : b.radii.back();
    }
  }
  return changed;
}

}  // namespace

void prune_skeleton_graph(SkeletonGraph& g, const SkeletonGraphSettings& s) {
  merge_degree_two(g);
  for (int pass = 0; pass < 1000; ++pass) {
    const std::vector<int> deg = g.degrees();
    std::vector<uint32_t> doomed;
    for (uint32_t e = 0; e < g.branches.size(); ++e) {
      const auto& b = g.branches[e];
      if (!b.alive || b.a == b.b) continue;
      const bool free_a = deg[b.a] == 1, free_b = deg[b.b] == 1;
      if (free_a == free_b) continue;
      const uint32_t j = free_a ? b.b : b.a;
      if (deg[j] < 3) continue;
      const glm::vec2 pj = g.nodes[j].pos;
      const float rj = g.nodes[j].radius;
      float reach = 0.0f;
      for (std::size_t i = 0; i < b.points.size(); ++i)
        reach = std::max(reach, glm::length(b.points[i] - pj) + b.radii[i]);
      if (reach - rj < s.prune_fraction * rj) doomed.push_back(e);
    }
    for (uint32_t e : doomed) {
      auto& b = g.branches[e];
      b.alive = false;
      const uint32_t tip = deg[b.a] == 1 ? b.a : b.b;
      g.nodes[tip].alive = false;
    }
    const bool merged = merge_degree_two(g);
    // Only once no spur is left: a junction whose spurs all go is a free end whose
    // remaining tails are judged in the next step.
    const bool cut = doomed.empty() && !merged && cut_corner_tails(g, s);
    if (doomed.empty() && !merged && !cut) break;
  }

}

void trim_skeleton_ends(SkeletonGraph& g, const SkeletonGraphSettings& s) {
  std::vector<int> deg = g.degrees();
  for (auto& b : g.branches) {
    if (!b.alive || b.a == b.b) continue;
    if (deg[b.a] == 1) trim_end(b, false, s.trim_tolerance, s.trim_window);
    if (deg[b.b] == 1) trim_end(b, true, s.trim_tolerance, s.trim_window);
    if (deg[b.a] == 1) g.nodes[b.a].pos = b.points.front(), g.nodes[b.a].radius = b.radii.front();
    if (deg[b.b] == 1) g.nodes[b.b].pos = b.points.back(), g.nodes[b.b].radius = b.radii.back();
  }
  for (auto& b : g.branches) {
    if (!b.alive || b.a == b.b || deg[b.a] != 1 || deg[b.b] != 1) continue;
    const auto widest = std::size_t(std::max_element(b.radii.begin(), b.radii.end()) - b.radii.begin());
    if (arc_length(b.points) >= s.collapse_fraction * b.radii[widest]) continue;
    g.nodes[b.a].pos = b.points[widest];
    g.nodes[b.a].radius = b.radii[widest];
    g.nodes[b.b].alive = false;
    b.alive = false;
  }
}

namespace {

float point_segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b, float& t) {
  const glm::vec2 ab = b - a;
  const float l2 = glm::dot(ab, ab);
  t = l2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + ab * t));
}

// Douglas-Peucker on (position, radius) over [first, last]; marks kept vertices.
void simplify_range(const std::vector<glm::vec2>& p, const std::vector<float>& r,
                    const std::vector<float>& arc, std::size_t first, std::size_t last,
                    const SkeletonGraphSettings& s, std::vector<uint8_t>& keep) {
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    if (b <= a + 1) continue;
    float worst = 1.0f;
    std::size_t at = 0;
    const float span = arc[b] - arc[a];
    for (std::size_t i = a + 1; i < b; ++i) {
      float t;
      const float d = point_segment_distance(p[i], p[a], p[b], t);
      const float u = span > 0.0f ? (arc[i] - arc[a]) / span : 0.0f;
      const float ri = r[a] + (r[b] - r[a]) * u;
      const float e = std::max(d / std::max(s.min_tolerance, s.tolerance * r[i]),
                               std::abs(r[i] - ri) / std::max(s.min_radius_tolerance, s.radius_tolerance * r[i]));
      if (e > worst) {
        worst = e;
        at = i;
      }
    }
    if (at == 0) continue;
    keep[at] = 1;
    stack.push_back({a, at});
    stack.push_back({at, b});
  }
}

}  // namespace

Skeleton2D skeleton_from_graph(const SkeletonGraph& g, const SkeletonGraphSettings& s) {
  Skeleton2D out;
  const std::vector<int> deg = g.degrees();
  std::vector<uint32_t> index(g.nodes.size(), kNone);
  auto node_index = [&](uint32_t v) {
    if (index[v] == kNone) {
      index[v] = uint32_t(out.points.size());
      out.points.push_back(g.nodes[v].pos);
      out.radii.push_back(g.nodes[v].radius);
    }
    return index[v];
  };
  // Isolated nodes are point primitives; nodes with branches are emitted with them.
  for (uint32_t v = 0; v < g.nodes.size(); ++v)
    if (g.nodes[v].alive && deg[v] == 0) node_index(v);

  // Multi-edges between one pair of nodes.
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (const auto& b : g.branches)
    if (b.alive && b.a != b.b) pairs.push_back({std::min(b.a, b.b), std::max(b.a, b.b)});
  std::sort(pairs.begin(), pairs.end());

  for (const auto& b : g.branches) {
    if (!b.alive || b.points.size() < 2) continue;
    const std::size_t n = b.points.size();
    std::vector<float> r = b.radii;
    for (int pass = 0; pass < s.radius_smoothing_passes; ++pass) {
      std::vector<float> src = r;
      for (std::size_t i = 1; i + 1 < n; ++i) r[i] = 0.25f * (src[i - 1] + 2.0f * src[i] + src[i + 1]);
    }
    std::vector<float> arc(n, 0.0f);
    for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + glm::length(b.points[i] - b.points[i - 1]);
    std::vector<uint8_t> keep(n, 0);
    keep[0] = keep[n - 1] = 1;
    std::vector<std::size_t> forced;
    if (b.a == b.b) {
      if (n >= 4) forced = {n / 3, (2 * n) / 3};
    } else {
      const std::pair<uint32_t, uint32_t> key{std::min(b.a, b.b), std::max(b.a, b.b)};
      const auto range = std::equal_range(pairs.begin(), pairs.end(), key);
      if (range.second - range.first > 1 && n >= 3) {
        float far = -1.0f;
        std::size_t at = 1;
        for (std::size_t i = 1; i + 1 < n; ++i) {
          float t;
          const float d = point_segment_distance(b.points[i], b.points[0], b.points[n - 1], t);
          if (d > far) far = d, at = i;
        }
        forced = {at};
      }
    }
    std::size_t prev = 0;
    for (std::size_t f : forced) {
      if (f <= prev || f >= n - 1) continue;
      keep[f] = 1;
      simplify_range(b.points, r, arc, prev, f, s, keep);
      prev = f;
    }
    simplify_range(b.points, r, arc, prev, n - 1, s, keep);

    uint32_t last = node_index(b.a);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      if (!keep[i]) continue;
      const uint32_t id = uint32_t(out.points.size());
      out.points.push_back(b.points[i]);
      out.radii.push_back(r[i]);
      out.segments.push_back({last, id});
      last = id;
    }
    const uint32_t end = node_index(b.b);
    if (end != last) out.segments.push_back({last, end});
  }
  out.component_count = count_components(out);
  return out;
}

std::size_t count_components(const Skeleton2D& s) {
  std::vector<uint32_t> parent(s.points.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::size_t count = s.points.size();
  for (const auto& seg : s.segments) {
    if (seg[0] >= parent.size() || seg[1] >= parent.size()) continue;
    const uint32_t a = find(seg[0]), b = find(seg[1]);
    if (a != b) {
      parent[a] = b;
      --count;
    }
  }
  return count;
}

}  // namespace bs
