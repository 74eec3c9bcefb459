#include "synth/support_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>

namespace bs::synth {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

bool finite(glm::vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

float wrap_angle_pi(float a) {
  a = std::fmod(a, kPi);
  if (a < 0.0f) a += kPi;
  if (a >= kPi) a -= kPi;
  return a;
}

glm::vec2 dir_of(float a) { return {std::cos(a), std::sin(a)}; }

// Mean of axial angles (mod pi) through doubled angles, optionally weighted.
float axial_mean(const std::vector<float>& angles, const std::vector<float>* weights = nullptr) {
  double c = 0, s = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    c += w * std::cos(2.0 * angles[i]);
    s += w * std::sin(2.0 * angles[i]);
  }
  if (std::abs(c) + std::abs(s) < 1e-12) return angles.empty() ? 0.0f : angles[0];
  return wrap_angle_pi(float(0.5 * std::atan2(s, c)));
}

struct Stats {
  float mean = 0, std = 0;
};
Stats stats_of(const std::vector<float>& v) {
  Stats s;
  if (v.empty()) return s;
  double m = 0;
  for (float x : v) m += x;
  m /= double(v.size());
  double var = 0;
  for (float x : v) var += (x - m) * (x - m);
  var /= double(v.size());
  s.mean = float(m);
  s.std = float(std::sqrt(var));
  return s;
}

float median_of(std::vector<float> v) {
  if (v.empty()) return 0.0f;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Least squares q = c0 + c1 p (+ c2 p^2). Returns RMS residual; coefficients in c.
float fit_poly(const std::vector<glm::vec2>& pq, int degree, float c[3]) {
  c[0] = c[1] = c[2] = 0.0f;
  const std::size_t n = pq.size();
  if (n == 0) return 0.0f;
  if (n == 1 || degree == 0) {
    double m = 0;
    for (auto& v : pq) m += v.y;
    c[0] = float(m / double(n));
  } else {
    const int d = std::min<int>(degree, int(n) - 1);
    // Normal equations, solved by Gaussian elimination with partial pivoting (3x3 at most).
    double A[3][4] = {};
    for (auto& v : pq) {
      double pw[5] = {1, v.x, double(v.x) * v.x, double(v.x) * v.x * v.x, double(v.x) * v.x * v.x * v.x};
      for (int r = 0; r <= d; ++r) {
        for (int k = 0; k <= d; ++k) A[r][k] += pw[r + k];
        A[r][3] += pw[r] * v.y;
      }
    }
    const int m = d + 1;
    double x[3] = {0, 0, 0};
    bool ok = true;
    for (int col = 0; col < m && ok; ++col) {
      int piv = col;
      for (int r = col + 1; r < m; ++r)
        if (std::abs(A[r][col]) > std::abs(A[piv][col])) piv = r;
      if (std::abs(A[piv][col]) < 1e-12) { ok = false; break; }
      if (piv != col)
        for (int k = 0; k < 4; ++k) std::swap(A[piv][k], A[col][k]);
      for (int r = 0; r < m; ++r) {
        if (r == col) continue;
        const double f = A[r][col] / A[col][col];
        for (int k = col; k < 4; ++k) A[r][k] -= f * A[col][k];
      }
    }
    if (ok) {
      for (int r = 0; r < m; ++r) x[r] = A[r][3] / A[r][r];
      for (int r = 0; r < m; ++r) c[r] = float(x[r]);
    } else {
      double mm = 0;
      for (auto& v : pq) mm += v.y;
      c[0] = float(mm / double(n));
    }
  }
  double r2 = 0;
  for (auto& v : pq) {
    const double e = v.y - (c[0] + c[1] * v.x + c[2] * v.x * v.x);
    r2 += e * e;
  }
  return float(std::sqrt(r2 / double(n)));
}

// PCA of weighted points: returns the main-axis angle in [0, pi) and sqrt(l2/l1).
void pca(const std::vector<glm::vec2>& pts, const std::vector<float>& w, glm::vec2& mean, float& angle,
         float& anisotropy) {
  double sw = 0, mx = 0, my = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    sw += w[i];
    mx += w[i] * pts[i].x;
    my += w[i] * pts[i].y;
  }
  if (sw <= 0) {
    mean = pts.empty() ? glm::vec2(0) : pts[0];
    angle = 0;
    anisotropy = 1;
    return;
  }
  mx /= sw;
  my /= sw;
  double cxx = 0, cxy = 0, cyy = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double dx = pts[i].x - mx, dy = pts[i].y - my;
    cxx += w[i] * dx * dx;
    cxy += w[i] * dx * dy;
    cyy += w[i] * dy * dy;
  }
  mean = {float(mx), float(my)};
  const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
  const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
  const double l1 = tr / 2 + disc, l2 = std::max(0.0, tr / 2 - disc);
  angle = wrap_angle_pi(float(0.5 * std::atan2(2 * cxy, cxx - cyy)));
  anisotropy = l1 > 1e-20 ? float(std::sqrt(l2 / l1)) : 1.0f;
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(std::size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
    return i;
  }
};

