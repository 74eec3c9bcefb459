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

glm::vec2 dir_of(float a) { return {std::cos(a), std::sin(a)}; }

struct Frame {
  glm::vec2 o;
  float angle;
  glm::vec2 u() const { return dir_of(angle); }
  glm::vec2 n() const { return {-std::sin(angle), std::cos(angle)}; }
};

// Length of the chord of the box [lo, hi] through c along d (0 when c is outside).
float chord(glm::vec2 lo, glm::vec2 hi, glm::vec2 c, glm::vec2 d) {
  float t0 = -1e30f, t1 = 1e30f;
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (c[a] < lo[a] || c[a] > hi[a]) return 0.0f;
      continue;
    }
    float ta = (lo[a] - c[a]) / d[a], tb = (hi[a] - c[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0f, t1 - t0);
}

// Chords through a support's centre along and across it, scaled together so that their
// product is the frame area: one element per (along chord x across chord) keeps the
// exemplar's count per frame area whatever the support's angle in the frame.
void density_chords(glm::vec2 lo, glm::vec2 hi, glm::vec2 c, glm::vec2 u, float& along, float& across) {
  const glm::vec2 n{-u.y, u.x};
  along = chord(lo, hi, c, u);
  across = chord(lo, hi, c, n);
  const float area = (hi.x - lo.x) * (hi.y - lo.y);
  if (along > 0 && across > 0) {
    const float k = std::sqrt(area / (along * across));
    along *= k;
    across *= k;
  } else {
    along = across = std::sqrt(area);
  }
}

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

// q(p) of a support, extended by its end tangents outside the children's p range.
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

class Synthesizer {
public:
  Synthesizer(const Exemplar& ex, const VectorTextureSettings& st, VectorTextureResult& out)
      : m_ex(ex), m_st(st), m_out(out), m_tree(out.tree), m_rng(st.seed) {}

  bool run() {
    const Support& root = m_tree.supports[std::size_t(m_tree.root)];
    const std::size_t total = root.children.size();
    for (std::size_t t = 0; t < total; ++t) {
      if (m_st.job.cancelled()) return false;
      const int sid = root.children[t];
      Rng rng = m_rng.fork(std::uint64_t(sid) + 1);
      const Support& s = m_tree.supports[std::size_t(sid)];
      if (s.kind == SupportKind::points)
        emit_points(s, rng);
      else
        emit_top(sid, rng);
      if (m_st.job.cancelled()) return false;
      m_st.job.report(float(t + 1) / float(std::max<std::size_t>(total, 1)));
    }
    return true;
  }

  int clusters() const { return m_next_cluster; }
  bool hit_limit() const { return m_hit_limit; }

private:
  float jit() const { return m_st.jitter; }
  glm::vec2 fmin() const { return m_tree.frame_min; }
  glm::vec2 fmax() const { return m_tree.frame_max; }
  bool full() {
    if (m_out.strokes.size() >= m_st.max_strokes) m_hit_limit = true;
    return m_hit_limit;
  }
  bool in_domain(glm::vec2 p) const {
    return p.x >= m_out.domain_min.x && p.x <= m_out.domain_max.x && p.y >= m_out.domain_min.y &&
           p.y <= m_out.domain_max.y;
  }

  // A support's typical element length, for default spacings and floors.
  float typical_length(const Support& s) const {
    if (s.kind == SupportKind::chain) return std::max(s.ribbon.length_mean, 1e-6f);
    float sum = 0;
    int n = 0;
    for (int c : s.children) {
      sum += typical_length(m_tree.supports[std::size_t(c)]);
      ++n;
    }
    return n ? sum / float(n) : 1.0f;
  }

