#pragma once
// Shared measures of a 2D stroke distribution against its exemplar, written independently
// of the code under test (src/synth), for the acceptance statistics of a fibre field:
//
//   exemplar_extent     the area the exemplar's strokes cover, padded by half their
//                       spacing: the convex hull of their points grown by pad = s / 2 (a
//                       Minkowski sum with a disc, area = A + perimeter * pad + pi pad^2).
//                       s = the median, over strokes, of the distance from the stroke's
//                       arc-length midpoint to the nearest other stroke that does not
//                       cross it (two crossing families: the spacing inside each family;
//                       a stroke every other one crosses counts no distance). One fibre
//                       alone: s = its length; one dot alone: the extent is the frame.
//   largest_empty_disc  the radius of the largest disc centred in a region that no stroke
//                       crosses: the maximum over the region of the distance to the nearest
//                       stroke, on a raster (Euclidean distance transform of the strokes
//                       drawn into cells of side `cell`; error below one cell).
//   length_in_box       stroke length inside a box (segments clipped to it).
//   empty_cells         the cells of an n x n grid over a box that no stroke passes through.
//
// Strokes are polylines; a dot is a polyline whose points (nearly) coincide.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace bs::test {

using Polyline = std::vector<glm::vec2>;

inline float polyline_length(const Polyline& s) {
  float l = 0.0f;
  for (std::size_t i = 1; i < s.size(); ++i) l += glm::length(s[i] - s[i - 1]);
  return l;
}

inline float point_segment_distance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
  const glm::vec2 d = b - a;
  const float dd = glm::dot(d, d);
  const float t = dd > 0.0f ? std::clamp(glm::dot(p - a, d) / dd, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

inline float point_polyline_distance(glm::vec2 p, const Polyline& s) {
  if (s.size() == 1) return glm::length(p - s[0]);
  float best = std::numeric_limits<float>::max();
  for (std::size_t i = 1; i < s.size(); ++i) best = std::min(best, point_segment_distance(p, s[i - 1], s[i]));
  return best;
}

inline glm::vec2 arc_midpoint(const Polyline& s) {
  const float half = 0.5f * polyline_length(s);
  float run = 0.0f;
  for (std::size_t i = 1; i < s.size(); ++i) {
    const float l = glm::length(s[i] - s[i - 1]);
    if (run + l >= half && l > 0.0f) return s[i - 1] + (half - run) / l * (s[i] - s[i - 1]);
    run += l;
  }
  return s.empty() ? glm::vec2(0.0f) : s[0];
}

struct Extent {
  std::vector<glm::vec2> hull;  // counter-clockwise, may be 1 or 2 points
  float spacing = 0.0f;
  float pad = 0.0f;
  float area = 0.0f;
  bool is_frame = false;        // one dot alone: the frame itself
  glm::vec2 frame_min{0.0f}, frame_max{0.0f};
};

inline std::vector<glm::vec2> convex_hull(std::vector<glm::vec2> p) {
  std::sort(p.begin(), p.end(), [](glm::vec2 a, glm::vec2 b) { return a.x != b.x ? a.x < b.x : a.y < b.y; });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  auto cross = [](glm::vec2 o, glm::vec2 a, glm::vec2 b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); };
  std::vector<glm::vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

inline bool point_like(const Polyline& s) {
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (auto p : s) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const float diag = glm::length(hi - lo);
  return diag <= 0.0f || glm::length(s.back() - s.front()) < 0.5f * diag;
}

inline bool segments_cross(glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec2 d) {
  auto orient = [](glm::vec2 o, glm::vec2 p, glm::vec2 q) { return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x); };
  const float o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}

inline bool polylines_cross(const Polyline& s, const Polyline& t) {
  for (std::size_t i = 1; i < s.size(); ++i)
    for (std::size_t j = 1; j < t.size(); ++j)
      if (segments_cross(s[i - 1], s[i], t[j - 1], t[j])) return true;
  return false;
}

inline Extent exemplar_extent(const std::vector<Polyline>& strokes, glm::vec2 frame_min, glm::vec2 frame_max) {
  Extent e;
  e.frame_min = frame_min;
  e.frame_max = frame_max;
  std::vector<glm::vec2> all;
  for (auto& s : strokes) all.insert(all.end(), s.begin(), s.end());
  if (strokes.size() == 1 && point_like(strokes[0])) {
    e.is_frame = true;
    e.area = (frame_max.x - frame_min.x) * (frame_max.y - frame_min.y);
    e.hull = {frame_min, {frame_max.x, frame_min.y}, frame_max, {frame_min.x, frame_max.y}};
    return e;
  }
  e.hull = convex_hull(all);
  if (strokes.size() == 1) {
    e.spacing = polyline_length(strokes[0]);
  } else {
    std::vector<float> d, any;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
      const glm::vec2 c = arc_midpoint(strokes[i]);
      float best = std::numeric_limits<float>::max(), best_any = best;
      for (std::size_t j = 0; j < strokes.size(); ++j) {
        if (j == i) continue;
        const float dj = point_polyline_distance(c, strokes[j]);
        best_any = std::min(best_any, dj);
        if (!polylines_cross(strokes[i], strokes[j])) best = std::min(best, dj);
      }
      any.push_back(best_any);
      if (best < std::numeric_limits<float>::max()) d.push_back(best);
    }
    if (d.empty()) d = any;  // every stroke crosses every other one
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
  e.area = std::abs(area) + perimeter * e.pad + std::numbers::pi_v<float> * e.pad * e.pad;
  return e;
}