// An item to cluster at some level: a centre, a direction, its extents in its own frame,
// and a "size" (lg for elements, along-extent for supports).
struct Item {
  glm::vec2 center;
  float angle;
  float along_min, along_max;  // along its own direction, relative to center
  float width;                 // lateral width (bands) or element across-extent
  float inner_spacing;         // bands: mean lateral spacing of children; else 0
  float size;
};

Item item_of_element(const StrokeElement& e) {
  return {e.center, e.angle, -0.5f * e.length, 0.5f * e.length, e.across, 0.0f, e.length};
}

Item item_of_support(const Support& s) {
  const float mid = 0.5f * (s.extent_min + s.extent_max);
  const float half_w = 0.5f * (s.width_max - s.width_min);
  const glm::vec2 c = s.origin + mid * s.direction + (0.5f * (s.width_min + s.width_max)) * s.normal;
  return {c,
          s.angle,
          s.extent_min - mid,
          s.extent_max - mid,
          2.0f * half_w,
          s.kind == SupportKind::band ? s.ribbon.spacing_mean : 0.0f,
          s.extent_max - s.extent_min};
}

// Builds the frame, fit and ribbon of a support from its children items.
// arrangement_along: children follow each other along u (chains) or lie across it (bands).
void build_support(Support& s, const std::vector<Item>& items, bool arrangement_along, float curve_residual_abs,
                   bool allow_curve, float angle_override_valid, float angle_override) {
  const std::size_t n = items.size();
  std::vector<glm::vec2> centers(n);
  std::vector<float> angles(n), weights(n);
  glm::vec2 mean(0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    centers[i] = items[i].center;
    angles[i] = items[i].angle;
    weights[i] = std::max(items[i].size, 1e-6f);
    mean += items[i].center;
  }
  mean /= float(std::max<std::size_t>(n, 1));
  float a;
  if (angle_override_valid > 0.0f) {
    a = angle_override;
  } else if (arrangement_along && n >= 2) {
    // The chain's axis is the line through its centres, oriented like its elements.
    std::vector<float> ones(n, 1.0f);
    glm::vec2 m;
    float aniso;
    pca(centers, ones, m, a, aniso);
  } else {
    a = axial_mean(angles, &weights);
  }
  s.angle = wrap_angle_pi(a);
  s.direction = dir_of(s.angle);
  s.normal = {-s.direction.y, s.direction.x};
  s.origin = mean;
  const glm::vec2 arr = arrangement_along ? s.direction : s.normal;
  const glm::vec2 oth = arrangement_along ? s.normal : s.direction;
  std::vector<glm::vec2> pq(n);
  for (std::size_t i = 0; i < n; ++i) pq[i] = {glm::dot(centers[i] - mean, arr), glm::dot(centers[i] - mean, oth)};
  float c[3];
  float res = fit_poly(pq, 1, c);
  s.shape = SupportShape::linear;
  if (allow_curve && n >= 4 && res > curve_residual_abs) {
    float c2[3];
    const float res2 = fit_poly(pq, 2, c2);
    if (res2 < 0.5f * res) {
      res = res2;
      for (int k = 0; k < 3; ++k) c[k] = c2[k];
      s.shape = SupportShape::curved;
    }
  }
  for (int k = 0; k < 3; ++k) s.curve[k] = c[k];
  s.fit_residual = res;

  s.child_coords = pq;
  s.child_angles.resize(n);
  std::vector<float> rel(n), offs(n), lens(n);
  for (std::size_t i = 0; i < n; ++i) {
    float ref = s.angle;
    if (arrangement_along) ref = wrap_angle_pi(s.angle + std::atan(c[1] + 2.0f * c[2] * pq[i].x));
    rel[i] = axial_difference(items[i].angle, ref);
    s.child_angles[i] = rel[i];
    offs[i] = pq[i].y - (c[0] + c[1] * pq[i].x + c[2] * pq[i].x * pq[i].x);
    lens[i] = items[i].size;
  }
  std::vector<float> ps(n);
  for (std::size_t i = 0; i < n; ++i) ps[i] = pq[i].x;
  std::sort(ps.begin(), ps.end());
  std::vector<float> gaps;
  for (std::size_t i = 1; i < n; ++i) gaps.push_back(ps[i] - ps[i - 1]);
  Ribbon& r = s.ribbon;
  r.count = int(n);
  const Stats g = stats_of(gaps), o = stats_of(offs), an = stats_of(rel), le = stats_of(lens);
  r.spacing_mean = g.mean;
  r.spacing_std = g.std;
  r.offset_mean = o.mean;
  r.offset_std = o.std;
  r.angle_mean = an.mean;
  r.angle_std = an.std;
  r.length_mean = le.mean;
  r.length_std = le.std;
  r.p_min = n ? ps.front() : 0.0f;
  r.p_max = n ? ps.back() : 0.0f;

  // Extents of the children's geometry in the frame.
  float emin = 1e30f, emax = -1e30f, wmin = 1e30f, wmax = -1e30f;
  for (std::size_t i = 0; i < n; ++i) {
    const glm::vec2 d = centers[i] - mean;
    const float pu = glm::dot(d, s.direction), pn = glm::dot(d, s.normal);
    const glm::vec2 ci = dir_of(items[i].angle);
    const float cu = std::abs(glm::dot(ci, s.direction)), cn = std::abs(glm::dot(ci, s.normal));
    const float h = 0.5f * (items[i].along_max - items[i].along_min), hw = 0.5f * items[i].width;
    emin = std::min(emin, pu - h * cu - hw * cn);
    emax = std::max(emax, pu + h * cu + hw * cn);
    wmin = std::min(wmin, pn - h * cn - hw * cu);
    wmax = std::max(wmax, pn + h * cn + hw * cu);
  }
  if (n == 0) emin = emax = wmin = wmax = 0.0f;
  s.extent_min = emin;
  s.extent_max = emax;
  s.width_min = wmin;
  s.width_max = wmax;
}