  // Along period of a chain: its spacing, or for a chain of one the density chord.
  float chain_period(const Support& s) const {
    const float lg = std::max(s.ribbon.length_mean, 1e-6f);
    float mu = s.ribbon.spacing_mean;
    if (s.children.size() < 2) {
      float along_chord, across_chord;
      density_chords(fmin(), fmax(), s.origin, s.direction, along_chord, across_chord);
      mu = std::max(1.05f * lg, along_chord);
    }
    return std::max(mu, std::max(0.05f * lg, 1e-4f * glm::length(fmax() - fmin())));
  }
  // The along period of the chains under a support (the first chain found).
  float along_period(const Support& s) const {
    if (s.kind == SupportKind::chain) return chain_period(s);
    return s.children.empty() ? 0.0f : along_period(m_tree.supports[std::size_t(s.children[0])]);
  }

  void emit_top(int sid, Rng& rng) {
    const Support& s = m_tree.supports[std::size_t(sid)];
    float along_chord, across_chord;
    density_chords(fmin(), fmax(), s.origin, s.direction, along_chord, across_chord);
    float period;
    if (s.kind == SupportKind::band) {
      const float own = (s.ribbon.p_max - s.ribbon.p_min) + s.ribbon.spacing_mean;
      period = std::max(own, across_chord);
    } else {
      period = across_chord;
    }
    const float lg = typical_length(s);
    period = std::max({period, s.width_max - s.width_min, 0.05f * lg, 1e-4f * glm::length(fmax() - fmin())});
    float lmin, lmax;
    project_range(m_out.domain_min, m_out.domain_max, s.origin, s.normal, lmin, lmax);
    const int j0 = int(std::floor((lmin - s.width_max) / period)) - 1;
    const int j1 = int(std::ceil((lmax - s.width_min) / period)) + 1;
    const float dup_sigma =
        jit() * 0.25f * (s.kind == SupportKind::band ? std::max(s.ribbon.spacing_std, 0.2f * s.ribbon.spacing_mean)
                                                     : 0.05f * period);
    const float dup_angle = jit() * 0.5f * std::max(s.ribbon.angle_std, kMinAngleStd);
    for (int j = j0; j <= j1 && !full(); ++j) {
      if (m_st.job.cancelled()) return;
      Frame f{s.origin + float(j) * period * s.normal, s.angle};
      if (j != 0) {
        f.o += float(rng.normal(0.0, dup_sigma)) * s.normal;
        // A random along phase per copy, so copies do not line up into a lattice; the
        // chains inside a band copy then share it (the band stays coherent).
        f.o += float(rng.uniform(-0.5, 0.5)) * std::min(jit(), 1.0f) * along_period(s) * s.direction;
        f.angle += float(rng.normal(0.0, dup_angle));
      }
      Rng sub = rng.fork(std::uint64_t(j - j0) + 17);
      emit_support(sid, f, j == 0, sub.next_u64(), sub);
    }
  }