inline bool in_extent(const Extent& e, glm::vec2 p) {
  if (e.is_frame) return p.x >= e.frame_min.x && p.x <= e.frame_max.x && p.y >= e.frame_min.y && p.y <= e.frame_max.y;
  const std::size_t n = e.hull.size();
  if (n >= 3) {
    bool inside = true;
    for (std::size_t i = 0; i < n && inside; ++i) {
      const glm::vec2 a = e.hull[i], b = e.hull[(i + 1) % n];
      inside = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) >= 0.0f;
    }
    if (inside) return true;
  }
  float d = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < n; ++i) d = std::min(d, point_segment_distance(p, e.hull[i], e.hull[(i + 1) % n]));
  return d <= e.pad;
}

// Strokes drawn into a raster over [lo, hi] with cells of side `cell`, and the distance
// of every cell centre to the nearest drawn cell centre (exact squared EDT, Felzenszwalb
// and Huttenlocher's lower envelope of parabolas, one axis after the other).
class StrokeRaster {
public:
  StrokeRaster(const std::vector<Polyline>& strokes, glm::vec2 lo, glm::vec2 hi, float cell)
      : m_lo(lo), m_cell(cell) {
    m_w = std::max(1, int(std::ceil((hi.x - lo.x) / cell)));
    m_h = std::max(1, int(std::ceil((hi.y - lo.y) / cell)));
    m_marked.assign(std::size_t(m_w) * std::size_t(m_h), 0);
    for (auto& s : strokes) {
      if (s.size() == 1) mark(s[0]);
      for (std::size_t i = 1; i < s.size(); ++i) {
        const int n = std::max(1, int(std::ceil(glm::length(s[i] - s[i - 1]) / (0.5f * cell))));
        for (int k = 0; k <= n; ++k) mark(glm::mix(s[i - 1], s[i], float(k) / float(n)));
      }
    }
    transform();
  }

  int width() const { return m_w; }
  int height() const { return m_h; }
  glm::vec2 centre(int i, int j) const { return m_lo + (glm::vec2(float(i), float(j)) + 0.5f) * m_cell; }
  bool marked(int i, int j) const { return m_marked[index(i, j)] != 0; }
  // Distance from the centre of cell (i, j) to the nearest stroke, within one cell.
  float distance(int i, int j) const { return std::sqrt(float(m_d2[index(i, j)])) * m_cell; }

private:
  std::size_t index(int i, int j) const { return std::size_t(j) * std::size_t(m_w) + std::size_t(i); }
  void mark(glm::vec2 p) {
    const int i = int(std::floor((p.x - m_lo.x) / m_cell)), j = int(std::floor((p.y - m_lo.y) / m_cell));
    if (i >= 0 && i < m_w && j >= 0 && j < m_h) m_marked[index(i, j)] = 1;
  }
  static void edt_1d(const std::vector<double>& f, std::vector<double>& d) {
    const int n = int(f.size());
    std::vector<int> v(std::size_t(n), 0);
    std::vector<double> z(std::size_t(n) + 1, 0.0);
    auto meet = [&](int q, int p) { return ((f[std::size_t(q)] + double(q) * q) - (f[std::size_t(p)] + double(p) * p)) / (2.0 * (q - p)); };
    int k = 0;
    z[0] = -1e300;
    z[1] = 1e300;
    for (int q = 1; q < n; ++q) {
      double s = meet(q, v[std::size_t(k)]);
      while (s <= z[std::size_t(k)]) s = meet(q, v[std::size_t(--k)]);  // z[0] = -inf stops it
      ++k;
      v[std::size_t(k)] = q;
      z[std::size_t(k)] = s;
      z[std::size_t(k) + 1] = 1e300;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
      while (z[std::size_t(k) + 1] < q) ++k;
      const int p = v[std::size_t(k)];
      d[std::size_t(q)] = double(q - p) * (q - p) + f[std::size_t(p)];
    }
  }
  void transform() {
    const double inf = 1e20;
    m_d2.assign(m_marked.size(), inf);
    for (std::size_t i = 0; i < m_marked.size(); ++i) m_d2[i] = m_marked[i] ? 0.0 : inf;
    std::vector<double> f, d;
    f.resize(std::size_t(m_h));
    d.resize(std::size_t(m_h));
    for (int i = 0; i < m_w; ++i) {
      for (int j = 0; j < m_h; ++j) f[std::size_t(j)] = m_d2[index(i, j)];
      edt_1d(f, d);
      for (int j = 0; j < m_h; ++j) m_d2[index(i, j)] = d[std::size_t(j)];
    }
    f.resize(std::size_t(m_w));
    d.resize(std::size_t(m_w));
    for (int j = 0; j < m_h; ++j) {
      for (int i = 0; i < m_w; ++i) f[std::size_t(i)] = m_d2[index(i, j)];
      edt_1d(f, d);
      for (int i = 0; i < m_w; ++i) m_d2[index(i, j)] = d[std::size_t(i)];
    }
  }

