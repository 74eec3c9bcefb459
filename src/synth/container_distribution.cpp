#include "synth/container_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.hpp"

namespace bs::synth {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

bool finite3(glm::vec3 p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

float axial_diff(float a, float b) {
  float d = std::fmod(a - b, kPi);
  if (d < -0.5f * kPi) d += kPi;
  if (d >= 0.5f * kPi) d -= kPi;
  return d;
}

void mean_std(const std::vector<float>& v, float& m, float& s) {
  m = s = 0.0f;
  if (v.empty()) return;
  double a = 0;
  for (float x : v) a += x;
  a /= double(v.size());
  double q = 0;
  for (float x : v) q += (x - a) * (x - a);
  m = float(a);
  s = float(std::sqrt(q / double(v.size())));
}

// In-plane value grid over the bounds, nodes at lo + (i, j) * cell.
struct Grid {
  int nx = 0, ny = 0;
  float cell = 1.0f;
  glm::vec2 lo{0.0f};
  std::vector<float> v;
  float vmax = -1e30f;
  float at(int i, int j) const { return v[std::size_t(j) * std::size_t(nx) + std::size_t(i)]; }
  glm::vec2 pos(int i, int j) const { return lo + glm::vec2(float(i), float(j)) * cell; }
};

Grid build_grid(const FieldView& f, float plane_z, int resolution) {
  Grid g;
  const glm::vec2 lo{f.bounds_min.x, f.bounds_min.y}, hi{f.bounds_max.x, f.bounds_max.y};
  const glm::vec2 size = hi - lo;
  if (!(size.x > 0 && size.y > 0) || !std::isfinite(size.x) || !std::isfinite(size.y)) return g;
  resolution = std::clamp(resolution, 8, 1024);
  g.cell = std::max(size.x, size.y) / float(resolution);
  g.nx = int(std::floor(size.x / g.cell)) + 1;
  g.ny = int(std::floor(size.y / g.cell)) + 1;
  g.lo = lo;
  g.v.resize(std::size_t(g.nx) * std::size_t(g.ny));
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const glm::vec2 p = g.pos(i, j);
      float val = f.value({p.x, p.y, plane_z});
      if (!std::isfinite(val)) val = -1e30f;
      g.v[std::size_t(j) * std::size_t(g.nx) + std::size_t(i)] = val;
      g.vmax = std::max(g.vmax, val);
    }
  return g;
}

glm::vec2 grad2(const FieldView& f, glm::vec2 p, float z) {
  const glm::vec3 g = f.gradient({p.x, p.y, z});
  return finite3(g) ? glm::vec2(g.x, g.y) : glm::vec2(0.0f);
}

ContainerAnalysis analyse_impl(const FieldView& field, const std::vector<ContainerElement>& elems,
                               const std::vector<int>& valid, const ContainerSettings& st, const Grid* grid) {
  ContainerAnalysis a;
  if (valid.empty()) return a;
  const float z0 = st.plane_z;
  std::vector<float> val(elems.size(), 0.0f), gm(elems.size(), 0.0f);
  float rsum = 0;
  std::vector<float> gms;
  for (int i : valid) {
    const glm::vec3 p = elems[std::size_t(i)].position;
    val[std::size_t(i)] = field.value({p.x, p.y, z0});
    gm[std::size_t(i)] = glm::length(grad2(field, {p.x, p.y}, z0));
    gms.push_back(gm[std::size_t(i)]);
    rsum += elems[std::size_t(i)].radius;
  }
  a.mean_radius = rsum / float(valid.size());
  std::sort(gms.begin(), gms.end());
  const float g_floor = 0.25f * gms[gms.size() / 2] + 1e-12f;
  std::vector<int> order = valid;
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return val[std::size_t(x)] < val[std::size_t(y)]; });
  std::vector<std::vector<int>> groups{{order[0]}};
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int p = order[k - 1], c = order[k];
    const float g = 0.5f * (std::max(gm[std::size_t(p)], g_floor) + std::max(gm[std::size_t(c)], g_floor));
    if (val[std::size_t(c)] - val[std::size_t(p)] > st.iso_gap * a.mean_radius * g)
      groups.push_back({c});
    else
      groups.back().push_back(c);
  }
  std::vector<float> spacing_means;
  for (auto& gr : groups) {
    IsoCluster c;
    c.elements = gr;
    std::vector<float> vs, ds;
    glm::vec2 cen(0.0f);
    for (int i : gr) {
      vs.push_back(val[std::size_t(i)]);
      ds.push_back(elems[std::size_t(i)].position.z - z0);
      cen += glm::vec2(elems[std::size_t(i)].position);
    }
    cen /= float(gr.size());
    mean_std(vs, c.value_mean, c.value_std);
    mean_std(ds, c.depth_mean, c.depth_std);
    glm::vec2 g = grad2(field, cen, z0);
    glm::vec2 t = glm::length(g) > 1e-12f ? glm::normalize(glm::vec2(g.y, -g.x)) : glm::vec2(1, 0);
    // Spacing along the iso-line: each element's nearest cluster neighbour lying roughly
    // along its local tangent. One iso-value can be several pieces (both sides of a
    // tube), so ordering all of them along one axis would mix the pieces.
    std::vector<float> sp;
    for (int i : gr) {
      const glm::vec2 pi = glm::vec2(elems[std::size_t(i)].position);
      const glm::vec2 gi = grad2(field, pi, z0);
      const float gl = glm::length(gi);
      float best = 1e30f;
      for (int j : gr) {
        if (j == i) continue;
        const glm::vec2 d = glm::vec2(elems[std::size_t(j)].position) - pi;
        const float dl = glm::length(d);
        if (dl <= 0) continue;
        if (gl > 1e-12f && std::abs(glm::dot(d, gi / gl)) > 0.5f * dl) continue;
        best = std::min(best, dl);
      }
      if (best < 1e29f) sp.push_back(best);
    }
    mean_std(sp, c.spacing_mean, c.spacing_std);
    if (!sp.empty()) spacing_means.push_back(c.spacing_mean);
    std::vector<float> rel;
    for (int i : gr) {
      const glm::vec3 p = elems[std::size_t(i)].position;
      const glm::vec2 gi = grad2(field, {p.x, p.y}, z0);
      const float tang = glm::length(gi) > 1e-12f ? std::atan2(-gi.x, gi.y) : std::atan2(t.y, t.x);
      rel.push_back(axial_diff(elems[std::size_t(i)].orientation, tang));
    }
    c.relative_angles = rel;
    float rm;
    mean_std(rel, rm, c.angle_std);
    a.clusters.push_back(std::move(c));
  }
  float default_spacing = 2.5f * a.mean_radius;
  if (!spacing_means.empty()) {
    float s = 0;
    for (float x : spacing_means) s += x;
    default_spacing = s / float(spacing_means.size());
  }
  for (auto& c : a.clusters)
    if (c.elements.size() < 2) {
      c.spacing_mean = default_spacing;
      c.spacing_std = 0.1f * default_spacing;
    }
  if (a.clusters.size() >= 2) {
    std::vector<float> dv;
    for (std::size_t k = 1; k < a.clusters.size(); ++k) dv.push_back(a.clusters[k].value_mean - a.clusters[k - 1].value_mean);
    mean_std(dv, a.value_spacing_mean, a.value_spacing_std);
    // Level-1 extension across: more iso-lines above the exemplar's highest, up to the
    // field's maximum (thicker parts of the container than the exemplar's).
    if (st.extend_values && grid && a.value_spacing_mean > 0) {
      const IsoCluster top = a.clusters.back();
      float v = top.value_mean + a.value_spacing_mean;
      int guard = 0;
      while (v < grid->vmax - 0.25f * a.value_spacing_mean && guard++ < 64) {
        IsoCluster c = top;
        c.value_mean = v;
        c.extension = true;
        a.clusters.push_back(c);
        v += a.value_spacing_mean;
      }
    }
  }
  return a;
}

