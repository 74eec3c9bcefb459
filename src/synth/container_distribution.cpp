#include "synth/container_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/rng.hpp"

namespace bs::synth {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
// A row whose elements are on average within this fraction of their radius of the
// skeleton is the centre row: the two sides of its iso-line would be closer than an
// element's diameter and could not both hold a row, so it is one row along the skeleton
// (cells alternating about the axis are that row's lateral spread).
constexpr float kRidgeFraction = 1.0f;
// The inside test's sample radius, x the element's (see inside_sphere).
constexpr float kSphereMargin = 1.05f;
// A row's spacing follows the local container radius within these factors of the exemplar's.
constexpr float kMinSpacingScale = 0.5f, kMaxSpacingScale = 2.0f;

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

// The walks' mark grid over the bounds, nodes at lo + (i, j) * cell.
struct Grid {
  int nx = 0, ny = 0;
  float cell = 1.0f;
  glm::vec2 lo{0.0f};
};

Grid build_grid(const FieldView& f, int resolution) {
  Grid g;
  const glm::vec2 lo{f.bounds_min.x, f.bounds_min.y}, hi{f.bounds_max.x, f.bounds_max.y};
  const glm::vec2 size = hi - lo;
  resolution = std::clamp(resolution, 8, 1024);
  g.cell = std::max(size.x, size.y) / float(resolution);
  g.nx = int(std::floor(size.x / g.cell)) + 1;
  g.ny = int(std::floor(size.y / g.cell)) + 1;
  g.lo = lo;
  return g;
}

// What the analysis knows of one element, from its home segment.
struct ElementHome {
  float level = 0.0f, radius = 1.0f, h = 0.0f, depth = 0.0f;
  float tangent = 0.0f;  // the skeleton's direction in the plane, radians
  int side = 1;
  glm::vec3 direction{1, 0, 0};
};

IsoCluster make_cluster(const std::vector<int>& group, bool ridge, const std::vector<ContainerElement>& elems,
                        const std::vector<ElementHome>& at) {
  IsoCluster c;
  c.elements = group;
  c.ridge = ridge;
  std::vector<float> levels, depths, radii, rel;
  double lateral = 0;
  for (int i : group) {
    const ElementHome& p = at[std::size_t(i)];
    levels.push_back(p.level);
    depths.push_back(p.depth);
    radii.push_back(p.radius);
    lateral += double(p.h / p.radius) * (p.h / p.radius);
    rel.push_back(axial_diff(elems[std::size_t(i)].orientation, p.tangent));
  }
  mean_std(levels, c.level_mean, c.level_std);
  if (ridge) {
    // The centre row's iso-line is the skeleton; its ribbon is the elements' spread about it.
    c.level_mean = 1.0f;
    c.level_std = float(std::sqrt(lateral / double(group.size())));
  }
  mean_std(depths, c.depth_mean, c.depth_std);
  c.depths = depths;
  float rs;
  mean_std(radii, c.radius_mean, rs);
  // Spacing along the row: each element's nearest cluster neighbour on the same side of
  // the skeleton (one iso-value is a piece on each side of a branch) lying roughly along
  // the skeleton, measured along it (cells alternating about the axis are a row of that
  // spacing, not of their zigzag's).
  std::vector<float> sp;
  for (int i : group) {
    const ElementHome& pi = at[std::size_t(i)];
    float best = 1e30f;
    for (int j : group) {
      if (j == i || (!ridge && at[std::size_t(j)].side != pi.side)) continue;
      const glm::vec3 d = elems[std::size_t(j)].position - elems[std::size_t(i)].position;
      const float dl = glm::length(d), along = std::abs(glm::dot(d, pi.direction));
      if (!(dl > 0.0f) || along < 0.5f * dl) continue;
      best = std::min(best, along);
    }
    if (best < 1e29f) sp.push_back(best);
  }
  mean_std(sp, c.spacing_mean, c.spacing_std);
  // A row the exemplar shows on one side of its branch only: the iso-line has a piece on
  // each side, and each gets half the row, so the branch keeps the exemplar's density.
  if (!ridge && std::all_of(group.begin(), group.end(), [&](int i) { return at[std::size_t(i)].side == at[std::size_t(group[0])].side; }))
    c.one_sided = true;
  c.relative_angles = rel;
  float rm;
  mean_std(rel, rm, c.angle_std);
  return c;
}

// The exemplar's own density, measured: its n elements over their extent along the
// skeleton (the span of their positions along their mean direction + the mean measured
// spacing),
// per unit length of their branch. The rows as analysed would lay, along that branch,
// pieces / spacing each (two pieces for an off-centre row, one at twice its spacing when
// the exemplar shows it on one side; one for the centre row). Every spacing is scaled so
// that the two agree: whatever the analysis makes of an exemplar - a row split in two by
// where its cells sit about a wavy skeleton, a lone cell taken for a row of its own - the
// branch gets the exemplar's density.
void calibrate_density(ContainerAnalysis& a, const std::vector<ContainerElement>& elems, const std::vector<int>& used,
                       const std::vector<ElementHome>& at, float measured_spacing) {
  if (used.empty() || a.clusters.empty()) return;
  glm::vec3 u(0.0f);
  for (int i : used) u += at[std::size_t(i)].direction;
  if (!(glm::length(u) > 1e-6f)) return;
  u = glm::normalize(u);
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int i : used) {
    const float t = glm::dot(elems[std::size_t(i)].position, u);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  double laid = 0;
  for (const auto& c : a.clusters) laid += (c.ridge ? 1.0 : 2.0) / (double(c.spacing_mean) * (c.one_sided ? 2.0 : 1.0));
  const double length = double(hi - lo) + double(measured_spacing);
  const double own = double(used.size()) / length;
  if (!(laid > 0) || !(own > 0) || !std::isfinite(laid / own)) return;
  for (auto& c : a.clusters) {
    c.spacing_mean *= float(laid / own);
    c.spacing_std *= float(laid / own);
  }
}

ContainerAnalysis analyse_impl(const ContainerSkeleton& sk, const FieldView& field,
                               const std::vector<ContainerElement>& elems, const std::vector<int>& valid,
                               const ContainerSettings& st) {
  ContainerAnalysis a;
  if (valid.empty()) return a;
  float rsum = 0;
  for (int i : valid) rsum += elems[std::size_t(i)].radius;
  a.mean_radius = rsum / float(valid.size());
  std::vector<ElementHome> at(elems.size());
  std::vector<int> order;
  for (int i : valid) {
    const ContainerElement& e = elems[std::size_t(i)];
    // Against the section of the plane whose run fills the element's place: a branch
    // painted in front of another has a section in the other's plane too, cut off its
    // axis.
    const auto home = sk.home(e.position, field.run_at ? field.run_at(e.position) : field.run);
    if (!home) continue;
    ElementHome& p = at[std::size_t(i)];
    p.radius = home->radius;
    p.h = home->h;
    p.level = 1.0f - home->h / home->radius;
    p.depth = home->depth;
    p.side = home->side;
    p.direction = home->direction;
    const glm::vec2 d2{home->direction.x, home->direction.y};
    p.tangent = glm::length(d2) > 1e-3f ? std::atan2(d2.y, d2.x) : 0.0f;
    order.push_back(i);
  }
  // Sides and directions as seen along the first element's direction: a skeleton's
  // segments run either way, so two cells on the same side of a branch can be on
  // opposite sides of their segments.
  for (int i : order) {
    ElementHome& p = at[std::size_t(i)];
    if (glm::dot(p.direction, at[std::size_t(order[0])].direction) < 0.0f) {
      p.direction = -p.direction;
      p.side = -p.side;
    }
  }
  // Rows: sorted from the wall inward, split where the distance from the skeleton jumps
  // by more than iso_gap element radii (quasi-aligned = within a fraction of an element
  // size of the same iso-line; in distance, not level, so that two elements whose homes
  // have different radii - a segment near a junction or an end - still match).
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return at[std::size_t(x)].h > at[std::size_t(y)].h; });
  std::vector<std::vector<int>> groups;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int c = order[k];
    if (k > 0 && at[std::size_t(order[k - 1])].h - at[std::size_t(c)].h <= st.iso_gap * a.mean_radius) {
      groups.back().push_back(c);
      continue;
    }
    groups.push_back({c});
  }
  // Rows closer to each other than an element's diameter could not both hold elements
  // side by side: the exemplar shows one staggered band there (cells alternating about
  // an axis the container's section puts a little off their middle, say), so they are
  // one row.
  auto mean_h = [&](const std::vector<int>& g) {
    double h = 0;
    for (int i : g) h += at[std::size_t(i)].h;
    return h / double(g.size());
  };
  for (std::size_t g = 1; g < groups.size();) {
    if (mean_h(groups[g - 1]) - mean_h(groups[g]) < 2.0 * a.mean_radius) {
      groups[g - 1].insert(groups[g - 1].end(), groups[g].begin(), groups[g].end());
      groups.erase(groups.begin() + std::ptrdiff_t(g));
    } else {
      ++g;
    }
  }
  // The innermost row is the centre row when it lies, on average, within kRidgeFraction
  // of its elements' radius of the skeleton (decided per row, not per element, so that a
  // row along the axis is not split by where each cell happens to sit).
  bool centre = false;
  if (!groups.empty()) {
    double h = 0, r = 0;
    for (int i : groups.back()) {
      h += at[std::size_t(i)].h;
      r += elems[std::size_t(i)].radius;
    }
    centre = h <= kRidgeFraction * r;
  }
  for (std::size_t g = 0; g < groups.size(); ++g)
    a.clusters.push_back(make_cluster(groups[g], centre && g + 1 == groups.size(), elems, at));
  const std::size_t rows = a.clusters.size() - (centre ? 1 : 0);
  if (a.clusters.empty()) return a;

  // A cluster without a measured pair (one element, or one per side) is a row the
  // exemplar shows over its whole extent: its elements spread over the exemplar's
  // diameter plus one spacing (the others' mean, or 2.5 element radii). Borrowing the
  // others' spacing instead made a lone cell - one sitting where a bend's skeleton cuts
  // the corner, say - a full row, and the branch twice as dense as the exemplar.
  double s_sum = 0;
  int s_n = 0;
  for (const auto& c : a.clusters)
    if (c.spacing_mean > 0) {
      s_sum += c.spacing_mean;
      ++s_n;
    }
  float diameter = 0.0f;
  for (int i : order)
    for (int j : order)
      diameter = std::max(diameter, glm::length(elems[std::size_t(i)].position - elems[std::size_t(j)].position));
  const float measured = s_n ? float(s_sum / s_n) : 2.5f * a.mean_radius;
  const float extent = diameter + measured;
  for (auto& c : a.clusters)
    if (!(c.spacing_mean > 0)) {
      c.spacing_mean = extent / float(c.elements.size());
      c.spacing_std = 0.1f * c.spacing_mean;
    }

  if (rows >= 2) {
    std::vector<float> dv;
    for (std::size_t k = 1; k < rows; ++k) dv.push_back(a.clusters[k].level_mean - a.clusters[k - 1].level_mean);
    mean_std(dv, a.level_spacing_mean, a.level_spacing_std);
    // Level-1 extension across: more rows inward of the exemplar's highest, up to the
    // middle (one level spacing short of a centre row, half of one without).
    if (st.extend_levels && a.level_spacing_mean > 0) {
      const float step = a.level_spacing_mean;
      const float limit = (centre ? 1.0f - step : 1.0f - 0.5f * step) + 0.01f * step;
      const IsoCluster top = a.clusters[rows - 1];
      std::vector<IsoCluster> ext;
      for (float v = top.level_mean + step; v <= limit && ext.size() < 64; v += step) {
        IsoCluster c = top;
        c.level_mean = v;
        c.extension = true;
        ext.push_back(c);
      }
      a.clusters.insert(a.clusters.begin() + std::ptrdiff_t(rows), ext.begin(), ext.end());
    }
  }
  calibrate_density(a, elems, order, at, measured);
  return a;
}