// Level 0: is this set of elements still one chain?
bool chain_valid(const std::vector<StrokeElement>& el, const std::vector<int>& members,
                 const SupportAnalysisSettings& st) {
  std::vector<Item> items;
  float s = 0;
  for (int m : members) {
    items.push_back(item_of_element(el[std::size_t(m)]));
    s += el[std::size_t(m)].length;
  }
  s /= float(members.size());
  Support sup;
  build_support(sup, items, true, st.curve_residual * s, true, 0.0f, 0.0f);
  if (sup.fit_residual > st.chain_lateral * s) return false;
  for (float a : sup.child_angles)
    if (std::abs(a) > st.chain_angle) return false;
  // consecutive gaps along the chain, end to end
  std::vector<std::pair<float, float>> pl;
  for (std::size_t i = 0; i < members.size(); ++i) pl.push_back({sup.child_coords[i].x, items[i].size});
  std::sort(pl.begin(), pl.end());
  for (std::size_t i = 1; i < pl.size(); ++i) {
    const float gap = pl[i].first - pl[i - 1].first - 0.5f * (pl[i].second + pl[i - 1].second);
    if (gap > st.chain_gap * s || gap < -st.chain_overlap * s) return false;
  }
  return true;
}

}  // namespace

float axial_difference(float a, float b) {
  float d = std::fmod(a - b, kPi);
  if (d < -0.5f * kPi) d += kPi;
  if (d >= 0.5f * kPi) d -= kPi;
  return d;
}

