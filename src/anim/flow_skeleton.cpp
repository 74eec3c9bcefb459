#include "anim/flow_skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

namespace bs::anim {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  // The smaller root wins, so the result does not depend on the order of the calls.
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

std::vector<std::uint32_t> degrees(const FlowSkeleton& s) {
  std::vector<std::uint32_t> d(s.points.size(), 0);
  for (const auto& seg : s.segments) ++d[seg[0]], ++d[seg[1]];
  return d;
}

// Drops points no segment uses and renumbers the rest in order.
FlowSkeleton compacted(const FlowSkeleton& s) {
  const std::vector<std::uint32_t> deg = degrees(s);
  std::vector<std::uint32_t> index(s.points.size(), kNone);
  FlowSkeleton out;
  for (std::uint32_t i = 0; i < s.points.size(); ++i) {
    if (deg[i] == 0) continue;
    index[i] = std::uint32_t(out.points.size());
    out.points.push_back(s.points[i]);
    out.radii.push_back(s.radii[i]);
  }
  out.segments.reserve(s.segments.size());
  for (const auto& seg : s.segments) out.segments.push_back({index[seg[0]], index[seg[1]]});
  return out;
}

// The segments of the terminal chain that starts at free end `e` and the junction it ends
// at (kNone when the chain is a whole component: it ends at another free end).
std::uint32_t terminal_chain(const FlowSkeleton& s, const std::vector<std::vector<std::uint32_t>>& incident,
                             std::uint32_t e, std::vector<std::uint32_t>& chain) {
  chain.clear();
  std::uint32_t cur = e, via = kNone;
  for (;;) {
    std::uint32_t next_seg = kNone;
    for (std::uint32_t k : incident[cur])
      if (k != via) {
        next_seg = k;
        break;
      }
    if (next_seg == kNone) return kNone;
    chain.push_back(next_seg);
    const auto& seg = s.segments[next_seg];
    cur = seg[0] == cur ? seg[1] : seg[0];
    via = next_seg;
    if (incident[cur].size() >= 3) return cur;
    if (incident[cur].size() == 1) return kNone;
    if (chain.size() > s.segments.size()) return kNone;  // a loop: not a terminal chain
  }
}

}  // namespace

SegmentFoot segment_foot(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, float ra, float rb) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  float t = len2 > 0.0f ? glm::dot(p - a, ab) / len2 : 0.0f;
  t = std::clamp(t, 0.0f, 1.0f);
  SegmentFoot f;
  f.t = t;
  f.distance = glm::length(p - (a + t * ab));
  f.radius = ra + t * (rb - ra);
  return f;
}

FlowSkeleton sanitised(const FlowSkeleton& in, SkeletonReport* report) {
  SkeletonReport local;
  SkeletonReport& rep = report ? *report : local;
  const std::size_t n = in.points.size();
  std::vector<bool> valid(n, false);
  for (std::size_t i = 0; i < n; ++i)
    valid[i] = i < in.radii.size() && finite(in.points[i]) && std::isfinite(in.radii[i]) && in.radii[i] > 0.0f;
  for (std::size_t i = 0; i < n; ++i) rep.dropped_points += !valid[i];

  // A segment whose ends coincide (a blob's point, a doubled vertex) merges its ends
  // rather than being dropped, so the graph stays connected through it.
  UnionFind same(n);
  for (const auto& seg : in.segments) {
    if (seg[0] >= n || seg[1] >= n || !valid[seg[0]] || !valid[seg[1]] || seg[0] == seg[1]) continue;
    const float r = std::max(in.radii[seg[0]], in.radii[seg[1]]);
    if (glm::length(in.points[seg[0]] - in.points[seg[1]]) <= 1e-6f * r) same.unite(seg[0], seg[1]);
  }
  std::vector<std::uint32_t> index(n, kNone);
  FlowSkeleton out;
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!valid[i] || same.find(i) != i) continue;
    index[i] = std::uint32_t(out.points.size());
    out.points.push_back(in.points[i]);
    out.radii.push_back(in.radii[i]);
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (const auto& seg : in.segments) {
    if (seg[0] >= n || seg[1] >= n || !valid[seg[0]] || !valid[seg[1]]) {
      ++rep.dropped_segments;
      continue;
    }
    const std::uint32_t a = index[same.find(seg[0])], b = index[same.find(seg[1])];
    if (a == b) {
      if (seg[0] == seg[1]) ++rep.dropped_segments;  // merged ends are not a defect
      continue;
    }
    if (!seen.insert({std::min(a, b), std::max(a, b)}).second) {
      ++rep.dropped_segments;
      continue;
    }
    out.segments.push_back({a, b});
  }
  return out;
}