struct Placed {
  glm::vec3 p;
  float r;
};

class Distributor {
public:
  Distributor(const FieldView& f, const ContainerSkeleton& sk, const std::vector<ContainerElement>& el,
              const ContainerSettings& st, ContainerResult& out, const Grid& grid)
      : m_f(f), m_sk(sk), m_el(el), m_st(st), m_out(out), m_grid(grid), m_rng(st.seed) {
    float rmax = 0;
    for (auto& e : el)
      if (std::isfinite(e.radius)) rmax = std::max(rmax, e.radius);
    m_hash_cell = std::max(2.0f * rmax, m_grid.cell);
    m_hx = std::max(1, int(std::ceil((f.bounds_max.x - f.bounds_min.x) / m_hash_cell)) + 1);
    m_hy = std::max(1, int(std::ceil((f.bounds_max.y - f.bounds_min.y) / m_hash_cell)) + 1);
    m_hash.resize(std::size_t(m_hx) * std::size_t(m_hy));
    for (int axis_first = 1; axis_first >= 0; --axis_first)
      for (int i = -1; i <= 1; ++i)
        for (int j = -1; j <= 1; ++j)
          for (int k = -1; k <= 1; ++k) {
            const int nonzero = (i != 0) + (j != 0) + (k != 0);
            if (nonzero == 0 || (nonzero == 1) != bool(axis_first)) continue;
            m_sphere_dirs.push_back(glm::normalize(glm::vec3(float(i), float(j), float(k))));
          }
  }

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
      const IsoCluster& c = m_out.analysis.clusters[k];
      if (!c.elements.empty()) {
        if (c.ridge)
          run_ridge(int(k), c, rng);
        else
          run_level(int(k), c, rng);
      }
      if (m_st.job.cancelled()) return false;
      m_st.job.report(float(k + 1) / float(nc));
    }
    return true;
  }

