#include "anim/flow_field.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include <glm/geometric.hpp>

#include "core/log.hpp"

namespace bs::anim {

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Whether the flow of a branch with `sign` runs into the node at its end `e`.
bool into(const BranchEnd& e, int sign) { return sign != 0 && (e.at_start ? sign < 0 : sign > 0); }
int sign_out(const BranchEnd& e) { return e.at_start ? 1 : -1; }

}  // namespace

SpeedProfile SpeedProfile::from_samples(std::span<const float> values, std::string* error) {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return SpeedProfile{};
  };
  if (values.empty()) return fail("speed profile: no sample");
  for (float v : values)
    if (!std::isfinite(v) || v < 0.0f) return fail("speed profile: a sample is negative or not finite");
  if (!(values[0] > 0.0f)) return fail("speed profile: no speed on the axis");
  SpeedProfile p;
  p.m_samples.clear();
  float running = 1.0f;
  for (float v : values) {
    running = std::min(running, v / values[0]);
    p.m_samples.push_back(running);
  }
  if (p.m_samples.size() == 1) p.m_samples.push_back(p.m_samples[0]);
  if (error) error->clear();
  return p;
}

SpeedProfile SpeedProfile::parabolic(float wall) {
  wall = std::isfinite(wall) ? std::clamp(wall, 0.0f, 1.0f) : 0.0f;
  std::vector<float> v(33);
  for (std::size_t k = 0; k < v.size(); ++k) {
    const float d = float(k) / float(v.size() - 1);
    v[k] = 1.0f - (1.0f - wall) * d * d;
  }
  return from_samples(v);
}

float SpeedProfile::at(float depth) const {
  if (!(depth > 0.0f)) return m_samples.front();
  if (!(depth < 1.0f)) return m_samples.back();
  const float u = depth * float(m_samples.size() - 1);
  const auto k = std::min<std::size_t>(std::size_t(u), m_samples.size() - 2);
  const float f = u - float(k);
  return m_samples[k] + f * (m_samples[k + 1] - m_samples[k]);
}

