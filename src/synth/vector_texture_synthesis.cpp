#include "synth/vector_texture_synthesis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rng.hpp"

namespace bs::synth {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kMinAngleStd = 0.035f;   // 2 degrees
constexpr float kMinLengthRelStd = 0.05f;
constexpr float kMinLateralRel = 0.02f;  // x lg
constexpr float kGapStepStd = 0.3f;      // a fibre alone on its line: std of the gap to its next copy, x the gap
constexpr int kPoissonTries = 30;        // Bridson's k

glm::vec2 dir_of(float a) { return {std::cos(a), std::sin(a)}; }

// Range of the domain's corners projected on d relative to o.
void project_range(glm::vec2 lo, glm::vec2 hi, glm::vec2 o, glm::vec2 d, float& mn, float& mx) {
  mn = 1e30f;
  mx = -1e30f;
  const glm::vec2 cs[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (auto& c : cs) {
    const float t = glm::dot(c - o, d);
    mn = std::min(mn, t);
    mx = std::max(mx, t);
  }
}

// q(p) of a support's fit, extended by its end tangents outside the children's p range.
float curve_at(const Support& s, float p) {
  const float* c = s.curve;
  const float a = s.ribbon.p_min, b = s.ribbon.p_max;
  auto f = [c](float x) { return c[0] + c[1] * x + c[2] * x * x; };
  auto df = [c](float x) { return c[1] + 2.0f * c[2] * x; };
  if (p < a) return f(a) + df(a) * (p - a);
  if (p > b) return f(b) + df(b) * (p - b);
  return f(p);
}
float curve_slope(const Support& s, float p) {
  const float x = std::clamp(p, s.ribbon.p_min, s.ribbon.p_max);
  return s.curve[1] + 2.0f * s.curve[2] * x;
}

// One lowest support (chain) of a top-level support, in the top-level support's frame:
// a along its direction u, b across it (n).
struct Track {
  int chain = -1;
  std::vector<int> elements;   // exemplar elements in along order
  std::vector<glm::vec2> ab;   // their centres
  std::vector<float> rel;      // their orientation relative to the track's tangent
  float b_mean = 0.0f;         // lateral place in the family
  float period = 1.0f, period_std = 0.0f;  // along, centre to centre
  float lat_sigma = 0.0f, ang_sigma = 0.0f, len_rel = 0.0f;
  float lg = 1.0f;             // mean element length
  // A chain alone at the top follows its own fitted curve (extended by its end tangents);
  // a chain in a band runs through its element centres and, outside them, parallel to
  // the band, so that the band's fibres stay at their spacing across the whole domain.
  const Support* fitted = nullptr;

  float lateral(float a) const {
    if (fitted) return curve_at(*fitted, a);
    if (a <= ab.front().x) return ab.front().y;
    if (a >= ab.back().x) return ab.back().y;
    for (std::size_t k = 1; k < ab.size(); ++k)
      if (a <= ab[k].x) {
        const float t = (a - ab[k - 1].x) / std::max(ab[k].x - ab[k - 1].x, 1e-12f);
        return ab[k - 1].y + t * (ab[k].y - ab[k - 1].y);
      }
    return ab.back().y;
  }
  float slope(float a) const { return fitted ? curve_slope(*fitted, a) : 0.0f; }
};

// A top-level support (band or lone chain) as the synthesis repeats it: its tracks in
// lateral order and the period of its copies across the domain.
struct Family {
  glm::vec2 origin{0.0f};
  float angle = 0.0f;
  glm::vec2 u{1.0f, 0.0f}, n{0.0f, 1.0f};
  std::vector<Track> tracks;         // ascending b_mean
  std::vector<float> gap, gap_std;   // between consecutive tracks (size tracks - 1)
  float period = 1.0f;               // lateral, copy to copy
  float copy_sigma = 0.0f;           // lateral jitter of a copy
};

struct Slot {
  int element = -1;
  glm::vec2 centre{0.0f};
  float angle = 0.0f;
  float scale = 1.0f;
  bool exemplar = false;  // the exemplar's own stroke, placed as drawn
};

class Synthesizer {
public:
  Synthesizer(const Exemplar& ex, const VectorTextureSettings& st, VectorTextureResult& out)
      : m_ex(ex), m_st(st), m_out(out), m_tree(out.tree), m_rng(st.seed) {
    m_parent.assign(m_tree.supports.size(), -1);
    for (std::size_t s = 0; s < m_tree.supports.size(); ++s) {
      const Support& sp = m_tree.supports[s];
      if (sp.kind == SupportKind::band || sp.kind == SupportKind::root)
        for (int c : sp.children) m_parent[std::size_t(c)] = int(s);
    }
  }

  bool run() {
    const Support& root = m_tree.supports[std::size_t(m_tree.root)];
    // Fibres aligned with nothing (chains of one element, no band), when there are
    // several: their arrangement is a point process with the exemplar's spacing, not a
    // support to extend (one alone is extended along its own line, as a support).
    std::vector<int> unaligned;
    for (int sid : root.children) {
      const Support& s = m_tree.supports[std::size_t(sid)];
      if (s.kind == SupportKind::chain && s.children.size() == 1) unaligned.push_back(sid);
    }
    if (unaligned.size() < 2) unaligned.clear();
    const std::size_t total = root.children.size();
    for (std::size_t t = 0; t < total; ++t) {
      if (m_st.job.cancelled()) return false;
      const int sid = root.children[t];
      Rng rng = m_rng.fork(std::uint64_t(sid) + 1);
      const Support& s = m_tree.supports[std::size_t(sid)];
      if (s.kind == SupportKind::points) {
        emit_scatter(s.children, s.min_distance, true, rng);
      } else if (std::find(unaligned.begin(), unaligned.end(), sid) == unaligned.end()) {
        emit_family(make_family(sid), rng);
      } else if (sid == unaligned.front()) {
        std::vector<int> elements;
        for (int u : unaligned) elements.push_back(m_tree.supports[std::size_t(u)].children[0]);
        const float density = float(elements.size()) / m_tree.extent.area;
        emit_scatter(elements, std::sqrt(kPoissonPacking / density), false, rng);
      }
      if (m_st.job.cancelled()) return false;
      m_st.job.report(float(t + 1) / float(std::max<std::size_t>(total, 1)));
    }
    return true;
  }

  int clusters() const { return m_next_cluster; }
  bool hit_limit() const { return m_hit_limit; }

private:
  float jit() const { return m_st.jitter; }
  float diag() const { return glm::length(m_out.domain_max - m_out.domain_min); }
  bool full() {
    if (m_out.strokes.size() >= m_st.max_strokes) m_hit_limit = true;
    return m_hit_limit;
  }
  bool in_domain(glm::vec2 p) const {
    return p.x >= m_out.domain_min.x && p.x <= m_out.domain_max.x && p.y >= m_out.domain_min.y &&
           p.y <= m_out.domain_max.y;
  }
  // The exemplar's own territory: inside its hull by more than a quarter spacing. What the
  // person drew there is kept as drawn; nothing synthesized is added to it.
  bool drawn_territory(glm::vec2 p) const {
    const ExemplarExtent& e = m_tree.extent;
    return !e.is_frame && e.inside_hull(p, 0.5f * e.pad);
  }

  void chains_under(int sid, std::vector<int>& out) const {
    const Support& s = m_tree.supports[std::size_t(sid)];
    if (s.kind == SupportKind::chain) {
      out.push_back(sid);
      return;
    }
    for (int c : s.children) chains_under(c, out);
  }
  // The lowest band holding both supports.
  int common_band(int a, int b) const {
    std::vector<int> up;
    for (int s = a; s >= 0; s = m_parent[std::size_t(s)]) up.push_back(s);
    for (int s = b; s >= 0; s = m_parent[std::size_t(s)])
      if (std::find(up.begin(), up.end(), s) != up.end()) return s;
    return -1;
  }

  Family make_family(int top) const {
    const Support& T = m_tree.supports[std::size_t(top)];
    const ExemplarExtent& ext = m_tree.extent;
    Family f;
    f.origin = T.origin;
    f.angle = T.angle;
    f.u = T.direction;
    f.n = T.normal;
    const bool lone = T.kind == SupportKind::chain;
    std::vector<int> chains;
    chains_under(top, chains);
    for (int c : chains) {
      const Support& cs = m_tree.supports[std::size_t(c)];
      Track t;
      t.chain = c;
      std::vector<std::size_t> order(cs.children.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::vector<glm::vec2> ab(order.size());
      for (std::size_t k = 0; k < order.size(); ++k) {
        const glm::vec2 d = m_tree.elements[std::size_t(cs.children[k])].center - f.origin;
        ab[k] = {glm::dot(d, f.u), glm::dot(d, f.n)};
      }
      std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return ab[x].x < ab[y].x; });
      float lg = 0.0f;
      for (std::size_t k : order) {
        const StrokeElement& e = m_tree.elements[std::size_t(cs.children[k])];
        t.elements.push_back(cs.children[k]);
        t.ab.push_back(ab[k]);
        t.rel.push_back(lone ? cs.child_angles[k] : axial_difference(e.angle, T.angle));
        t.b_mean += ab[k].y;
        lg += e.length;
      }
      const float n = float(std::max<std::size_t>(t.elements.size(), 1));
      t.b_mean /= n;
      t.lg = std::max(lg / n, 1e-6f);
      if (lone) t.fitted = &cs;
      const int parent = lone ? -1 : m_parent[std::size_t(c)];
      const Support* band = parent >= 0 ? &m_tree.supports[std::size_t(parent)] : nullptr;
      if (t.elements.size() >= 2) {
        t.period = cs.ribbon.spacing_mean;
        t.period_std = cs.ribbon.spacing_std;
      } else {
        // A fibre alone on its line: the next copy along follows after one spacing, the
        // band's (the gap the exemplar shows between its neighbours) or the exemplar's.
        const float g = band ? band->ribbon.spacing_mean : ext.spacing;
        t.period = t.lg + g;
        t.period_std = kGapStepStd * g;
      }
      t.period = std::max({t.period, 0.05f * t.lg, 1e-4f * diag()});
      t.lat_sigma = jit() * std::max(cs.ribbon.offset_std, kMinLateralRel * t.lg);
      t.ang_sigma = jit() * std::max(cs.ribbon.angle_std, kMinAngleStd);
      t.len_rel = jit() * std::max(cs.ribbon.length_std / t.lg, kMinLengthRelStd);
      f.tracks.push_back(std::move(t));
    }
    std::sort(f.tracks.begin(), f.tracks.end(), [](const Track& x, const Track& y) { return x.b_mean < y.b_mean; });
    float top_gaps = 0.0f, all_gaps = 0.0f;
    int top_count = 0;
    for (std::size_t k = 1; k < f.tracks.size(); ++k) {
      const float g = f.tracks[k].b_mean - f.tracks[k - 1].b_mean;
      const int band = common_band(f.tracks[k - 1].chain, f.tracks[k].chain);
      f.gap.push_back(g);
      f.gap_std.push_back(band >= 0 ? m_tree.supports[std::size_t(band)].ribbon.spacing_std : 0.0f);
      all_gaps += g;
      if (band == top) {
        top_gaps += g;
        ++top_count;
      }
    }
    const float range = f.tracks.back().b_mean - f.tracks.front().b_mean;
    if (lone) {
      // No lateral neighbour to measure: copies repeat so that the chain's fibre length
      // per area is the exemplar's over its own extent.
      const Track& t = f.tracks.front();
      f.period = ext.area / (float(t.elements.size()) * t.period);
      f.copy_sigma = 0.05f * f.period;
    } else {
      // The band repeats at its own spacing: the gap from its last fibre to the first of
      // the next copy is the mean gap between its own children.
      const float g = top_count ? top_gaps / float(top_count) : all_gaps / float(std::max<std::size_t>(f.gap.size(), 1));
      f.period = range + g;
      float sd = 0.0f;
      for (float s : f.gap_std) sd += s;
      sd /= float(std::max<std::size_t>(f.gap_std.size(), 1));
      f.copy_sigma = 0.25f * std::max(sd, 0.2f * g);
    }
    f.period = std::max({f.period, 1.05f * range, 1e-4f * diag()});
    return f;
  }

  // The slots of one track along the domain, in along order, without the exemplar's own
  // elements. original: the extension of the exemplar's chain, from its first and last
  // element outward (templates continue the chain's sequence both ways). Otherwise a copy
  // at lateral place b (family frame) shifted by alpha along: its first slot where the
  // chain's first element would be, then outward.
  std::vector<Slot> plan_track(const Family& f, const Track& t, bool original, float b, float alpha, Rng& rng) const {
    float amin, amax;
    project_range(m_out.domain_min, m_out.domain_max, f.origin, f.u, amin, amax);
    amin -= t.lg;
    amax += t.lg;
    const std::size_t n = t.elements.size();
    auto make = [&](float a, std::size_t seq) {
      const std::size_t k = seq % n;
      const float ae = a - alpha;  // where the track's shape is read, in exemplar coordinates
      const float lat = b + (t.lateral(ae) - t.b_mean) + float(rng.normal(0.0, t.lat_sigma));
      Slot s;
      s.element = t.elements[k];
      s.centre = f.origin + a * f.u + lat * f.n;
      s.angle = f.angle + std::atan(t.slope(ae)) + t.rel[k] + float(rng.normal(0.0, t.ang_sigma));
      s.scale = std::clamp(float(rng.normal(1.0, t.len_rel)), 0.75f, 1.25f);
      return s;
    };
    auto step = [&]() { return std::max(0.3f * t.period, t.period + jit() * t.period_std * float(rng.normal())); };
    // No line plans more slots than the strokes still allowed (degenerate periods).
    const std::size_t budget = m_st.max_strokes - std::min(m_st.max_strokes, m_out.strokes.size());
    std::vector<Slot> fwd, back;
    const float first = t.ab.front().x + alpha, last = original ? t.ab.back().x : first;
    if (!original) fwd.push_back(make(first, 0));
    std::size_t seq = original ? n : 1;
    for (float a = last + step(); a <= amax && fwd.size() < budget; a += step()) fwd.push_back(make(a, seq++));
    // Backwards the sequence runs in reverse, continuing from the first element.
    std::size_t k = 0;
    for (float a = first - step(); a >= amin && back.size() < budget; a -= step()) {
      ++k;
      back.push_back(make(a, (n - (k % n)) % n));
    }
    std::vector<Slot> out(back.rbegin(), back.rend());
    out.insert(out.end(), fwd.begin(), fwd.end());
    return out;
  }

  void emit_family(const Family& f, Rng& rng) {
    float lmin, lmax;
    project_range(m_out.domain_min, m_out.domain_max, f.origin, f.n, lmin, lmax);
    const float b0 = f.tracks.front().b_mean, b1 = f.tracks.back().b_mean;
    float lg = 0.0f;
    for (const Track& t : f.tracks) lg = std::max(lg, t.lg);
    const int j0 = int(std::floor((lmin - b1 - lg) / f.period)) - 1;
    const int j1 = int(std::ceil((lmax - b0 + lg) / f.period)) + 1;
    // The exemplar's own copy (j = 0): its strokes as drawn, then each chain extended.
    std::vector<int> cluster(f.tracks.size());
    for (std::size_t k = 0; k < f.tracks.size() && !full(); ++k) {
      cluster[k] = m_next_cluster++;
      for (int el : f.tracks[k].elements) {
        const StrokeElement& e = m_tree.elements[std::size_t(el)];
        if (!full()) place_clone(e, {el, e.center, e.angle, 1.0f, true}, cluster[k], f.tracks[k].chain);
      }
    }
    Rng own = rng.fork(3);
    for (std::size_t k = 0; k < f.tracks.size() && !full(); ++k) {
      const Track& t = f.tracks[k];
      Rng sub = own.fork(std::uint64_t(k) + 1);
      emit_slots(plan_track(f, t, true, t.b_mean, 0.0f, sub), t.chain, cluster[k]);
    }
    // Copies outward from it, each line placed against what is already there.
    std::vector<int> order;
    for (int r = 1; r <= std::max(-j0, j1); ++r)
      for (int j : {r, -r})
        if (j >= j0 && j <= j1) order.push_back(j);
    for (const int j : order) {
      if (full() || m_st.job.cancelled()) return;
      Rng copy_rng = rng.fork(std::uint64_t(j - j0) + 17);
      // Lateral places regenerated from the exemplar's gaps, each with the spread of the
      // band that joins the two neighbours (fine gaps stay fine, coarse ones coarse).
      float b = float(j) * f.period + b0 + float(copy_rng.normal(0.0, jit() * f.copy_sigma));
      for (std::size_t k = 0; k < f.tracks.size() && !full(); ++k) {
        if (k > 0)
          b += std::max(0.3f * f.gap[k - 1], f.gap[k - 1] + float(copy_rng.normal(0.0, jit() * f.gap_std[k - 1])));
        const Track& t = f.tracks[k];
        Rng sub = copy_rng.fork(std::uint64_t(k) + 5);
        // Each line's along phase is its own (uniform over its period), so the gaps of
        // neighbouring lines do not line up into empty lanes across the band.
        const float alpha = float(sub.uniform(-0.5, 0.5)) * std::min(jit(), 1.0f) * t.period;
        emit_slots(plan_track(f, t, false, b, alpha, sub), t.chain, -1);
      }
    }
  }

  // cluster < 0: a new chain instance (its own cluster id, taken when a slot is placed).
  void emit_slots(const std::vector<Slot>& slots, int sid, int cluster) {
    for (const Slot& s : slots) {
      if (full()) return;
      if (s.element < 0 || !in_domain(s.centre) || drawn_territory(s.centre)) continue;
      if (cluster < 0) cluster = m_next_cluster++;
      place_clone(m_tree.elements[std::size_t(s.element)], s, cluster, sid);
    }
  }

  void place_clone(const StrokeElement& e, const Slot& slot, int cluster, int sid) {
    const ExemplarStroke& src = m_ex.strokes[std::size_t(e.stroke)];
    SynthStroke out;
    out.color = src.color;
    out.width = src.width;
    out.cluster = cluster;
    out.source_support = sid;
    out.source_stroke = e.stroke;
    const float da = slot.angle - e.angle;
    const float c = std::cos(da), s = std::sin(da);
    out.points.reserve(src.points.size());
    for (auto& p : src.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      if (slot.exemplar) {
        out.points.push_back(p);
        continue;
      }
      const glm::vec2 d = (p - e.center) * slot.scale;
      out.points.push_back(slot.centre + glm::vec2(c * d.x - s * d.y, s * d.x + c * d.y));
    }
    out.support_length = e.length * slot.scale;
    out.support_center = slot.centre;
    out.direction = dir_of(slot.angle);
    m_out.strokes.push_back(std::move(out));
  }

  // Bridson's Poisson-disk sampling of radius r grown from the given exemplar elements
  // (placed as drawn), each new sample a clone of one of them. At the
  // radius sqrt(kPoissonPacking / density) the near-maximal sampling has the exemplar's
  // density over its own extent, and no hole in it is much wider than r. Dots get any
  // rotation (they are isotropic); fibres keep their template's orientation, jittered.
  void emit_scatter(const std::vector<int>& elements, float radius, bool isotropic, Rng& rng) {
    if (elements.empty()) return;
    const glm::vec2 lo = m_out.domain_min, hi = m_out.domain_max;
    const glm::vec2 size = hi - lo;
    const float r = std::max(std::isfinite(radius) ? radius : 0.0f, 1e-5f * glm::length(size));
    const float cell = r / std::sqrt(2.0f);
    const int gx = std::clamp(int(std::ceil(size.x / cell)), 1, 1024), gy = std::clamp(int(std::ceil(size.y / cell)), 1, 1024);
    const float cx = size.x / float(gx), cy = size.y / float(gy);
    std::vector<std::vector<glm::vec2>> grid(std::size_t(gx) * std::size_t(gy));
    auto cell_of = [&](glm::vec2 p, int& i, int& j) {
      i = std::clamp(int((p.x - lo.x) / cx), 0, gx - 1);
      j = std::clamp(int((p.y - lo.y) / cy), 0, gy - 1);
    };
    const int reach = int(std::ceil(r / std::min(cx, cy)));
    auto free_at = [&](glm::vec2 p) {
      int i, j;
      cell_of(p, i, j);
      for (int b = std::max(0, j - reach); b <= std::min(gy - 1, j + reach); ++b)
        for (int a = std::max(0, i - reach); a <= std::min(gx - 1, i + reach); ++a)
          for (auto& q : grid[std::size_t(b) * std::size_t(gx) + std::size_t(a)])
            if (glm::dot(q - p, q - p) < r * r) return false;
      return true;
    };
    auto insert = [&](glm::vec2 p) {
      int i, j;
      cell_of(p, i, j);
      grid[std::size_t(j) * std::size_t(gx) + std::size_t(i)].push_back(p);
    };
    float length_mean = 0.0f, length_var = 0.0f;
    for (int c : elements) length_mean += m_tree.elements[std::size_t(c)].length;
    length_mean /= float(elements.size());
    for (int c : elements) length_var += std::pow(m_tree.elements[std::size_t(c)].length - length_mean, 2.0f);
    const float len_rel =
        jit() * std::max(std::sqrt(length_var / float(elements.size())) / std::max(length_mean, 1e-6f), kMinLengthRelStd);
    std::vector<glm::vec2> active;
    std::vector<int> deck;
    for (int c : elements) {
      const StrokeElement& e = m_tree.elements[std::size_t(c)];
      if (full()) return;
      place_clone(e, {c, e.center, e.angle, 1.0f, true}, m_next_cluster++, m_tree.lowest_support[std::size_t(c)]);
      insert(e.center);
      active.push_back(e.center);
    }
    for (std::size_t iter = 0; !active.empty() && !full(); ++iter) {
      if ((iter & 1023) == 0 && m_st.job.cancelled()) return;
      const std::size_t at = rng.below(std::uint32_t(active.size()));
      const glm::vec2 p = active[at];
      bool found = false;
      for (int t = 0; t < kPoissonTries && !found; ++t) {
        // Uniform over the annulus [r, 2r] around p.
        const float rad = r * std::sqrt(float(rng.uniform(1.0, 4.0)));
        const glm::vec2 q = p + rad * dir_of(float(rng.uniform(0.0, 2.0 * kPi)));
        if (!in_domain(q) || drawn_territory(q) || !free_at(q)) continue;
        insert(q);
        active.push_back(q);
        found = true;
        // Templates are dealt from a shuffled deck of all of them, so each is cloned as often
        // as the others (the exemplar's proportions, hence its orientation histogram).
        if (deck.empty()) {
          deck = elements;
          for (std::size_t k = deck.size(); k > 1; --k) std::swap(deck[k - 1], deck[rng.below(std::uint32_t(k))]);
        }
        const int c = deck.back();
        deck.pop_back();
        const StrokeElement& e = m_tree.elements[std::size_t(c)];
        const float ang = isotropic ? e.angle + float(rng.uniform(-kPi, kPi)) * std::min(jit(), 1.0f)
                                    : e.angle + float(rng.normal(0.0, jit() * kMinAngleStd));
        const float scale = std::clamp(float(rng.normal(1.0, len_rel)), 0.75f, 1.25f);
        place_clone(e, {c, q, ang, scale, false}, m_next_cluster++, m_tree.lowest_support[std::size_t(c)]);
      }
      if (!found) {
        active[at] = active.back();
        active.pop_back();
      }
    }
  }

  const Exemplar& m_ex;
  const VectorTextureSettings& m_st;
  VectorTextureResult& m_out;
  const SupportTree& m_tree;
  Rng m_rng;
  std::vector<int> m_parent;     // per support: the band (or root) holding it
  int m_next_cluster = 0;
  bool m_hit_limit = false;
};

}  // namespace