struct Placed {
  glm::vec3 p;
  float r;
};

class Distributor {
public:
  Distributor(const FieldView& f, const std::vector<ContainerElement>& el, const ContainerSettings& st,
              ContainerResult& out, const Grid& grid)
      : m_f(f), m_el(el), m_st(st), m_out(out), m_grid(grid), m_rng(st.seed) {
    float rmax = 0;
    for (auto& e : el)
      if (std::isfinite(e.radius)) rmax = std::max(rmax, e.radius);
    m_hash_cell = std::max(2.0f * rmax, m_grid.cell);
    m_hx = std::max(1, int(std::ceil((f.bounds_max.x - f.bounds_min.x) / m_hash_cell)) + 1);
    m_hy = std::max(1, int(std::ceil((f.bounds_max.y - f.bounds_min.y) / m_hash_cell)) + 1);
    m_hash.resize(std::size_t(m_hx) * std::size_t(m_hy));
  }

  bool inside_sphere(glm::vec3 c, float r) const {
    const float iso = m_f.iso;
    auto in = [&](glm::vec3 p) {
      const float v = m_f.value(p);
      return std::isfinite(v) && v > iso;
    };
    if (!in(c)) return false;
    const glm::vec3 d[6] = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
    for (auto& o : d)
      if (!in(c + o)) return false;
    return true;
  }