StrokeElement describe_element(const ExemplarStroke& stroke, float point_anisotropy) {
  StrokeElement e;
  std::vector<glm::vec2> pts;
  for (auto& p : stroke.points)
    if (finite(p)) pts.push_back(p);
  if (pts.empty()) return e;
  std::vector<glm::vec2> mids;
  std::vector<float> w;
  float arc = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const float l = glm::length(pts[i] - pts[i - 1]);
    if (l <= 0) continue;
    mids.push_back(0.5f * (pts[i] + pts[i - 1]));
    w.push_back(l);
    arc += l;
  }
  if (mids.empty()) {  // a dot
    e.center = pts[0];
    e.point_like = true;
    e.anisotropy = 1.0f;
    return e;
  }
  glm::vec2 mean;
  pca(mids, w, mean, e.angle, e.anisotropy);
  e.direction = dir_of(e.angle);
  const glm::vec2 nrm{-e.direction.y, e.direction.x};
  float pmin = 1e30f, pmax = -1e30f, qmin = 1e30f, qmax = -1e30f;
  for (auto& p : pts) {
    const float u = glm::dot(p - mean, e.direction), v = glm::dot(p - mean, nrm);
    pmin = std::min(pmin, u);
    pmax = std::max(pmax, u);
    qmin = std::min(qmin, v);
    qmax = std::max(qmax, v);
  }
  e.length = pmax - pmin;
  e.across = qmax - qmin;
  e.center = mean + (0.5f * (pmin + pmax)) * e.direction + (0.5f * (qmin + qmax)) * nrm;
  float turn = 0;
  for (std::size_t i = 2; i < pts.size(); ++i) {
    const glm::vec2 a = pts[i - 1] - pts[i - 2], b = pts[i] - pts[i - 1];
    if (glm::dot(a, a) <= 0 || glm::dot(b, b) <= 0) continue;
    turn += std::abs(std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b)));
  }
  e.curvature = arc > 0 ? turn / arc : 0.0f;
  // A closed scribble (a drawn dot) is isotropic even when its PCA is not quite.
  e.point_like = e.anisotropy > point_anisotropy;
  return e;
}

