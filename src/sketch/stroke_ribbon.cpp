#include "sketch/stroke_ribbon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace bs {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

glm::vec2 perp(glm::vec2 d) { return {-d.y, d.x}; }
float cross2(glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; }

class Builder {
public:
  Builder(InkMesh& out, std::uint32_t color, const RibbonSettings& s) : m_out(out), m_color(color), m_s(s) {}

  float extent(float half_width) const { return half_width + m_s.aa_margin_px; }

  std::uint32_t vertex(glm::vec2 pos, float across, float half_width) {
    m_out.vertices.push_back({pos, across, half_width, m_color});
    return std::uint32_t(m_out.vertices.size() - 1);
  }
  void tri(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m_out.indices.insert(m_out.indices.end(), {a, b, c});
  }

  // Angular step whose chord stays within max_sagitta of a circle of radius r.
  float angle_step(float r) const {
    const float sag = std::max(m_s.max_sagitta_px, 0.01f);
    if (r <= sag) return kPi / 4.0f;
    return std::clamp(2.0f * std::acos(1.0f - sag / r), 2.0f * kPi / 64.0f, kPi / 4.0f);
  }

  // Fan around c from direction angle a0 sweeping by `sweep` radians (either sign).
  void fan(glm::vec2 c, float half_width, float a0, float sweep) {
    const float r = extent(half_width);
    const int n = std::max(1, int(std::ceil(std::abs(sweep) / angle_step(r))));
    const std::uint32_t centre = vertex(c, 0.0f, half_width);
    std::uint32_t prev = 0;
    for (int k = 0; k <= n; ++k) {
      const float a = a0 + sweep * float(k) / float(n);
      const std::uint32_t v = vertex(c + r * glm::vec2(std::cos(a), std::sin(a)), 1.0f, half_width);
      if (k > 0) tri(centre, prev, v);
      prev = v;
    }
  }

  // A pair of strip vertices at p offset along +-n by `scale` times the extent.
  std::pair<std::uint32_t, std::uint32_t> pair(glm::vec2 p, glm::vec2 n, float half_width, float scale) {
    const float e = extent(half_width) * scale;
    const std::uint32_t a = vertex(p + n * e, 1.0f, half_width);
    const std::uint32_t b = vertex(p - n * e, -1.0f, half_width);
    return {a, b};
  }
  void quad(std::pair<std::uint32_t, std::uint32_t> p0, std::pair<std::uint32_t, std::uint32_t> p1) {
    tri(p0.first, p0.second, p1.first);
    tri(p1.first, p0.second, p1.second);
  }

private:
  InkMesh& m_out;
  std::uint32_t m_color;
  const RibbonSettings& m_s;
};

float angle_of(glm::vec2 v) { return std::atan2(v.y, v.x); }

float distance_to_segment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::distance(p, a + t * ab);
}

// Greedy run extension from each kept point (runs capped so the cost stays linear).
std::vector<StrokePoint> simplify(const std::vector<StrokePoint>& in, float tol) {
  if (tol <= 0.0f || in.size() < 3) return in;
  constexpr std::size_t kMaxRun = 48;
  std::vector<StrokePoint> out;
  out.push_back(in.front());
  std::size_t anchor = 0;
  while (anchor + 1 < in.size()) {
    std::size_t best = anchor + 1;
    for (std::size_t j = anchor + 2; j < in.size() && j - anchor <= kMaxRun; ++j) {
      const StrokePoint& a = in[anchor];
      const StrokePoint& b = in[j];
      bool ok = true;
      for (std::size_t k = anchor + 1; k < j && ok; ++k) {
        const float t = (in[k].arc - a.arc) / std::max(b.arc - a.arc, 1e-6f);
        const float hw = a.half_width + (b.half_width - a.half_width) * std::clamp(t, 0.0f, 1.0f);
        ok = distance_to_segment(in[k].pos, a.pos, b.pos) <= tol && std::abs(in[k].half_width - hw) <= tol;
      }
      if (!ok) break;
      best = j;
    }
    out.push_back(in[best]);
    anchor = best;
  }
  return out;
}

}  // namespace