  void hash_cell(glm::vec3 p, int& i, int& j) const {
    i = std::clamp(int((p.x - m_f.bounds_min.x) / m_hash_cell), 0, m_hx - 1);
    j = std::clamp(int((p.y - m_f.bounds_min.y) / m_hash_cell), 0, m_hy - 1);
  }

  bool overlaps(glm::vec3 p, float r) const {
    int i, j;
    hash_cell(p, i, j);
    for (int b = std::max(0, j - 1); b <= std::min(m_hy - 1, j + 1); ++b)
      for (int a = std::max(0, i - 1); a <= std::min(m_hx - 1, i + 1); ++a)
        for (const Placed& q : m_hash[std::size_t(b) * std::size_t(m_hx) + std::size_t(a)]) {
          const float pen = (r + q.r) - glm::length(p - q.p);
          if (pen > m_st.overlap_tolerance * std::min(r, q.r)) return true;
        }
    return false;
  }

  void commit(const ContainerClone& c) {
    int i, j;
    hash_cell(c.position, i, j);
    m_hash[std::size_t(j) * std::size_t(m_hx) + std::size_t(i)].push_back({c.position, c.radius});
    m_out.clones.push_back(c);
    if (m_st.on_clone) m_st.on_clone(m_out.clones.back());
  }

  bool full() const { return m_out.clones.size() >= m_st.max_clones; }

  bool run(const std::vector<int>& valid) {
    // The person's own elements are placed first - in their own plane only.
    for (int i : valid) {
      if (full() || m_st.analysis) break;
      const ContainerElement& e = m_el[std::size_t(i)];
      ContainerClone c{e.position, e.radius, e.orientation, e.shape_id, -1, i, true};
      for (std::size_t k = 0; k < m_out.analysis.clusters.size(); ++k)
        for (int m : m_out.analysis.clusters[k].elements)
          if (m == i && !m_out.analysis.clusters[k].extension) c.cluster = int(k);
      commit(c);
    }
    const std::size_t nc = m_out.analysis.clusters.size();
    for (std::size_t k = 0; k < nc; ++k) {
      if (m_st.job.cancelled()) return false;
      Rng rng = m_rng.fork(k + 1);
      run_cluster(int(k), rng);
      if (m_st.job.cancelled()) return false;
      m_st.job.report(float(k + 1) / float(nc));
    }
    return true;
  }

private:
  // Newton steps along the gradient to value `target`; false when the iso-line is lost.
  bool project(glm::vec2& p, float target, float max_move) const {
    for (int it = 0; it < std::max(1, m_st.newton_steps); ++it) {
      const float v = m_f.value({p.x, p.y, m_st.plane_z});
      const glm::vec2 g = grad2(m_f, p, m_st.plane_z);
      const float g2 = glm::dot(g, g);
      if (!std::isfinite(v) || g2 < 1e-20f) return false;
      glm::vec2 d = -(v - target) * g / g2;
      const float dl = glm::length(d);
      if (dl > max_move) d *= max_move / dl;
      p += d;
    }
    const float v = m_f.value({p.x, p.y, m_st.plane_z});
    const glm::vec2 g = grad2(m_f, p, m_st.plane_z);
    const float gl = glm::length(g);
    return gl > 1e-10f && std::abs(v - target) / gl < 0.25f * max_move + 0.05f * m_grid.cell;
  }

  bool in_bounds(glm::vec2 p) const {
    return p.x >= m_f.bounds_min.x && p.x <= m_f.bounds_max.x && p.y >= m_f.bounds_min.y && p.y <= m_f.bounds_max.y;
  }

