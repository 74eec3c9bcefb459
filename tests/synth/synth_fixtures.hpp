#pragma once
// Exemplars and measurements shared by the synth tests (built in code, no data files).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/rng.hpp"
#include "synth/exemplar.hpp"

namespace bs::synth::test {

constexpr float kPi = std::numbers::pi_v<float>;

inline ExemplarStroke line_stroke(glm::vec2 c, float angle, float length, float wave = 0.0f, int n = 12) {
  ExemplarStroke s;
  const glm::vec2 u{std::cos(angle), std::sin(angle)}, nn{-u.y, u.x};
  for (int i = 0; i < n; ++i) {
    const float t = float(i) / float(n - 1) - 0.5f;
    s.points.push_back(c + t * length * u + wave * length * std::sin(2.0f * kPi * t) * nn);
  }
  s.width = 0.01f;
  return s;
}

// Fibres side by side across `angle`, filling the unit frame: n fibres, lateral spacing sp.
inline Exemplar parallel_fibres(float angle = 0.52f, int n = 9, float sp = 0.1f, float len = 0.55f,
                                std::uint64_t seed = 7) {
  Exemplar ex;
  Rng r(seed);
  const glm::vec2 u{std::cos(angle), std::sin(angle)}, nn{-u.y, u.x};
  const glm::vec2 c{0.5f, 0.5f};
  for (int i = 0; i < n; ++i) {
    const float off = (float(i) - 0.5f * float(n - 1)) * sp;
    const glm::vec2 ci = c + off * nn + float(r.uniform(-0.05, 0.05)) * u;
    ex.strokes.push_back(line_stroke(ci, angle + float(r.uniform(-0.03, 0.03)), len * float(r.uniform(0.9, 1.1)), 0.01f));
  }
  return ex;
}

inline Exemplar crossing_families() {
  Exemplar a = parallel_fibres(0.35f, 6, 0.14f, 0.5f, 11);
  Exemplar b = parallel_fibres(0.35f + 1.6f, 6, 0.14f, 0.45f, 12);
  for (auto& s : b.strokes) a.strokes.push_back(s);
  return a;
}

// Concentric arcs: each fibre curved, the bundle curved.
inline Exemplar curved_bundle() {
  Exemplar ex;
  const glm::vec2 centre{0.5f, -0.4f};
  for (int i = 0; i < 7; ++i) {
    const float R = 0.6f + 0.08f * float(i);
    ExemplarStroke s;
    const float half = 0.28f / R;  // arc length ~0.56
    for (int k = 0; k < 16; ++k) {
      const float a = 0.5f * kPi - half + 2.0f * half * float(k) / 15.0f;
      s.points.push_back(centre + R * glm::vec2(std::cos(a), std::sin(a)));
    }
    s.width = 0.01f;
    ex.strokes.push_back(s);
  }
  return ex;
}

inline Exemplar sparse_dots(int n = 16, std::uint64_t seed = 5) {
  Exemplar ex;
  Rng r(seed);
  std::vector<glm::vec2> pts;
  while (int(pts.size()) < n) {
    const glm::vec2 p{float(r.uniform(0.05, 0.95)), float(r.uniform(0.05, 0.95))};
    bool ok = true;
    for (auto& q : pts) ok = ok && glm::length(p - q) > 0.15f;
    if (!ok) continue;
    pts.push_back(p);
    ExemplarStroke s;
    for (int k = 0; k <= 8; ++k) {
      const float a = 2.0f * kPi * float(k) / 8.0f;
      s.points.push_back(p + 0.012f * glm::vec2(std::cos(a), std::sin(a)));
    }
    s.width = 0.01f;
    ex.strokes.push_back(s);
  }
  return ex;
}

// Segment-length weighted orientation histogram over [0, pi), normalised to sum 1.
template <class Strokes>
std::vector<double> orientation_histogram(const Strokes& strokes, int bins = 18) {
  std::vector<double> h(std::size_t(bins), 0.0);
  double total = 0;
  for (auto& s : strokes)
    for (std::size_t i = 1; i < s.points.size(); ++i) {
      const glm::vec2 d = s.points[i] - s.points[i - 1];
      const double l = std::sqrt(double(d.x) * d.x + double(d.y) * d.y);
      if (l <= 0) continue;
      double a = std::atan2(d.y, d.x);
      if (a < 0) a += std::numbers::pi;
      if (a >= std::numbers::pi) a -= std::numbers::pi;
      h[std::min(std::size_t(bins) - 1, std::size_t(a / std::numbers::pi * bins))] += l;
      total += l;
    }
  if (total > 0)
    for (auto& x : h) x /= total;
  return h;
}

inline double l1(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - b[i]);
  return s;
}

template <class Stroke>
float arc_length(const Stroke& s) {
  float l = 0;
  for (std::size_t i = 1; i < s.points.size(); ++i) l += glm::length(s.points[i] - s.points[i - 1]);
  return l;
}

