#include "derive/hole_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "derive/part_skeleton.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs {

namespace {

struct Station {
  glm::vec2 c;
  float rho;
};

// Stations along the hole's skeleton (see the header) and the pairs of neighbours.
void place_stations(const Skeleton2D& hole, std::vector<Station>& st, std::vector<std::pair<int, int>>& edges) {
  const std::size_t np = hole.points.size();
  std::vector<int> degree(np, 0);
  std::vector<glm::vec2> dir(np, glm::vec2(0.0f));  // sum of unit directions toward neighbours
  for (const auto& s : hole.segments) {
    const glm::vec2 d = hole.points[s[1]] - hole.points[s[0]];
    const float len = glm::length(d);
    ++degree[s[0]], ++degree[s[1]];
    if (!(len > 0.0f)) continue;
    dir[s[0]] += d / len;
    dir[s[1]] -= d / len;
  }
  // Stations at the vertices with their offsets (see below), then 3 per station along a
  // segment; the spacing widens until that fits kMaxHoleStations or no segment has one.
  std::size_t base = 0;
  for (std::size_t v = 0; v < np; ++v) base += degree[v] == 0 ? 7 : degree[v] == 1 ? 6 : 3;
  auto along = [&](float spacing) {
    std::size_t n = 0;
    for (const auto& s : hole.segments) {
      const float len = glm::length(hole.points[s[1]] - hole.points[s[0]]);
      const float r = std::min(hole.radii[s[0]], hole.radii[s[1]]);
      n += std::size_t(std::max(1.0f, std::ceil(len / (spacing * r)))) - 1;
    }
    return n;
  };
  float spacing = kHoleStationSpacing;
  while (along(spacing) > 0 && base + 3 * along(spacing) > std::size_t(kMaxHoleStations)) spacing *= 1.5f;
  st.clear();
  edges.clear();
  // Axis stations, each with the local direction of the axis (zero for a lone point).
  std::vector<glm::vec2> axis_dir;
  for (std::size_t v = 0; v < np; ++v) {
    st.push_back({hole.points[v], hole.radii[v]});
    axis_dir.push_back(degree[v] == 0 || !(glm::length(dir[v]) > 0.0f) ? glm::vec2(0.0f) : glm::normalize(dir[v]));
  }
  for (const auto& s : hole.segments) {
    const glm::vec2 a = hole.points[s[0]], b = hole.points[s[1]];
    const float ra = hole.radii[s[0]], rb = hole.radii[s[1]];
    const float len = glm::length(b - a);
    const int n = int(std::max(1.0f, std::ceil(len / (spacing * std::min(ra, rb)))));
    int prev = int(s[0]);
    for (int k = 1; k < n; ++k) {
      const float t = float(k) / float(n);
      st.push_back({a + (b - a) * t, ra + (rb - ra) * t});
      axis_dir.push_back(len > 0.0f ? (b - a) / len : glm::vec2(0.0f));
      edges.push_back({prev, int(st.size()) - 1});
      prev = int(st.size()) - 1;
    }
    edges.push_back({prev, int(s[1])});
  }
  // Offset stations, half the hole radius off the axis with half its radius: they let
  // the weights vary across the hole, not only along it. Across the axis on both sides;
  // around a free end also ahead and at 45 degrees; all around a lone point.
  const std::size_t axis_count = st.size();
  for (std::size_t k = 0; k < axis_count; ++k) {
    const Station base = st[k];
    const glm::vec2 t = axis_dir[k];
    std::vector<glm::vec2> offsets;
    if (glm::dot(t, t) == 0.0f) {
      for (int a = 0; a < 6; ++a) {
        const float ang = 1.0471976f * float(a);
        offsets.push_back({std::cos(ang), std::sin(ang)});
      }
    } else {
      const glm::vec2 side(-t.y, t.x);
      offsets = {side, -side};
      if (k < np && degree[k] == 1) {
        // dir points toward the one neighbour; outward is away from it.
        const glm::vec2 out = -t;
        offsets.push_back(out);
        offsets.push_back(glm::normalize(out + side));
        offsets.push_back(glm::normalize(out - side));
      }
    }
    for (glm::vec2 o : offsets) {
      st.push_back({base.c + o * (0.5f * base.rho), 0.5f * base.rho});
      edges.push_back({int(k), int(st.size()) - 1});
    }
  }
}

// How far along unit `dir` from `from` the field stays above the iso-value (0 when it is
// not above it at `from`), marched in steps of `step` up to the field's support.
float shaft_reach(const Field& field, glm::vec3 from, glm::vec3 dir, float step) {
  const AABB box = field.support_bounds();
  const float span = glm::length(box.size());
  const int steps = std::clamp(int(std::ceil(span / step)), 1, 256);
  const float h = std::max(step, span / float(steps));
  float reach = 0.0f;
  for (int k = 0; k <= steps; ++k) {
    const float z = h * float(k);
    if (!(field.value_d(glm::dvec3(from + dir * z)) > scalis::kIso)) break;
    reach = z;
  }
  return reach;
}

struct Shaft {
  glm::vec3 a, b;  // ends along the normal
  float rho;
  std::array<Primitive, 3> unit;  // segment and its two caps, weight 1
  double value(const glm::dvec3& p) const {
    double v = 0.0;
    for (const Primitive& q : unit)
      if (q.box.contains(glm::vec3(p))) v += primitive_value(q, p);
    return v;
  }
};

}  // namespace