  glm::vec2 tangent(glm::vec2 p, glm::vec2 prev) const {
    const glm::vec2 g = grad2(m_f, p, m_st.plane_z);
    const float gl = glm::length(g);
    if (gl < 1e-12f) return prev;
    glm::vec2 t{g.y / gl, -g.x / gl};  // cross(grad, z) in the plane
    if (glm::dot(t, prev) < 0) t = -t;
    return t;
  }

  int node_index(glm::vec2 p) const {
    const int i = int(std::lround((p.x - m_grid.lo.x) / m_grid.cell));
    const int j = int(std::lround((p.y - m_grid.lo.y) / m_grid.cell));
    if (i < 0 || j < 0 || i >= m_grid.nx || j >= m_grid.ny) return -1;
    return j * m_grid.nx + i;
  }

  void mark(std::vector<int>& marks, glm::vec2 p, float radius, int walk) const {
    const int r = int(std::ceil(radius / m_grid.cell));
    const int ci = int(std::lround((p.x - m_grid.lo.x) / m_grid.cell));
    const int cj = int(std::lround((p.y - m_grid.lo.y) / m_grid.cell));
    for (int j = std::max(0, cj - r); j <= std::min(m_grid.ny - 1, cj + r); ++j)
      for (int i = std::max(0, ci - r); i <= std::min(m_grid.nx - 1, ci + r); ++i) {
        int& m = marks[std::size_t(j) * std::size_t(m_grid.nx) + std::size_t(i)];
        if (m < 0) m = walk;
      }
  }

  void try_clone(int k, const IsoCluster& c, glm::vec2 p, glm::vec2 t, float spacing, std::size_t seq, Rng& rng) {
    if (full()) return;
    const std::size_t n = c.elements.size();
    const std::size_t ti = seq % n;
    const ContainerElement& tmpl = m_el[std::size_t(c.elements[ti])];
    // Perturbation: along the tangent, and across through a value offset.
    glm::vec2 q = p + float(rng.normal(0.0, m_st.perturb * spacing)) * t;
    const glm::vec2 g = grad2(m_f, q, m_st.plane_z);
    const float g2 = glm::dot(g, g);
    if (g2 > 1e-20f && c.value_std > 0) q += float(rng.normal(0.0, c.value_std)) * g / g2 * 0.5f;
    const float tang = std::atan2(t.y, t.x);
    const float ori = tang + c.relative_angles[ti] + float(rng.normal(0.0, c.angle_std));
    float dz = (tmpl.position.z - m_st.plane_z) + float(rng.normal(0.0, m_st.depth_jitter * c.depth_std));
    glm::vec3 pos{q.x, q.y, m_st.plane_z + dz};
    bool ok = inside_sphere(pos, tmpl.radius);
    for (int pull = 0; pull < 4 && !ok; ++pull) {
      dz *= 0.5f;
      pos.z = m_st.plane_z + dz;
      ok = inside_sphere(pos, tmpl.radius);
    }
    if (!ok || overlaps(pos, tmpl.radius)) return;
    commit(ContainerClone{pos, tmpl.radius, ori, tmpl.shape_id, k, c.elements[ti], false});
  }