FlowField::FlowField(const VesselCoordinates& vessel, const FlowSketch& sketch) : m_vessel(&vessel), m_sketch(sketch) {
  const BranchGraph& g = vessel.graph();
  const std::size_t nb = g.branches().size();
  m_sign.assign(nb, 0);
  std::vector<float> factor(nb, 0.0f);
  m_speed.assign(nb, 0.0f);
  if (nb == 0) return;

  if (!std::isfinite(m_sketch.max_speed) || m_sketch.max_speed < 0.0f) {
    log::warn("flow: the sketched speed is negative or not finite; no flow");
    m_sketch.max_speed = 0.0f;
  }
  const float dir_len = glm::length(m_sketch.direction);
  VesselPoint at;
  if (finite(m_sketch.point)) at = vessel.locate(m_sketch.point);
  if (!at.valid || !finite(m_sketch.direction) || !(dir_len > 0.0f) || !std::isfinite(dir_len)) {
    log::warn("flow: the sketch's point or direction is not usable; the flow runs along the first branch");
    m_root = 0;
    m_sign[0] = 1;
  } else {
    m_root = at.branch;
    m_sign[m_root] = glm::dot(at.frame.tangent, m_sketch.direction) >= 0.0f ? 1 : -1;
  }
  factor[m_root] = 1.0f;

  auto area = [&](const BranchEnd& e) {
    const float r = g.end_radius(e);
    return r * r;
  };
  std::deque<std::uint32_t> queue{m_root};
  while (!queue.empty()) {
    const std::uint32_t b = queue.front();
    queue.pop_front();
    const Branch& br = g.branches()[b];
    for (const std::uint32_t n : {br.start_node, br.end_node}) {
      if (n == kNoIndex) continue;
      const auto& ends = g.nodes()[n].ends;
      if (ends.size() < 2) continue;
      std::vector<BranchEnd> fresh;
      const BranchEnd* inflow = nullptr;
      for (const BranchEnd& e : ends) {
        if (m_sign[e.branch] == 0)
          fresh.push_back(e);
        else if (!inflow && into(e, m_sign[e.branch]))
          inflow = &e;
      }
      if (fresh.empty()) continue;
      bool inflow_is_new = false;
      if (!inflow) {
        // We came from downstream: b flows out here. Its straightest continuation brings the
        // flow in.
        const BranchEnd* mine = nullptr;
        for (const BranchEnd& e : ends)
          if (e.branch == b && !mine) mine = &e;
        const glm::vec3 out_b = g.outward(*mine);
        std::size_t best = 0;
        for (std::size_t k = 1; k < fresh.size(); ++k)
          if (glm::dot(g.outward(fresh[k]), out_b) < glm::dot(g.outward(fresh[best]), out_b)) best = k;
        m_sign[fresh[best].branch] = -sign_out(fresh[best]);
        for (const BranchEnd& e : ends)
          if (e.branch == fresh[best].branch && e.at_start == fresh[best].at_start) inflow = &e;
        inflow_is_new = true;
      }
      std::vector<std::uint32_t> added;
      if (inflow_is_new) added.push_back(inflow->branch);
      for (const BranchEnd& e : fresh)
        if (m_sign[e.branch] == 0) {
          m_sign[e.branch] = sign_out(e);
          added.push_back(e.branch);
        }
      // Flux: the inflow's speed * area leaves by the outflows in proportion to their areas,
      // i.e. at one speed q on all of them.
      float out_area = 0.0f;
      for (const BranchEnd& e : ends)
        if (m_sign[e.branch] != 0 && !into(e, m_sign[e.branch])) out_area += area(e);
      const float in_area = area(*inflow);
      float q;
      if (inflow_is_new) {
        q = factor[b];
        factor[inflow->branch] =
            std::clamp(in_area > 0.0f ? q * out_area / in_area : q, 1.0f / kMaxSpeedFactor, kMaxSpeedFactor);
      } else {
        q = out_area > 0.0f ? factor[inflow->branch] * in_area / out_area : factor[inflow->branch];
      }
      q = std::clamp(q, 1.0f / kMaxSpeedFactor, kMaxSpeedFactor);
      for (std::uint32_t a : added)
        if (!(inflow_is_new && a == inflow->branch)) factor[a] = q;
      for (std::uint32_t a : added) queue.push_back(a);
    }
  }
  for (std::size_t b = 0; b < nb; ++b) m_speed[b] = m_sign[b] != 0 ? m_sketch.max_speed * factor[b] : 0.0f;

  for (std::uint32_t n = 0; n < g.nodes().size(); ++n) {
    const auto& ends = g.nodes()[n].ends;
    if (ends.size() < 3) continue;
    JunctionSplit split;
    split.node = n;
    for (const BranchEnd& e : ends) {
      const int sg = m_sign[e.branch];
      if (sg == 0) continue;
      if (into(e, sg) && split.inflow.branch == kNoIndex)
        split.inflow = e;
      else if (!into(e, sg))
        split.outflows.push_back(e);
    }
    if (split.inflow.branch == kNoIndex || split.outflows.empty()) continue;
    float total = 0.0f;
    for (const BranchEnd& e : split.outflows) total += area(e);
    for (const BranchEnd& e : split.outflows)
      split.shares.push_back(total > 0.0f ? area(e) / total : 1.0f / float(split.outflows.size()));
    m_splits.push_back(std::move(split));
  }
}

glm::vec3 FlowField::velocity(const VesselPoint& at, float depth) const {
  if (!at.valid) return glm::vec3(0.0f);
  const int sign = m_sign[at.branch];
  if (sign == 0 || !(depth <= 1.0f)) return glm::vec3(0.0f);
  return at.frame.tangent * (float(sign) * m_speed[at.branch] * m_sketch.profile.at(depth));
}

glm::vec3 FlowField::velocity(const glm::vec3& p) const {
  const VesselPoint at = m_vessel->locate(p);
  return velocity(at, m_vessel->depth(p, at));
}

Frame FlowField::flow_frame(const VesselPoint& at) const {
  Frame f = at.frame;
  if (at.valid && m_sign[at.branch] < 0) f.tangent = -f.tangent;
  return f;
}

}  // namespace bs::anim