void add_hole_primitives(Field& field, const Skeleton2D& hole, const ShapePart& part) {
  if (hole.empty()) return;
  std::vector<Station> st;
  std::vector<std::pair<int, int>> edges;
  place_stations(hole, st, edges);
  const glm::vec3 nrm = part.frame.normal();
  std::vector<Shaft> shafts;
  shafts.reserve(st.size());
  for (const Station& s : st) {
    const glm::vec3 c = part.frame.to_world(s.c);
    const float step = 0.25f * s.rho;
    const float up = std::max(0.5f * s.rho, shaft_reach(field, c, nrm, step));
    const float down = std::max(0.5f * s.rho, shaft_reach(field, c, -nrm, step));
    Shaft sh{c + nrm * up, c - nrm * down, s.rho, {}};
    sh.unit = {Primitive::make_segment(sh.a, sh.b, s.rho, s.rho, 1.0f), Primitive::make_cap(sh.a, nrm, s.rho, 1.0f),
               Primitive::make_cap(sh.b, -nrm, s.rho, 1.0f)};
    shafts.push_back(sh);
  }
  // Normal equations of the least squares (see the header).
  const std::size_t K = shafts.size();
  std::vector<double> A(K * K, 0.0), rhs(K, 0.0), n(K, 0.0);
  for (const Station& s : st) {
    const float reach = kHoleSampleReach * s.rho;
    const LocalRegion local(part.region, s.c, reach);
    for (int r = 0; r < kHoleSampleRays; ++r) {
      const float ang = 6.2831853f * float(r) / float(kHoleSampleRays);
      const glm::vec2 d(std::cos(ang), std::sin(ang));
      const float t = local.first_inside(s.c, d, reach);
      if (t < 0.0f) continue;
      const glm::dvec3 q(part.frame.to_world(s.c + d * t));
      const double excess = field.value_d(q) - scalis::kIso;
      for (std::size_t k = 0; k < K; ++k) n[k] = shafts[k].value(q);
      for (std::size_t k = 0; k < K; ++k) {
        if (n[k] == 0.0) continue;
        rhs[k] += excess * n[k];
        for (std::size_t l = 0; l < K; ++l) A[k * K + l] += n[k] * n[l];
      }
    }
  }
  double trace = 0.0;
  for (std::size_t k = 0; k < K; ++k) trace += A[k * K + k];
  if (!(trace > 0.0)) return;
  const double lambda = kHoleSmoothing * trace / double(K);
  for (const auto& [k, l] : edges) {
    A[std::size_t(k) * K + std::size_t(k)] += lambda;
    A[std::size_t(l) * K + std::size_t(l)] += lambda;
    A[std::size_t(k) * K + std::size_t(l)] -= lambda;
    A[std::size_t(l) * K + std::size_t(k)] -= lambda;
  }
  for (std::size_t k = 0; k < K; ++k) A[k * K + k] += 1e-9 * trace / double(K) + 1e-300;
  // Non-negative weights: projected Gauss-Seidel on the (positive definite) system.
  std::vector<double> w(K, 0.0);
  for (int it = 0; it < 400; ++it) {
    double change = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      double s = rhs[k];
      for (std::size_t l = 0; l < K; ++l)
        if (l != k) s -= A[k * K + l] * w[l];
      const double next = std::max(0.0, s / A[k * K + k]);
      change = std::max(change, std::abs(next - w[k]));
      w[k] = next;
    }
    if (change < 1e-7) break;
  }
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> seg{{0, 1}};
  for (std::size_t k = 0; k < K; ++k) {
    if (!(w[k] > 1e-4)) continue;
    const std::array<glm::vec3, 2> pts{shafts[k].a, shafts[k].b};
    const std::array<float, 2> radii{shafts[k].rho, shafts[k].rho};
    field.add_skeleton(pts, radii, seg, -float(w[k]), true);
  }
}

}  // namespace bs