private:
  // The centre and 26 points of the sphere (cube corners, edge midpoints and faces
  // directions) at kSphereMargin x its radius: six axis points let a sphere against a
  // wall at 45 degrees poke out by ~0.3 r, and between the 26 (up to ~35 degrees apart) a
  // sphere against a curved wall still could by a few percent. Axis points first: they
  // reject most candidates.
  bool inside_sphere(glm::vec3 c, float r) const {
    r *= kSphereMargin;
    const float iso = m_f.iso;
    auto in = [&](glm::vec3 p) {
      const float v = m_f.value(p);
      return std::isfinite(v) && v > iso;
    };
    if (!in(c)) return false;
    for (const glm::vec3& o : m_sphere_dirs)
      if (!in(c + r * o)) return false;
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
  bool stop() const { return full() || m_st.job.cancelled(); }

  // The row's spacing where the container radius is `radius` (see the header).
  float local_spacing(const IsoCluster& c, float radius) const {
    const float scale = radius > 0.0f ? c.radius_mean / radius : 1.0f;
    return c.spacing_mean * std::clamp(scale, kMinSpacingScale, kMaxSpacingScale);
  }
  float draw_spacing(const IsoCluster& c, float radius, Rng& rng) const {
    const float sides = c.one_sided ? 2.0f : 1.0f;
    const float s = local_spacing(c, radius);
    const float sd = c.spacing_mean > 0 ? c.spacing_std * (s / c.spacing_mean) : 0.0f;
    return sides * std::max(0.3f * s, float(rng.normal(s, sd)));
  }

  // A clone of cluster k near in-plane point p, tangent t, where the container radius is
  // `radius`: perturbed, turned, given its depth, and kept if it is in an own branch,
  // inside and apart.
  void try_clone(int k, const IsoCluster& c, glm::vec2 p, glm::vec2 t, float radius, float spacing, std::size_t seq,
                 Rng& rng) {
    if (stop()) return;
    const std::size_t ti = seq % c.elements.size();
    const ContainerElement& tmpl = m_el[std::size_t(c.elements[ti])];
    const glm::vec2 n{-t.y, t.x};
    const glm::vec2 q = p + float(rng.normal(0.0, m_st.perturb * spacing)) * t +
                        float(rng.normal(0.0, double(c.level_std) * radius)) * n;
    const float ori = std::atan2(t.y, t.x) + c.relative_angles[ti] + float(rng.normal(0.0, c.angle_std));
    float dz = c.depths[ti] + float(rng.normal(0.0, m_st.depth_jitter * c.depth_std));
    glm::vec3 pos{q.x, q.y, m_st.plane_z + dz};
    if (m_f.run_at && m_f.run_at(pos) != m_f.run) return;  // another plane's branch: its run fills it
    bool ok = inside_sphere(pos, tmpl.radius);
    for (int pull = 0; pull < 4 && !ok; ++pull) {
      dz *= 0.5f;
      pos.z = m_st.plane_z + dz;
      ok = inside_sphere(pos, tmpl.radius);
    }
    if (!ok || overlaps(pos, tmpl.radius)) return;
    commit(ContainerClone{pos, tmpl.radius, ori, tmpl.shape_id, k, c.elements[ti], false});
  }

  // ---- The centre row: along the own segments, as a graph.

  struct Cursor {
    float since = 0.0f;  // arc since the last clone
    float next = 0.0f;   // arc between the last clone and the next
  };

  // Along the straight piece p0 + s dir, 0 < s <= len (container radius r0 to r1 along
  // it), a clone every cursor.next of arc. Returns the cursor at its end.
  Cursor step_along(int k, const IsoCluster& c, glm::vec2 p0, glm::vec2 dir, float len, float r0, float r1,
                    Cursor cur, std::size_t& seq, Rng& rng) {
    float pos = 0.0f;
    while (!stop()) {
      const float need = cur.next - cur.since;
      if (pos + need > len) {
        cur.since += len - pos;
        return cur;
      }
      pos += need;
      const float radius = len > 0.0f ? r0 + (r1 - r0) * (pos / len) : r0;
      try_clone(k, c, p0 + pos * dir, dir, radius, cur.next, seq++, rng);
      cur.since = 0.0f;
      cur.next = draw_spacing(c, radius, rng);
    }
    return cur;
  }

  // Where the row reaches a vertex: from which point, going which way.
  struct Arrival {
    int vertex = -1;
    Cursor cur;
    glm::vec2 at{0.0f}, dir{1, 0};
    float radius = 0.0f;
  };

  // Along own segment i from its end `from` (0: a, 1: b), starting `start` into it.
  Arrival traverse(int k, const IsoCluster& c, int i, int from, float start, Cursor cur, std::size_t& seq,
                   Rng& rng) {
    const ContainerSkeleton::Segment& g = m_sk.segments()[std::size_t(i)];
    const float len = g.len2;
    const glm::vec2 dir = from == 0 ? g.u2 : -g.u2;
    const float t0 = from == 0 ? start : len - start;
    const float r_end = from == 0 ? g.rb : g.ra;
    Arrival out;
    out.cur = step_along(k, c, g.point2(t0), dir, len - start, g.radius_at2(t0), r_end, cur, seq, rng);
    out.vertex = from == 0 ? g.vb : g.va;
    out.at = g.point2(from == 0 ? len : 0.0f);
    out.dir = dir;
    out.radius = r_end;
    return out;
  }

  void run_ridge(int k, const IsoCluster& c, Rng& rng) {
    const auto& segs = m_sk.segments();
    std::vector<char> done(segs.size(), 0);
    std::vector<Arrival> stack;
    std::size_t seq = 0;
    auto flood = [&] {
      while (!stack.empty() && !stop()) {
        const Arrival a = stack.back();
        stack.pop_back();
        const std::vector<int>& next = m_sk.incident(a.vertex);
        // A free end: the skeleton stops where the painted tip's disc touches the cap, so
        // the row goes on into the cap, one radius (the inside test keeps what fits).
        if (next.size() <= 1) step_along(k, c, a.at, a.dir, a.radius, a.radius, a.radius, a.cur, seq, rng);
        for (int e : next) {
          if (done[std::size_t(e)]) continue;
          done[std::size_t(e)] = 1;
          stack.push_back(traverse(k, c, e, segs[std::size_t(e)].va == a.vertex ? 0 : 1, 0.0f, a.cur, seq, rng));
        }
      }
    };
    // From the exemplar's own elements: the row goes on one spacing from each.
    for (int e : c.elements) {
      if (m_st.analysis || stop()) break;  // elements of another plane start nothing here
      const ContainerElement& el = m_el[std::size_t(e)];
      const auto f = m_sk.nearest(glm::vec2(el.position));
      if (!f || f->h > 2.0f * el.radius || done[std::size_t(f->segment)]) continue;
      const ContainerSkeleton::Segment& g = segs[std::size_t(f->segment)];
      done[std::size_t(f->segment)] = 1;
      ++m_out.walks;
      stack.push_back(traverse(k, c, f->segment, 1, g.len2 - f->t, {0.0f, draw_spacing(c, f->radius, rng)}, seq, rng));
      stack.push_back(traverse(k, c, f->segment, 0, f->t, {0.0f, draw_spacing(c, f->radius, rng)}, seq, rng));
      flood();
    }
    // Every own segment not reached yet: another branch, or a graph of its own.
    for (int i : m_sk.own()) {
      if (stop()) return;
      if (done[std::size_t(i)]) continue;
      done[std::size_t(i)] = 1;
      ++m_out.walks;
      const ContainerSkeleton::Segment& g = segs[std::size_t(i)];
      if (g.len2 <= 0.0f) {
        // A dot: one clone on it when nothing else continues from it.
        if (m_sk.incident(g.va).size() <= 1) try_clone(k, c, g.a2, {1, 0}, g.ra, c.spacing_mean, seq++, rng);
        Arrival a;
        a.vertex = g.va;
        a.cur = {0.0f, draw_spacing(c, g.ra, rng)};
        a.at = g.a2;
        a.radius = 0.0f;  // no cap to go on into
        stack.push_back(a);
        flood();
        continue;
      }
      // The first clone half a spacing in, and half a spacing the other way from the start.
      const float na = draw_spacing(c, g.ra, rng);
      const Arrival fwd = traverse(k, c, i, 0, 0.0f, {0.5f * na, na}, seq, rng);
      const float nb = draw_spacing(c, g.ra, rng);
      Arrival back;
      back.vertex = g.va;
      back.cur = {0.5f * nb, nb};
      back.at = g.a2;
      back.dir = -g.u2;
      back.radius = g.ra;
      stack.push_back(back);
      stack.push_back(fwd);
      flood();
    }
  }

  // ---- Off-centre rows: walks along an iso-line of the relative depth.

  // Newton steps along the level's gradient to `target`; false when the iso-line is lost.
  bool project(glm::vec2& p, float target, float max_move) const {
    for (int it = 0; it < std::max(1, m_st.newton_steps); ++it) {
      const auto f = m_sk.nearest(p);
      if (!f) return false;
      const float g2 = glm::dot(f->gradient, f->gradient);
      if (g2 < 1e-20f) return false;
      glm::vec2 d = -(f->level - target) * f->gradient / g2;
      const float dl = glm::length(d);
      if (dl > max_move) d *= max_move / dl;
      p += d;
    }
    const auto f = m_sk.nearest(p);
    if (!f) return false;
    const float gl = glm::length(f->gradient);
    return gl > 1e-10f && std::abs(f->level - target) / gl < 0.25f * max_move + 0.05f * m_grid.cell;
  }

  bool in_bounds(glm::vec2 p) const {
    return p.x >= m_f.bounds_min.x && p.x <= m_f.bounds_max.x && p.y >= m_f.bounds_min.y && p.y <= m_f.bounds_max.y;
  }

  // The iso-line's tangent at p, cross(grad, z), on the side of `prev`; and the container
  // radius there.
  glm::vec2 tangent(glm::vec2 p, glm::vec2 prev, float* radius = nullptr) const {
    const auto f = m_sk.nearest(p);
    if (radius) *radius = f ? f->radius : 0.0f;
    if (!f) return prev;
    const float gl = glm::length(f->gradient);
    if (gl < 1e-12f) return prev;
    glm::vec2 t{f->gradient.y / gl, -f->gradient.x / gl};
    if (glm::dot(t, prev) < 0) t = -t;
    return t;
  }

  int node_index(glm::vec2 p) const {
    const int i = int(std::lround((p.x - m_grid.lo.x) / m_grid.cell));
    const int j = int(std::lround((p.y - m_grid.lo.y) / m_grid.cell));
    if (i < 0 || j < 0 || i >= m_grid.nx || j >= m_grid.ny) return -1;
    return j * m_grid.nx + i;
  }

  // Marks the nodes within one cell of p (a band along the walk that a sub-step of at
  // most two cells cannot jump; the other side of a branch, two cells or more away, stays
  // free).
  void mark(std::vector<int>& marks, glm::vec2 p, int walk) const {
    const int ci = int(std::lround((p.x - m_grid.lo.x) / m_grid.cell));
    const int cj = int(std::lround((p.y - m_grid.lo.y) / m_grid.cell));
    for (int j = std::max(0, cj - 1); j <= std::min(m_grid.ny - 1, cj + 1); ++j)
      for (int i = std::max(0, ci - 1); i <= std::min(m_grid.nx - 1, ci + 1); ++i) {
        int& m = marks[std::size_t(j) * std::size_t(m_grid.nx) + std::size_t(i)];
        if (m < 0) m = walk;
      }
  }

  // One walk in direction dir0 from a projected seed; returns whether it looped back.
  // `grace`: arc over which other walks' marks are passed (the way back from a seed
  // starts on the marks of the way out).
  bool walk(int k, const IsoCluster& c, float target, glm::vec2 seed, glm::vec2 dir0, std::vector<int>& marks,
            int walk_id, float grace, std::size_t& seq, Rng& rng) {
    float radius = 0.0f;
    glm::vec2 p = seed, t = tangent(p, dir0, &radius);
    const float spacing0 = local_spacing(c, radius);
    const glm::vec2 bsize{m_f.bounds_max.x - m_f.bounds_min.x, m_f.bounds_max.y - m_f.bounds_min.y};
    const float max_arc = 8.0f * (bsize.x + bsize.y);
    float arc_total = 0, arc = 0;
    float spacing = spacing0, next = draw_spacing(c, radius, rng);
    const float max_sub = std::min(0.5f * spacing0, 2.0f * m_grid.cell);
    // Each sub-step must really advance (a projection that pulls the walker back means a
    // crease or a lost iso-line), and a hard cap bounds any pathological input.
    const int max_iters = 20000;
    glm::vec2 anchor = p;
    for (int iter = 0; arc_total < max_arc && iter < max_iters; ++iter) {
      if ((iter & 255) == 255 && m_st.job.cancelled()) return false;
      // Stall check: 32 sub-steps that went nowhere.
      if ((iter & 31) == 31) {
        if (glm::length(p - anchor) < 0.5f * max_sub) return false;
        anchor = p;
      }
      // Curvature from the tangent's turn over a probe step.
      const float probe = 0.5f * max_sub;
      const glm::vec2 tp = tangent(p + probe * t, t);
      const float turn = std::acos(std::clamp(glm::dot(t, tp), -1.0f, 1.0f));
      const float kappa = turn / probe;
      // (At least a hundredth of a sub-step: what is left to the next clone can be a
      // rounding error, not a step.)
      float h = std::max(std::min(max_sub, next - arc), 0.01f * max_sub);
      if (kappa > 1e-6f) h = std::min(h, std::max(0.2f / kappa, 0.05f * max_sub));
      glm::vec2 np = p + h * t;
      if (!project(np, target, 2.0f * max_sub)) return false;
      if (!in_bounds(np)) return false;
      const float moved = glm::length(np - p);
      if (moved < 0.25f * h) return false;
      const glm::vec2 nt = tangent(np, t, &radius);
      p = np;
      t = nt;
      arc += moved;
      arc_total += moved;
      if (arc_total > 2.0f * spacing0 && glm::length(p - seed) < 0.5f * spacing0) return true;
      const int ni = node_index(p);
      if (ni >= 0 && marks[std::size_t(ni)] >= 0 && marks[std::size_t(ni)] != walk_id && arc_total > grace) return false;
      mark(marks, p, walk_id);
      if (arc >= next) {
        try_clone(k, c, p, t, radius, spacing, seq++, rng);
        arc = 0;
        spacing = local_spacing(c, radius);
        next = draw_spacing(c, radius, rng);
        if (stop()) return false;
      }
    }
    return false;
  }

  void run_level(int k, const IsoCluster& c, Rng& rng) {
    // Levels at the skeleton are the centre row's; keep an off-centre row off it.
    const float target = std::min(c.level_mean, 0.98f);
    std::vector<int> marks(std::size_t(m_grid.nx) * std::size_t(m_grid.ny), -1);
    std::size_t seq = 0;
    int walks = 0;
    auto launch = [&](glm::vec2 s) {
      glm::vec2 p = s;
      if (!project(p, target, 4.0f * m_grid.cell + c.spacing_mean)) return;
      if (!in_bounds(p)) return;
      const int ni = node_index(p);
      if (ni >= 0 && marks[std::size_t(ni)] >= 0) return;  // already walked
      const int id = walks++;
      ++m_out.walks;
      mark(marks, p, id);
      float radius = 0.0f;
      const glm::vec2 t0 = tangent(p, {1, 0}, &radius);
      try_clone(k, c, p, t0, radius, local_spacing(c, radius), seq++, rng);
      // The way back is a walk of its own: it stops where it meets the way out (which,
      // stopped at a crease, the way back can go round to).
      if (!walk(k, c, target, p, t0, marks, id, 0.0f, seq, rng))
        walk(k, c, target, p, -t0, marks, walks++, 3.0f * m_grid.cell, seq, rng);
    };
    // The cluster's own elements first (in their own plane), so the rows go on from them.
    for (int e : c.elements) {
      if (c.extension || m_st.analysis) break;
      if (walks >= m_st.max_walks_per_cluster || stop()) return;
      launch(glm::vec2(m_el[std::size_t(e)].position));
    }
    // Then both sides of every own segment, one seed every two radii along it: every
    // branch has its pieces of the iso-line.
    const auto& segs = m_sk.segments();
    for (int i : m_sk.own()) {
      const ContainerSkeleton::Segment& g = segs[std::size_t(i)];
      const int n = g.len2 > 0.0f ? std::max(1, int(std::ceil(g.len2 / (2.0f * std::max(g.ra, g.rb))))) : 1;
      for (int j = 0; j < n; ++j) {
        const float t = g.len2 * (float(j) + 0.5f) / float(n);
        const glm::vec2 foot = g.point2(t);
        const float off = (1.0f - target) * g.radius_at2(t);
        const glm::vec2 nrm{-g.u2.y, g.u2.x};
        const glm::vec2 dirs[4] = {nrm, -nrm, g.u2, -g.u2};
        for (int d = 0; d < (g.len2 > 0.0f ? 2 : 4); ++d) {
          if (walks >= m_st.max_walks_per_cluster || stop()) return;
          launch(foot + off * dirs[d]);
        }
      }
    }
  }

  const FieldView& m_f;
  const ContainerSkeleton& m_sk;
  const std::vector<ContainerElement>& m_el;
  const ContainerSettings& m_st;
  ContainerResult& m_out;
  const Grid& m_grid;
  Rng m_rng;
  float m_hash_cell = 1.0f;
  int m_hx = 1, m_hy = 1;
  std::vector<std::vector<Placed>> m_hash;
  std::vector<glm::vec3> m_sphere_dirs;  // unit, the 6 axis directions first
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
  return analyse_impl(ContainerSkeleton(field.skeleton, field.run), field, elements, valid, settings);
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
  const ContainerSkeleton skeleton(field.skeleton, field.run);
  out.analysis = settings.analysis ? *settings.analysis : analyse_impl(skeleton, field, elements, valid, settings);
  if (!skeleton.has_own()) {
    out.note += "no skeleton segment of the container in this plane: nothing distributed. ";
    return out;
  }
  const Grid grid = build_grid(field, settings.grid_resolution);
  Distributor d(field, skeleton, elements, settings, out, grid);
  if (!d.run(valid)) return std::nullopt;
  if (out.clones.size() >= settings.max_clones) out.note += "stopped at max_clones. ";
  return out;
}

}  // namespace bs::synth