  // One walk in direction dir0 from a projected seed; returns whether it looped back.
  bool walk(int k, const IsoCluster& c, float target, glm::vec2 seed, glm::vec2 dir0, std::vector<int>& marks,
            int walk_id, std::size_t& seq, Rng& rng) {
    const float spacing_mean = std::max(c.spacing_mean, 0.05f * std::max(m_out.analysis.mean_radius, 1e-6f));
    const float mark_r = std::max(1.5f * m_grid.cell, 0.5f * spacing_mean);
    const glm::vec2 bsize{m_f.bounds_max.x - m_f.bounds_min.x, m_f.bounds_max.y - m_f.bounds_min.y};
    const float max_arc = 8.0f * (bsize.x + bsize.y);
    glm::vec2 p = seed, t = tangent(p, dir0);
    float arc_total = 0, arc = 0;
    float next = std::max(0.3f * spacing_mean, float(rng.normal(spacing_mean, c.spacing_std)));
    const float max_sub = std::min(0.5f * spacing_mean, 2.0f * m_grid.cell);
    // Each sub-step must really advance (a projection that pulls the walker back means a
    // saddle or a lost iso-line), and a hard cap bounds any pathological field.
    const int max_iters = 20000;
    glm::vec2 anchor = p;
    for (int iter = 0; arc_total < max_arc && iter < max_iters; ++iter) {
      if ((iter & 255) == 255 && m_st.job.cancelled()) return false;
      // Stall check: 32 sub-steps that went nowhere (bouncing in a crotch of the field).
      if ((iter & 31) == 31) {
        if (glm::length(p - anchor) < 0.5f * max_sub) return false;
        anchor = p;
      }
      // Curvature from the tangent's turn over a probe step.
      const float probe = 0.5f * max_sub;
      const glm::vec2 tp = tangent(p + probe * t, t);
      const float turn = std::acos(std::clamp(glm::dot(t, tp), -1.0f, 1.0f));
      const float kappa = turn / probe;
      float h = std::min(max_sub, next - arc);
      if (kappa > 1e-6f) h = std::min(h, std::max(0.2f / kappa, 0.05f * max_sub));
      glm::vec2 np = p + h * t;
      if (!project(np, target, 2.0f * max_sub)) return false;
      if (!in_bounds(np)) return false;
      const float moved = glm::length(np - p);
      if (moved < 0.25f * h) return false;
      const glm::vec2 nt = tangent(np, t);
      p = np;
      t = nt;
      arc += moved;
      arc_total += moved;
      if (arc_total > 2.0f * spacing_mean && glm::length(p - seed) < 0.5f * spacing_mean) return true;
      const int ni = node_index(p);
      if (ni >= 0 && marks[std::size_t(ni)] >= 0 && marks[std::size_t(ni)] != walk_id) return false;
      mark(marks, p, mark_r, walk_id);
      if (arc >= next) {
        try_clone(k, c, p, t, spacing_mean, seq++, rng);
        arc = 0;
        next = std::max(0.3f * spacing_mean, float(rng.normal(spacing_mean, c.spacing_std)));
        if (full()) return false;
      }
    }
    return false;
  }

  void run_cluster(int k, Rng& rng) {
    const IsoCluster& c = m_out.analysis.clusters[std::size_t(k)];
    if (c.elements.empty()) return;
    const int nn = m_grid.nx * m_grid.ny;
    std::vector<int> marks(std::size_t(nn), -1);
    // Superlevel components of the grid; a margin keeps ridge-thin pieces (a branch's
    // centre line) from slipping between the nodes.
    const float span = std::max(m_grid.vmax - m_f.iso, 1e-6f);
    const float margin = std::max(c.value_std, 0.02f * span);
    std::vector<int> comp(std::size_t(nn), -1);
    std::vector<float> comp_max;
    std::vector<std::vector<int>> boundary;
    const float thr = c.value_mean - margin;
    for (int s = 0; s < nn; ++s) {
      if (comp[std::size_t(s)] >= 0 || m_grid.v[std::size_t(s)] < thr) continue;
      const int id = int(comp_max.size());
      comp_max.push_back(-1e30f);
      boundary.emplace_back();
      std::vector<int> stack{s};
      comp[std::size_t(s)] = id;
      while (!stack.empty()) {
        const int q = stack.back();
        stack.pop_back();
        comp_max[std::size_t(id)] = std::max(comp_max[std::size_t(id)], m_grid.v[std::size_t(q)]);
        const int qi = q % m_grid.nx, qj = q / m_grid.nx;
        bool edge = false;
        const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
          const int a = qi + di[d], b = qj + dj[d];
          if (a < 0 || b < 0 || a >= m_grid.nx || b >= m_grid.ny) continue;
          const int r = b * m_grid.nx + a;
          if (m_grid.v[std::size_t(r)] < thr) {
            edge = true;
            continue;
          }
          if (comp[std::size_t(r)] < 0) {
            comp[std::size_t(r)] = id;
            stack.push_back(r);
          }
        }
        if (edge) boundary[std::size_t(id)].push_back(q);
      }
    }
    for (auto& b : boundary) std::sort(b.begin(), b.end());