template <class Stroke>
glm::vec2 centroid(const Stroke& s) {
  glm::vec2 c(0.0f);
  for (auto& p : s.points) c += p;
  return c / float(std::max<std::size_t>(s.points.size(), 1));
}

}  // namespace bs::synth::test

namespace bs::synth::test {

// Groups of `per` horizontal fibres `fine` apart, groups `coarse` apart (centre to centre
// of the outer fibres' gap): two scales of alignment.
inline Exemplar grouped_fibres(int groups = 3, int per = 3, float fine = 0.06f, float coarse = 0.3f) {
  Exemplar ex;
  Rng r(31);
  float y = 0.5f - 0.5f * (float(groups) * float(per - 1) * fine + float(groups - 1) * coarse);
  for (int g = 0; g < groups; ++g) {
    for (int i = 0; i < per; ++i) {
      ex.strokes.push_back(line_stroke({0.5f + float(r.uniform(-0.03, 0.03)), y}, float(r.uniform(-0.02, 0.02)), 0.5f, 0.01f));
      if (i + 1 < per) y += fine;
    }
    y += coarse;
  }
  return ex;
}

}  // namespace bs::synth::test

namespace bs::synth::test {

// Exemplars that do not fill their unit frame (issue: the frame is where the user
// sketches, not the texture's tile) and ones drawn to its edges.

// Five parallel fibres in a corner region of the frame: a family off-centre.
inline Exemplar parallel_off_centre() { 
  Exemplar ex = parallel_fibres(0.3f, 5, 0.07f, 0.3f, 17);
  for (auto& s : ex.strokes)
    for (auto& p : s.points) p = glm::vec2(0.32f, 0.4f) + 0.8f * (p - glm::vec2(0.5f));
  return ex;
}

// Two families crossing over one patch a quarter of the frame wide.
inline Exemplar crossing_small() {
  Exemplar a = parallel_fibres(0.2f, 5, 0.06f, 0.26f, 21);
  Exemplar b = parallel_fibres(0.2f + 1.5f, 5, 0.06f, 0.26f, 22);
  for (auto& s : b.strokes) a.strokes.push_back(s);
  return a;
}

// A few curved fibres, concentric arcs, in the middle of the frame.
inline Exemplar curved_small() {
  Exemplar ex;
  const glm::vec2 centre{0.5f, 0.1f};
  for (int i = 0; i < 4; ++i) {
    const float R = 0.35f + 0.06f * float(i);
    ExemplarStroke s;
    const float half = 0.16f / R;
    for (int k = 0; k < 16; ++k) {
      const float a = 0.5f * kPi - half + 2.0f * half * float(k) / 15.0f;
      s.points.push_back(centre + R * glm::vec2(std::cos(a), std::sin(a)));
    }
    s.width = 0.01f;
    ex.strokes.push_back(s);
  }
  return ex;
}

inline ExemplarStroke dot_stroke(glm::vec2 p, float r = 0.01f) {
  ExemplarStroke s;
  for (int k = 0; k <= 8; ++k) {
    const float a = 2.0f * kPi * float(k) / 8.0f;
    s.points.push_back(p + r * glm::vec2(std::cos(a), std::sin(a)));
  }
  s.width = 0.01f;
  return s;
}

// A 4 x 4 grid of dots, spacing 0.08, off-centre.
inline Exemplar dot_grid() {
  Exemplar ex;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) ex.strokes.push_back(dot_stroke({0.45f + 0.08f * float(i), 0.35f + 0.08f * float(j)}));
  return ex;
}

// A few fibres of varied orientation spread over the whole frame: sparse on purpose.
inline Exemplar sparse_spread() {
  Exemplar ex;
  const glm::vec2 c[6] = {{0.2f, 0.2f}, {0.75f, 0.25f}, {0.5f, 0.5f}, {0.2f, 0.8f}, {0.8f, 0.78f}, {0.45f, 0.9f}};
  const float a[6] = {0.3f, 1.2f, 2.4f, 0.9f, 2.9f, 0.1f};
  for (int i = 0; i < 6; ++i) ex.strokes.push_back(line_stroke(c[i], a[i], 0.25f, 0.01f));
  return ex;
}

// One fibre, off-centre.
inline Exemplar single_stroke() {
  Exemplar ex;
  ex.strokes.push_back(line_stroke({0.4f, 0.55f}, 0.7f, 0.35f, 0.01f));
  return ex;
}

// Parallel fibres drawn from one edge of the frame to the other.
inline Exemplar edge_to_edge() {
  Exemplar ex;
  for (int i = 0; i < 6; ++i) ex.strokes.push_back(line_stroke({0.5f, 0.1f + 0.16f * float(i)}, 0.05f, 1.0f, 0.01f));
  return ex;
}

}  // namespace bs::synth::test