FlowSkeleton join_pieces(std::span<const FlowSkeleton> pieces, SkeletonReport* report) {
  SkeletonReport local;
  SkeletonReport& rep = report ? *report : local;
  FlowSkeleton s;
  for (const FlowSkeleton& piece : pieces) {
    const FlowSkeleton clean = sanitised(piece, &rep);
    const auto base = std::uint32_t(s.points.size());
    s.points.insert(s.points.end(), clean.points.begin(), clean.points.end());
    s.radii.insert(s.radii.end(), clean.radii.begin(), clean.radii.end());
    for (const auto& seg : clean.segments) s.segments.push_back({seg[0] + base, seg[1] + base});
  }

  // 2. Joins. Components over points; split points get their own entry as they appear.
  UnionFind comp(s.points.size());
  for (const auto& seg : s.segments) comp.unite(seg[0], seg[1]);
  const std::vector<std::uint32_t> deg = degrees(s);
  const std::size_t original_points = s.points.size();
  for (std::uint32_t e = 0; e < original_points; ++e) {
    if (deg[e] != 1) continue;
    const std::uint32_t ce = comp.find(e);
    std::uint32_t best = kNone;
    float best_depth = 0.0f;  // distance - radius: < 0 inside
    SegmentFoot best_foot;
    for (std::uint32_t k = 0; k < s.segments.size(); ++k) {
      const auto& seg = s.segments[k];
      if (comp.find(seg[0]) == ce) continue;
      const SegmentFoot f =
          segment_foot(s.points[e], s.points[seg[0]], s.points[seg[1]], s.radii[seg[0]], s.radii[seg[1]]);
      const float depth = f.distance - f.radius;
      if (depth < best_depth) best = k, best_depth = depth, best_foot = f;
    }
    if (best == kNone) continue;
    const auto [a, b] = s.segments[best];
    const float len = glm::length(s.points[b] - s.points[a]);
    std::uint32_t target;
    if (best_foot.t * len <= kJoinSnap * best_foot.radius) {
      target = a;
    } else if ((1.0f - best_foot.t) * len <= kJoinSnap * best_foot.radius) {
      target = b;
    } else {
      target = std::uint32_t(s.points.size());
      s.points.push_back(s.points[a] + best_foot.t * (s.points[b] - s.points[a]));
      s.radii.push_back(best_foot.radius);
      comp.parent.push_back(target);
      comp.unite(target, a);
      s.segments[best] = {a, target};
      s.segments.push_back({target, b});
    }
    s.segments.push_back({e, target});
    comp.unite(e, target);
    ++rep.joins;
  }

  // 3. Overlap stubs, one per pass (removing one changes the chains of the next).
  for (bool pruned = true; pruned;) {
    pruned = false;
    std::vector<std::vector<std::uint32_t>> incident(s.points.size());
    for (std::uint32_t k = 0; k < s.segments.size(); ++k) {
      incident[s.segments[k][0]].push_back(k);
      incident[s.segments[k][1]].push_back(k);
    }
    std::vector<std::uint32_t> chain;
    for (std::uint32_t e = 0; e < s.points.size() && !pruned; ++e) {
      if (incident[e].size() != 1) continue;
      if (terminal_chain(s, incident, e, chain) == kNone) continue;
      std::vector<bool> in_chain(s.segments.size(), false);
      for (std::uint32_t k : chain) in_chain[k] = true;
      bool covered = false;
      for (std::uint32_t k = 0; k < s.segments.size() && !covered; ++k) {
        if (in_chain[k]) continue;
        const auto& seg = s.segments[k];
        const SegmentFoot f =
            segment_foot(s.points[e], s.points[seg[0]], s.points[seg[1]], s.radii[seg[0]], s.radii[seg[1]]);
        covered = f.distance < f.radius;
      }
      if (!covered) continue;
      std::vector<std::array<std::uint32_t, 2>> kept;
      for (std::uint32_t k = 0; k < s.segments.size(); ++k)
        if (!in_chain[k]) kept.push_back(s.segments[k]);
      s.segments = std::move(kept);
      ++rep.pruned_chains;
      pruned = true;
    }
  }
  return compacted(s);
}

}  // namespace bs::anim