    std::vector<glm::vec2> seeds;
    std::vector<int> seed_comp;
    for (int e : c.elements) {
      if (c.extension || m_st.analysis) break;  // elements of another plane seed nothing here
      seeds.push_back(glm::vec2(m_el[std::size_t(e)].position));
      const int ni = node_index(seeds.back());
      seed_comp.push_back(ni >= 0 ? comp[std::size_t(ni)] : -1);
    }
    std::size_t seq = 0;
    int walks = 0;
    auto launch = [&](glm::vec2 s, int cid) {
      float target = c.value_mean;
      if (cid >= 0) target = std::min(target, comp_max[std::size_t(cid)] - 0.25f * margin);
      glm::vec2 p = s;
      if (!project(p, target, 4.0f * m_grid.cell + c.spacing_mean)) return;
      if (!in_bounds(p)) return;
      const int ni = node_index(p);
      if (ni >= 0 && marks[std::size_t(ni)] >= 0) return;  // already walked
      const int id = walks++;
      ++m_out.walks;
      mark(marks, p, 1.5f * m_grid.cell, id);
      try_clone(k, c, p, tangent(p, {1, 0}), c.spacing_mean, seq++, rng);
      const glm::vec2 t0 = tangent(p, {1, 0});
      if (!walk(k, c, target, p, t0, marks, id, seq, rng)) walk(k, c, target, p, -t0, marks, id, seq, rng);
    };
    for (std::size_t s = 0; s < seeds.size() && walks < m_st.max_walks_per_cluster; ++s) {
      if (m_st.job.cancelled() || full()) return;
      launch(seeds[s], seed_comp[s]);
    }
    for (std::size_t id = 0; id < boundary.size(); ++id)
      for (int node : boundary[id]) {
        if (walks >= m_st.max_walks_per_cluster || m_st.job.cancelled() || full()) return;
        if (marks[std::size_t(node)] >= 0) continue;
        const int before = walks;
        launch(m_grid.pos(node % m_grid.nx, node / m_grid.nx), int(id));
        // A seed that could not start a walk marks its node, so the scan goes on.
        if (walks == before) marks[std::size_t(node)] = 1 << 30;
      }
  }

  const FieldView& m_f;
  const std::vector<ContainerElement>& m_el;
  const ContainerSettings& m_st;
  ContainerResult& m_out;
  const Grid& m_grid;
  Rng m_rng;
  float m_hash_cell = 1.0f;
  int m_hx = 1, m_hy = 1;
  std::vector<std::vector<Placed>> m_hash;
};

std::vector<int> valid_elements(const std::vector<ContainerElement>& elements, std::string& note) {
  std::vector<int> valid;
  int bad = 0;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const auto& e = elements[i];
    if (finite3(e.position) && std::isfinite(e.radius) && e.radius > 0 && std::isfinite(e.orientation))
      valid.push_back(int(i));
    else
      ++bad;
  }
  if (bad) note += std::to_string(bad) + " element(s) with non-finite data or radius <= 0 skipped. ";
  return valid;
}

bool field_ok(const FieldView& f) {
  return f.value && f.gradient && std::isfinite(f.iso) && finite3(f.bounds_min) && finite3(f.bounds_max) &&
         f.bounds_max.x > f.bounds_min.x && f.bounds_max.y > f.bounds_min.y;
}

}  // namespace

ContainerAnalysis analyse_container(const FieldView& field, const std::vector<ContainerElement>& elements,
                                    const ContainerSettings& settings) {
  if (!field_ok(field)) return {};
  std::string note;
  const std::vector<int> valid = valid_elements(elements, note);
  const Grid grid = build_grid(field, settings.plane_z, settings.grid_resolution);
  return analyse_impl(field, elements, valid, settings, &grid);
}

std::optional<ContainerResult> distribute_in_container(const FieldView& field,
                                                       const std::vector<ContainerElement>& elements,
                                                       const ContainerSettings& settings) {
  ContainerResult out;
  if (settings.job.cancelled()) return std::nullopt;
  if (!field_ok(field)) {
    out.note = "field has no value/gradient callback, a non-finite iso or empty bounds: nothing distributed. ";
    return out;
  }
  const std::vector<int> valid = valid_elements(elements, out.note);
  if (valid.empty()) {
    out.note += "no usable exemplar element. ";
    return out;
  }
  const Grid grid = build_grid(field, settings.plane_z, settings.grid_resolution);
  out.analysis = settings.analysis ? *settings.analysis : analyse_impl(field, elements, valid, settings, &grid);
  Distributor d(field, elements, settings, out, grid);
  if (!d.run(valid)) return std::nullopt;
  if (out.clones.size() >= settings.max_clones) out.note += "stopped at max_clones. ";
  return out;
}

}  // namespace bs::synth