  // step_seed: the along-step sequence shared by all chains of one top-level copy, so the
  // fibres of a band advance together (the band stays a band when extended) while each
  // adds its own small jitter.
  void emit_support(int sid, const Frame& f, bool original, std::uint64_t step_seed, Rng& rng) {
    const Support& s = m_tree.supports[std::size_t(sid)];
    if (s.kind == SupportKind::chain) {
      emit_chain(sid, f, original, step_seed, rng);
      return;
    }
    if (s.kind != SupportKind::band) return;
    if (original) {
      for (int c : s.children) {
        const Support& cs = m_tree.supports[std::size_t(c)];
        Rng sub = rng.fork(std::uint64_t(c) + 3);
        emit_support(c, Frame{cs.origin, cs.angle}, true, step_seed, sub);
        if (full()) return;
      }
      return;
    }
    // Regenerate the band's children in the new frame, templates in lateral order.
    const std::size_t n = s.children.size();
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.child_coords[a].x < s.child_coords[b].x; });
    const float mu = s.ribbon.spacing_mean, sigma = s.ribbon.spacing_std;
    float p = s.ribbon.p_min + float(rng.normal(0.0, 0.5 * jit() * sigma));
    const glm::vec2 fu = f.u(), fn = f.n();
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) p += std::max(0.3f * mu, float(rng.normal(mu, jit() * sigma)));
      const std::size_t t = order[i];
      const int c = s.children[t];
      const Support& cs = m_tree.supports[std::size_t(c)];
      const float q = curve_at(s, p) + float(rng.normal(0.0, jit() * s.ribbon.offset_std));
      const float ang = f.angle + s.child_angles[t] + float(rng.normal(0.0, 0.5 * jit() * s.ribbon.angle_std));
      // The band stores child centres; the child's frame origin sits at a fixed offset
      // from that centre in the child's own frame.
      const float mid = 0.5f * (cs.extent_min + cs.extent_max), midw = 0.5f * (cs.width_min + cs.width_max);
      const glm::vec2 centre = f.o + p * fn + q * fu;
      const glm::vec2 cu = dir_of(ang), cn{-cu.y, cu.x};
      Frame cf{centre - mid * cu - midw * cn, ang};
      Rng sub = rng.fork(std::uint64_t(i) + 5);
      emit_support(c, cf, false, step_seed, sub);
      if (full()) return;
    }
  }

  void place_clone(const StrokeElement& e, glm::vec2 centre, float angle, float scale, int cluster, int sid) {
    const ExemplarStroke& src = m_ex.strokes[std::size_t(e.stroke)];
    SynthStroke out;
    out.color = src.color;
    out.width = src.width;
    out.cluster = cluster;
    out.source_support = sid;
    out.source_stroke = e.stroke;
    const float da = angle - e.angle;
    const float c = std::cos(da), s = std::sin(da);
    out.points.reserve(src.points.size());
    for (auto& p : src.points) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
      const glm::vec2 d = (p - e.center) * scale;
      out.points.push_back(centre + glm::vec2(c * d.x - s * d.y, s * d.x + c * d.y));
    }
    out.support_length = e.length * scale;
    out.support_center = centre;
    out.direction = dir_of(angle);
    m_out.strokes.push_back(std::move(out));
  }

  void emit_chain(int sid, const Frame& f, bool original, std::uint64_t step_seed, Rng& rng) {
    const Support& s = m_tree.supports[std::size_t(sid)];
    const int cluster = m_next_cluster++;
    const std::size_t n = s.children.size();
    const float lg = std::max(s.ribbon.length_mean, 1e-6f);
    const float mu = chain_period(s);
    const float sigma = n < 2 ? 0.1f * mu : s.ribbon.spacing_std;
    const float lat_sigma = jit() * std::max(s.ribbon.offset_std, kMinLateralRel * lg);
    const float ang_sigma = jit() * std::max(s.ribbon.angle_std, kMinAngleStd);
    const float len_rel = jit() * std::max(s.ribbon.length_std / lg, kMinLengthRelStd);
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.child_coords[a].x < s.child_coords[b].x; });
    const glm::vec2 fu = f.u(), fn = f.n();
    float amin, amax;
    project_range(m_out.domain_min, m_out.domain_max, f.o, fu, amin, amax);
    amin -= lg;
    amax += lg;

    auto place_slot = [&](float p, std::size_t seq) {
      const std::size_t t = order[seq % n];
      const StrokeElement& e = m_tree.elements[std::size_t(s.children[t])];
      const float q = curve_at(s, p) + float(rng.normal(0.0, lat_sigma));
      const float tangent = f.angle + std::atan(curve_slope(s, p));
      const float ang = tangent + s.child_angles[t] + float(rng.normal(0.0, ang_sigma));
      const float scale = std::clamp(float(rng.normal(1.0, len_rel)), 0.75f, 1.25f);
      const glm::vec2 c = f.o + p * fu + q * fn;
      if (in_domain(c) && !full()) place_clone(e, c, ang, scale, cluster, sid);
    };
    // Shared part of each step from the copy's sequence (forward and backward streams),
    // plus an individual tenth of it.
    Rng fwd(step_seed), bwd(step_seed ^ 0x9e3779b97f4a7c15ULL);
    bool forward = true;
    auto step = [&]() {
      Rng& shared = forward ? fwd : bwd;
      const float d = float(shared.normal(0.0, jit() * sigma)) + float(rng.normal(0.0, 0.1 * jit() * sigma));
      return std::max(0.3f * mu, mu + d);
    };

    if (original) {
      for (std::size_t i = 0; i < n && !full(); ++i) {
        const StrokeElement& e = m_tree.elements[std::size_t(s.children[i])];
        place_clone(e, e.center, e.angle, 1.0f, cluster, sid);
      }
      float p = s.ribbon.p_max;
      std::size_t seq = n;
      while (!full() && (p += step()) <= amax) place_slot(p, seq++);
      p = s.ribbon.p_min;
      forward = false;
      // Backwards the sequence runs in reverse, continuing from the first element.
      std::size_t back = 0;
      while (!full() && (p -= step()) >= amin) {
        ++back;
        place_slot(p, (n - (back % n)) % n);
      }
      return;
    }
    // The copy's frame already carries its along phase (random per top-level copy);
    // here only the chain's own spacing jitter.
    const float p0 = s.ribbon.p_min + float(rng.normal(0.0, 0.5 * jit() * sigma));
    std::size_t seq = 0;
    float p = p0;
    place_slot(p, seq++);
    while (!full() && (p += step()) <= amax) place_slot(p, seq++);
    p = p0;
    forward = false;
    std::size_t back = 0;
    while (!full() && (p -= step()) >= amin) {
      ++back;
      place_slot(p, (n - (back % n)) % n);
    }
  }

  void emit_points(const Support& s, Rng& rng) {
    const glm::vec2 lo = m_out.domain_min, hi = m_out.domain_max;
    const glm::vec2 size = hi - lo;
    const glm::vec2 fs = fmax() - fmin();
    const double target = double(s.density) * (double(size.x) * double(size.y) - double(fs.x) * double(fs.y)) +
                          double(s.children.size());
    const float r = std::max(s.min_distance, 1e-6f * glm::length(size));
    const float cell = r / std::sqrt(2.0f);
    const int gx = std::clamp(int(std::ceil(size.x / cell)), 1, 4096), gy = std::clamp(int(std::ceil(size.y / cell)), 1, 4096);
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
    std::size_t count = 0;
    for (int c : s.children) {
      const StrokeElement& e = m_tree.elements[std::size_t(c)];
      if (full()) return;
      place_clone(e, e.center, e.angle, 1.0f, m_next_cluster++, int(&s - m_tree.supports.data()));
      insert(e.center);
      ++count;
    }
    const float len_rel = jit() * std::max(s.ribbon.length_std / std::max(s.ribbon.length_mean, 1e-6f), kMinLengthRelStd);
    const std::size_t attempts = std::size_t(30.0 * target) + 100;
    const int sid = int(&s - m_tree.supports.data());
    for (std::size_t a = 0; a < attempts && double(count) < target && !full(); ++a) {
      if ((a & 1023) == 0 && m_st.job.cancelled()) return;
      const glm::vec2 p{lo.x + float(rng.uniform()) * size.x, lo.y + float(rng.uniform()) * size.y};
      // The exemplar frame already holds the drawn dots: it is reproduced as drawn.
      if (p.x >= fmin().x && p.x <= fmax().x && p.y >= fmin().y && p.y <= fmax().y) continue;
      if (!free_at(p)) continue;
      insert(p);
      ++count;
      const StrokeElement& e = m_tree.elements[std::size_t(s.children[rng.below(std::uint32_t(s.children.size()))])];
      // Dots are isotropic by definition: any rotation is as faithful as another.
      const float ang = e.angle + float(rng.uniform(-kPi, kPi)) * std::min(jit(), 1.0f);
      const float scale = std::clamp(float(rng.normal(1.0, len_rel)), 0.75f, 1.25f);
      place_clone(e, p, ang, scale, m_next_cluster++, sid);
    }
  }

  const Exemplar& m_ex;
  const VectorTextureSettings& m_st;
  VectorTextureResult& m_out;
  const SupportTree& m_tree;
  Rng m_rng;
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