  glm::vec2 m_lo;
  float m_cell;
  int m_w = 1, m_h = 1;
  std::vector<unsigned char> m_marked;
  std::vector<double> m_d2;
};

struct EmptyDisc {
  float radius = 0.0f;
  glm::vec2 centre{0.0f};
};

// The largest empty disc centred in the part of [lo, hi] where `in_region` holds, among
// `strokes` (which may lie outside the box too: they are drawn over the box grown by
// `reach` on each side).
template <class Region>
EmptyDisc largest_empty_disc(const std::vector<Polyline>& strokes, glm::vec2 lo, glm::vec2 hi, float cell,
                             Region in_region, float reach = 0.0f) {
  const glm::vec2 r(reach);
  const StrokeRaster raster(strokes, lo - r, hi + r, cell);
  EmptyDisc best;
  for (int j = 0; j < raster.height(); ++j)
    for (int i = 0; i < raster.width(); ++i) {
      const glm::vec2 c = raster.centre(i, j);
      if (c.x < lo.x || c.x > hi.x || c.y < lo.y || c.y > hi.y || !in_region(c)) continue;
      const float d = raster.distance(i, j);
      if (d > best.radius) best = {d, c};
    }
  return best;
}

// The largest empty disc of an exemplar inside its own extent.
inline EmptyDisc largest_empty_disc_in_extent(const std::vector<Polyline>& strokes, const Extent& e, float cell) {
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (auto p : e.hull) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  lo -= glm::vec2(e.pad);
  hi += glm::vec2(e.pad);
  return largest_empty_disc(strokes, lo, hi, cell, [&](glm::vec2 p) { return in_extent(e, p); }, cell);
}

inline float length_in_box(const std::vector<Polyline>& strokes, glm::vec2 lo, glm::vec2 hi) {
  double total = 0.0;
  for (auto& s : strokes)
    for (std::size_t i = 1; i < s.size(); ++i) {
      // Liang-Barsky clip of the segment to the box.
      const glm::vec2 a = s[i - 1], d = s[i] - s[i - 1];
      float t0 = 0.0f, t1 = 1.0f;
      bool keep = true;
      for (int ax = 0; ax < 2 && keep; ++ax) {
        if (std::abs(d[ax]) < 1e-20f) {
          keep = a[ax] >= lo[ax] && a[ax] <= hi[ax];
          continue;
        }
        float ta = (lo[ax] - a[ax]) / d[ax], tb = (hi[ax] - a[ax]) / d[ax];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        keep = t0 < t1;
      }
      if (keep) total += double(t1 - t0) * glm::length(d);
    }
  return float(total);
}

// Cells (i + n * j) of an n x n grid over [lo, hi] that no stroke passes through.
inline std::vector<int> empty_cells(const std::vector<Polyline>& strokes, glm::vec2 lo, glm::vec2 hi, int n) {
  std::vector<int> hits(std::size_t(n) * std::size_t(n), 0);
  const glm::vec2 size = (hi - lo) / float(n);
  const float step = 0.05f * std::min(size.x, size.y);
  auto hit = [&](glm::vec2 p) {
    const int i = int(std::floor((p.x - lo.x) / size.x)), j = int(std::floor((p.y - lo.y) / size.y));
    if (i >= 0 && i < n && j >= 0 && j < n) hits[std::size_t(j * n + i)] = 1;
  };
  for (auto& s : strokes) {
    if (s.size() == 1) hit(s[0]);
    for (std::size_t i = 1; i < s.size(); ++i) {
      const int m = std::max(1, int(std::ceil(glm::length(s[i] - s[i - 1]) / step)));
      for (int k = 0; k <= m; ++k) hit(glm::mix(s[i - 1], s[i], float(k) / float(m)));
    }
  }
  std::vector<int> out;
  for (int c = 0; c < n * n; ++c)
    if (!hits[std::size_t(c)]) out.push_back(c);
  return out;
}

}  // namespace bs::test
