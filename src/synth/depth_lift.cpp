#include "synth/depth_lift.hpp"

#include <algorithm>
#include <cmath>

#include "core/rng.hpp"

namespace bs::synth {
namespace {

float sane_depth(float h) { return (std::isfinite(h) && h > 0.0f) ? h : 1.0f; }

// x mod m into [0, m), robust to the float rounding that can give exactly m.
float pos_mod(float x, float m) {
  float r = std::fmod(x, m);
  if (r < 0.0f) r += m;
  if (r >= m) r = 0.0f;
  return r;
}

}  // namespace

ClusterDepth cluster_depth(int cluster, const DepthLiftSettings& st) {
  const float h = sane_depth(st.depth);
  const float ms = std::isfinite(st.max_slope) ? std::clamp(std::abs(st.max_slope), 0.0f, 1.5f) : 0.7853982f;
  Rng base(st.seed);
  Rng r = base.fork(std::uint64_t(std::int64_t(cluster)) + 0x51ULL);
  ClusterDepth d;
  d.mid_depth = float(r.uniform(0.0, double(h)));
  d.slope = float(r.uniform(-double(ms), double(ms)));
  return d;
}

std::optional<std::vector<Stroke3D>> lift_to_3d(const std::vector<SynthStroke>& strokes,
                                                const DepthLiftSettings& st) {
  std::vector<Stroke3D> out;
  out.reserve(strokes.size());
  int last_cluster = 0;
  ClusterDepth cd{};
  bool have = false;
  float half_max = 0.0f;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    if ((i & 255) == 0 && st.job.cancelled()) return std::nullopt;
    const SynthStroke& s = strokes[i];
    if (!have || s.cluster != last_cluster) {
      cd = cluster_depth(s.cluster, st);
      last_cluster = s.cluster;
      have = true;
    }
    const float t = std::tan(cd.slope);
    glm::vec2 u = s.direction;
    const float ul = std::sqrt(u.x * u.x + u.y * u.y);
    u = (std::isfinite(ul) && ul > 0.0f) ? u / ul : glm::vec2(1.0f, 0.0f);
    // Projections are clamped to the support segment so a point that rounding (or a
    // caller's stroke) puts past its end cannot leave the depth bounds.
    half_max = 0.5f * std::max(0.0f, std::isfinite(s.support_length) ? s.support_length : 0.0f);
    Stroke3D o;
    o.color = s.color;
    o.width = s.width;
    o.cluster = s.cluster;
    o.points.reserve(s.points.size());
    for (auto& p : s.points) {
      const float a = std::clamp(glm::dot(p - s.support_center, u), -half_max, half_max);
      o.points.push_back({p.x, p.y, cd.mid_depth + a * t});
    }
    out.push_back(std::move(o));
  }
  st.job.report(1.0f);
  return out;
}

float toroidal_depth(float z, float h) {
  if (!(std::isfinite(h) && h > 0.0f) || !std::isfinite(z)) return z;
  return pos_mod(z, h);
}

float wrapped_layer_depth(float z, float camera_z, float h, int layers) {
  if (!(std::isfinite(h) && h > 0.0f) || !std::isfinite(z) || !std::isfinite(camera_z)) return z;
  const float period = h * float(std::max(layers, 1));
  return camera_z + pos_mod(z - camera_z, period);
}

float stroke_layer_shift(float center_z, int layer, float camera_z, float h, int layers) {
  if (!(std::isfinite(h) && h > 0.0f) || !std::isfinite(center_z)) return 0.0f;
  const float base = toroidal_depth(center_z, h) + float(std::clamp(layer, 0, std::max(layers, 1) - 1)) * h;
  return wrapped_layer_depth(base, camera_z, h, layers) - center_z;
}

std::vector<float> visible_layer_depths(float z, float camera_z, float h, int layers) {
  std::vector<float> out;
  const int L = std::max(layers, 1);
  if (!(std::isfinite(h) && h > 0.0f) || !std::isfinite(z)) return {z};
  const float base = toroidal_depth(z, h);
  for (int l = 0; l < L; ++l) out.push_back(wrapped_layer_depth(base + float(l) * h, camera_z, h, L));
  std::sort(out.begin(), out.end());
  return out;
}

glm::vec2 wrap_xy(glm::vec2 p, glm::vec2 camera_xy, glm::vec2 domain_min, glm::vec2 domain_max) {
  glm::vec2 out = p;
  for (int a = 0; a < 2; ++a) {
    const float period = domain_max[a] - domain_min[a];
    if (!(std::isfinite(period) && period > 0.0f) || !std::isfinite(p[a])) continue;
    const float lo = camera_xy[a] - 0.5f * period;
    out[a] = lo + pos_mod(p[a] - lo, period);
  }
  return out;
}

}  // namespace bs::synth