std::uint32_t pack_rgba8(glm::vec4 c) {
  auto byte = [](float v) -> std::uint32_t {
    if (!std::isfinite(v)) return 0;
    return std::uint32_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return byte(c.r) | (byte(c.g) << 8) | (byte(c.b) << 16) | (byte(c.a) << 24);
}

glm::vec4 linear_to_srgb(glm::vec4 c) {
  auto enc = [](float v) {
    if (!std::isfinite(v)) return 0.0f;
    v = std::clamp(v, 0.0f, 1.0f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
  };
  return {enc(c.r), enc(c.g), enc(c.b), c.a};
}

void append_ribbon(const StrokePath& path, std::uint32_t color, const RibbonSettings& settings,
                   InkMesh& out) {
  // Drop non-finite or coincident points defensively: the path may come from anywhere.
  std::vector<StrokePoint> pts;
  pts.reserve(path.points.size());
  for (const StrokePoint& p : path.points) {
    if (!std::isfinite(p.pos.x) || !std::isfinite(p.pos.y) || !std::isfinite(p.half_width)) continue;
    StrokePoint q = p;
    q.half_width = std::max(q.half_width, 0.05f);
    if (!pts.empty() && glm::distance(pts.back().pos, q.pos) < 1e-4f) {
      pts.back().half_width = std::max(pts.back().half_width, q.half_width);
      continue;
    }
    pts.push_back(q);
  }
  if (pts.empty()) return;
  if (std::isfinite(settings.simplify_px)) pts = simplify(pts, settings.simplify_px);
  Builder b(out, color, settings);

  if (pts.size() == 1) {
    b.fan(pts[0].pos, pts[0].half_width, 0.0f, 2.0f * kPi);
    return;
  }

  const std::size_t m = pts.size();
  std::vector<glm::vec2> dir(m - 1);
  for (std::size_t i = 0; i + 1 < m; ++i) dir[i] = glm::normalize(pts[i + 1].pos - pts[i].pos);

  const float cos_join = std::cos(std::clamp(settings.join_angle, 0.0f, 1.2f));

  // Start cap: half disc behind the first point, from +n through -d to -n.
  {
    const glm::vec2 n = perp(dir[0]);
    b.fan(pts[0].pos, pts[0].half_width, angle_of(n), kPi);
  }
  auto prev = b.pair(pts[0].pos, perp(dir[0]), pts[0].half_width, 1.0f);

  for (std::size_t i = 1; i + 1 < m; ++i) {
    const glm::vec2 d0 = dir[i - 1];
    const glm::vec2 d1 = dir[i];
    const glm::vec2 n0 = perp(d0);
    const glm::vec2 n1 = perp(d1);
    const float c = glm::dot(d0, d1);
    const StrokePoint& p = pts[i];
    if (c >= cos_join) {
      glm::vec2 nm = n0 + n1;
      const float len = glm::length(nm);
      nm = len > 1e-6f ? nm / len : n1;
      const float scale = 1.0f / std::max(glm::dot(nm, n1), 0.5f);
      auto cur = b.pair(p.pos, nm, p.half_width, scale);
      b.quad(prev, cur);
      prev = cur;
    } else {
      auto end = b.pair(p.pos, n0, p.half_width, 1.0f);
      b.quad(prev, end);
      // The outer side is opposite to the turn; the fan sweeps by the signed turn angle.
      const float cr = cross2(d0, d1);
      const float side = cr >= 0.0f ? 1.0f : -1.0f;
      const float turn = side * std::abs(std::atan2(cr, c));
      b.fan(p.pos, p.half_width, angle_of(-side * n0), turn);
      prev = b.pair(p.pos, n1, p.half_width, 1.0f);
    }
  }

  const StrokePoint& last = pts[m - 1];
  const glm::vec2 n_last = perp(dir[m - 2]);
  auto end = b.pair(last.pos, n_last, last.half_width, 1.0f);
  b.quad(prev, end);
  // End cap: from -n through +d to +n.
  b.fan(last.pos, last.half_width, angle_of(-n_last), kPi);
}

}  // namespace bs