std::optional<VectorTextureResult> synthesize_vector_texture(const Exemplar& exemplar,
                                                             const VectorTextureSettings& settings) {
  VectorTextureResult out;
  out.tree = analyse_supports(exemplar, settings.analysis);
  out.note = out.tree.note;
  float k = settings.k;
  if (!std::isfinite(k) || k < 1.0f || k > 64.0f) {
    const float fixed = std::isfinite(k) ? std::clamp(k, 1.0f, 64.0f) : 4.0f;
    out.note += "k=" + std::to_string(k) + " out of [1, 64], used " + std::to_string(fixed) + ". ";
    k = fixed;
  }
  const glm::vec2 c = 0.5f * (out.tree.frame_min + out.tree.frame_max);
  const glm::vec2 half = 0.5f * k * (out.tree.frame_max - out.tree.frame_min);
  out.domain_min = c - half;
  out.domain_max = c + half;
  if (settings.job.cancelled()) return std::nullopt;
  VectorTextureSettings st = settings;
  if (!std::isfinite(st.jitter) || st.jitter < 0.0f) st.jitter = 1.0f;
  Synthesizer syn(exemplar, st, out);
  if (!syn.run()) return std::nullopt;
  out.cluster_count = syn.clusters();
  if (syn.hit_limit()) out.note += "stopped at max_strokes=" + std::to_string(st.max_strokes) + ". ";
  return out;
}

}  // namespace bs::synth