SupportTree analyse_supports(const Exemplar& ex, const SupportAnalysisSettings& st) {
  SupportTree tree;
  int skipped = 0;
  std::vector<int> elem_stroke;
  for (std::size_t i = 0; i < ex.strokes.size(); ++i) {
    StrokeElement e = describe_element(ex.strokes[i], st.point_anisotropy);
    bool any = false;
    for (auto& p : ex.strokes[i].points) any = any || finite(p);
    if (!any) {
      ++skipped;
      continue;
    }
    e.stroke = int(i);
    tree.elements.push_back(e);
  }
  if (skipped) tree.note += std::to_string(skipped) + " stroke(s) without a finite point skipped. ";
  tree.frame_min = ex.frame_min;
  tree.frame_max = ex.frame_max;
  const bool frame_ok = finite(ex.frame_min) && finite(ex.frame_max) && ex.frame_max.x > ex.frame_min.x &&
                        ex.frame_max.y > ex.frame_min.y;
  if (!frame_ok) {
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (auto& s : ex.strokes)
      for (auto& p : s.points)
        if (finite(p)) {
          lo = glm::min(lo, p);
          hi = glm::max(hi, p);
        }
    if (lo.x > hi.x) {
      lo = glm::vec2(0.0f);
      hi = glm::vec2(1.0f);
    }
    const glm::vec2 pad = glm::max(0.05f * (hi - lo), glm::vec2(0.5f * std::max(hi.x - lo.x, hi.y - lo.y) + 1e-3f) * 0.1f);
    tree.frame_min = lo - pad;
    tree.frame_max = hi + pad;
    tree.note += "degenerate frame replaced by the strokes' bounding box. ";
  }
  tree.extent = exemplar_extent(ex.strokes, tree.frame_min, tree.frame_max);
  const auto& el = tree.elements;
  const int ne = int(el.size());
  tree.lowest_support.assign(std::size_t(ne), -1);

  // ---- level 0: chains
  std::vector<int> elong;
  for (int i = 0; i < ne; ++i)
    if (!el[std::size_t(i)].point_like) elong.push_back(i);
  struct Cand {
    float d;
    int i, j;
  };
  std::vector<Cand> cands;
  for (std::size_t a = 0; a < elong.size(); ++a)
    for (std::size_t b = a + 1; b < elong.size(); ++b) {
      const StrokeElement &ei = el[std::size_t(elong[a])], &ej = el[std::size_t(elong[b])];
      const float s = 0.5f * (ei.length + ej.length);
      if (s <= 0) continue;
      const float dth = std::abs(axial_difference(ei.angle, ej.angle));
      if (dth >= st.chain_angle) continue;
      const glm::vec2 d = ej.center - ei.center;
      const glm::vec2 ni{-ei.direction.y, ei.direction.x}, nj{-ej.direction.y, ej.direction.x};
      const float lat = std::max(std::abs(glm::dot(d, ni)), std::abs(glm::dot(d, nj)));
      if (lat >= st.chain_lateral * s) continue;
      const glm::vec2 u = dir_of(axial_mean({ei.angle, ej.angle}));
      const float gap = std::abs(glm::dot(d, u)) - s;
      if (gap > st.chain_gap * s || gap < -st.chain_overlap * s) continue;
      const float D = lat / (st.chain_lateral * s) + dth / st.chain_angle + std::max(gap, 0.0f) / (st.chain_gap * s);
      cands.push_back({D, elong[a], elong[b]});
    }
  std::sort(cands.begin(), cands.end(), [](const Cand& x, const Cand& y) {
    return x.d != y.d ? x.d < y.d : (x.i != y.i ? x.i < y.i : x.j < y.j);
  });
  UnionFind uf(ne);
  std::vector<std::vector<int>> members(static_cast<std::size_t>(ne));
  for (int i = 0; i < ne; ++i) members[std::size_t(i)] = {i};
  for (const Cand& c : cands) {
    const int ri = uf.find(c.i), rj = uf.find(c.j);
    if (ri == rj) continue;
    std::vector<int> merged = members[std::size_t(ri)];
    merged.insert(merged.end(), members[std::size_t(rj)].begin(), members[std::size_t(rj)].end());
    std::sort(merged.begin(), merged.end());
    if (!chain_valid(el, merged, st)) continue;
    const int lo = std::min(ri, rj), hi = std::max(ri, rj);
    uf.parent[std::size_t(hi)] = lo;
    members[std::size_t(lo)] = std::move(merged);
    members[std::size_t(hi)].clear();
  }
  std::vector<int> level_items;  // support indices at the current level
  std::vector<float> elem_lengths;
  for (int i : elong) {
    if (uf.find(i) != i) continue;
    Support s;
    s.kind = SupportKind::chain;
    s.level = 0;
    s.children = members[std::size_t(i)];
    std::vector<Item> items;
    float len = 0;
    for (int m : s.children) {
      items.push_back(item_of_element(el[std::size_t(m)]));
      len += el[std::size_t(m)].length;
    }
    len /= float(s.children.size());
    if (s.children.size() == 1)
      build_support(s, items, true, 0.0f, false, 1.0f, el[std::size_t(s.children[0])].angle);
    else
      build_support(s, items, true, st.curve_residual * len, true, 0.0f, 0.0f);
    // A single element: its own shape tells linear from curved.
    if (s.children.size() == 1 && el[std::size_t(s.children[0])].curvature * el[std::size_t(s.children[0])].length > 0.3f)
      s.shape = SupportShape::curved;
    const int id = int(tree.supports.size());
    for (int m : s.children) tree.lowest_support[std::size_t(m)] = id;
    tree.supports.push_back(std::move(s));
    level_items.push_back(id);
  }
  for (int i : elong) elem_lengths.push_back(el[std::size_t(i)].length);
  const float median_lg = median_of(elem_lengths);

  // ---- levels >= 1: bands
  for (int level = 1; level <= st.max_levels && level_items.size() >= 2; ++level) {
    const int n = int(level_items.size());
    std::vector<Item> items(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) items[std::size_t(i)] = item_of_support(tree.supports[std::size_t(level_items[std::size_t(i)])]);
    float mean_w = 0, mean_sp = 0;
    for (auto& it : items) {
      mean_w += it.width;
      mean_sp += it.inner_spacing;
    }
    mean_w /= float(n);
    mean_sp /= float(n);
    const float gap_max = level == 1 ? st.band_gap * median_lg : st.group_gap * (mean_w + mean_sp);
    if (gap_max <= 0) break;
    std::vector<Cand> bc;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const Item &a = items[std::size_t(i)], &b = items[std::size_t(j)];
        const float dth = std::abs(axial_difference(a.angle, b.angle));
        if (dth >= st.band_angle) continue;
        const float ang = axial_mean({a.angle, b.angle});
        const glm::vec2 u = dir_of(ang), nn{-u.y, u.x};
        const glm::vec2 d = b.center - a.center;
        const float along = glm::dot(d, u);
        const float ha = 0.5f * (a.along_max - a.along_min), hb = 0.5f * (b.along_max - b.along_min);
        if (std::abs(along) > ha + hb) continue;  // no overlap along: not side by side
        const float lat = std::abs(glm::dot(d, nn)) - 0.5f * (a.width + b.width) * (level == 1 ? 0.0f : 1.0f);
        if (lat > gap_max) continue;
        bc.push_back({std::max(lat, 0.0f) / gap_max + dth / st.band_angle, i, j});
      }
    std::sort(bc.begin(), bc.end(), [](const Cand& x, const Cand& y) {
      return x.d != y.d ? x.d < y.d : (x.i != y.i ? x.i < y.i : x.j < y.j);
    });
    UnionFind buf(n);
    std::vector<std::vector<int>> mem(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) mem[std::size_t(i)] = {i};
    auto valid = [&](const std::vector<int>& m) {
      std::vector<float> angs, ws;
      for (int k : m) {
        angs.push_back(items[std::size_t(k)].angle);
        ws.push_back(std::max(items[std::size_t(k)].size, 1e-6f));
      }
      const float ang = axial_mean(angs, &ws);
      for (float a : angs)
        if (std::abs(axial_difference(a, ang)) > st.band_angle) return false;
      const glm::vec2 u = dir_of(ang), nn{-u.y, u.x};
      std::vector<std::pair<float, float>> lat;
      for (int k : m) lat.push_back({glm::dot(items[std::size_t(k)].center, nn), items[std::size_t(k)].width});
      std::sort(lat.begin(), lat.end());
      float gmin = 1e30f, gmax = 0.0f;
      for (std::size_t k = 1; k < lat.size(); ++k) {
        float g = lat[k].first - lat[k - 1].first;
        if (level > 1) g -= 0.5f * (lat[k].second + lat[k - 1].second);
        if (g > gap_max) return false;
        gmin = std::min(gmin, std::max(g, 0.0f));
        gmax = std::max(gmax, g);
      }
      // Regular spacing: a gap much wider than the others is the next scale (bands
      // repeating), left to the next level.
      if (lat.size() >= 3 && gmax > st.band_regularity * std::max(gmin, 1e-6f)) return false;
      return true;
    };
    bool merged_any = false;
    for (const Cand& c : bc) {
      const int ri = buf.find(c.i), rj = buf.find(c.j);
      if (ri == rj) continue;
      std::vector<int> m = mem[std::size_t(ri)];
      m.insert(m.end(), mem[std::size_t(rj)].begin(), mem[std::size_t(rj)].end());
      std::sort(m.begin(), m.end());
      if (!valid(m)) continue;
      const int lo = std::min(ri, rj), hi = std::max(ri, rj);
      buf.parent[std::size_t(hi)] = lo;
      mem[std::size_t(lo)] = std::move(m);
      mem[std::size_t(hi)].clear();
      merged_any = true;
    }
    if (!merged_any) break;
    std::vector<int> next;
    for (int i = 0; i < n; ++i) {
      if (buf.find(i) != i) continue;
      if (mem[std::size_t(i)].size() == 1) {
        next.push_back(level_items[std::size_t(i)]);  // promoted unchanged
        continue;
      }
      Support s;
      s.kind = SupportKind::band;
      s.level = level;
      std::vector<Item> its;
      for (int k : mem[std::size_t(i)]) {
        s.children.push_back(level_items[std::size_t(k)]);
        its.push_back(items[std::size_t(k)]);
      }
      float sz = 0;
      for (auto& it : its) sz += it.size;
      build_support(s, its, false, st.curve_residual * sz / float(its.size()), true, 0.0f, 0.0f);
      next.push_back(int(tree.supports.size()));
      tree.supports.push_back(std::move(s));
    }
    level_items = std::move(next);
  }

  // ---- points
  std::vector<int> pts;
  for (int i = 0; i < ne; ++i)
    if (el[std::size_t(i)].point_like) pts.push_back(i);
  if (!pts.empty()) {
    Support s;
    s.kind = SupportKind::points;
    s.shape = SupportShape::point;
    s.children = pts;
    s.density = float(pts.size()) / tree.extent.area;
    s.min_distance = std::sqrt(kPoissonPacking / s.density);
    std::vector<Item> its;
    for (int i : pts) its.push_back(item_of_element(el[std::size_t(i)]));
    build_support(s, its, false, 0.0f, false, 1.0f, 0.0f);
    s.shape = SupportShape::point;
    const int id = int(tree.supports.size());
    for (int i : pts) tree.lowest_support[std::size_t(i)] = id;
    tree.supports.push_back(std::move(s));
    level_items.push_back(id);
  }

  Support root;
  root.kind = SupportKind::root;
  root.level = 0;
  for (int i : level_items) root.level = std::max(root.level, tree.supports[std::size_t(i)].level + 1);
  root.children = level_items;
  root.origin = 0.5f * (tree.frame_min + tree.frame_max);
  tree.root = int(tree.supports.size());
  tree.supports.push_back(std::move(root));
  return tree;
}

}  // namespace bs::synth
