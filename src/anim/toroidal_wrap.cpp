#include "anim/toroidal_wrap.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/rng.hpp"

namespace bs::anim {

namespace {

constexpr float kFar = 1e30f;

std::uint64_t element_key(std::uint64_t seed, const ElementRef& e, std::int64_t step) {
  Rng a(seed ^ 0x6a09e667f3bcc909ULL);
  Rng b(a.next_u64() ^ e.shape);
  Rng c(b.next_u64() ^ (std::uint64_t(e.fill) << 32 | e.clone));
  Rng d(c.next_u64() ^ std::uint64_t(step));
  return d.next_u64();
}

}  // namespace

ToroidalWrap::ToroidalWrap(const FlowField& flow) : m_flow(&flow) {
  const BranchGraph& g = flow.vessel().graph();
  m_outlet_of_branch.assign(g.branches().size(), kNoIndex);
  m_inlet_of_branch.assign(g.branches().size(), kNoIndex);
  float inlet_area = 0.0f;
  for (std::uint32_t n = 0; n < g.nodes().size(); ++n) {
    const BranchNode& node = g.nodes()[n];
    if (!node.free_end()) continue;
    const BranchEnd& e = node.ends.front();
    const int sign = flow.direction(e.branch);
    if (sign == 0) continue;
    WrapEnd w;
    w.node = n;
    w.end = e;
    w.point = g.skeleton().points[node.vertex];
    w.radius = g.skeleton().radii[node.vertex];
    // The flow leaves a free end at a branch's start when it runs in vertex order.
    const bool inlet = e.at_start == (sign > 0);
    if (inlet) {
      m_inlet_of_branch[e.branch] = std::uint32_t(m_inlets.size());
      inlet_area += w.radius * w.radius;
      m_inlets.push_back(w);
    } else {
      m_outlet_of_branch[e.branch] = std::uint32_t(m_outlets.size());
      m_outlets.push_back(w);
    }
  }
  for (WrapEnd& w : m_inlets) w.share = inlet_area > 0.0f ? w.radius * w.radius / inlet_area : 0.0f;
}

float ToroidalWrap::before_end(const glm::vec3& p, const VesselPoint& at, const BranchEnd& e) const {
  const BranchGraph& g = m_flow->vessel().graph();
  const Branch& br = g.branches()[e.branch];
  const float along = e.at_start ? at.s : br.length() - at.s;
  const glm::vec3 end = e.at_start ? g.vertex_point(e.branch, 0)
                                   : g.vertex_point(e.branch, std::uint32_t(br.vertices.size() - 1));
  const float beyond = glm::dot(p - end, -g.outward(e));
  return along - std::max(beyond, 0.0f);
}

float ToroidalWrap::to_outlet(const glm::vec3& p, const VesselPoint& at) const {
  if (!m_flow || !at.valid) return kFar;
  const std::uint32_t k = m_outlet_of_branch[at.branch];
  return k == kNoIndex ? kFar : before_end(p, at, m_outlets[k].end);
}

float ToroidalWrap::from_inlet(const glm::vec3& p, const VesselPoint& at) const {
  if (!m_flow || !at.valid) return kFar;
  const std::uint32_t k = m_inlet_of_branch[at.branch];
  return k == kNoIndex ? kFar : before_end(p, at, m_inlets[k].end);
}

float ToroidalWrap::opacity(const glm::vec3& p, const VesselPoint& at, float radius) const {
  const float fade = kFadeRadii * radius;
  if (!(fade > 0.0f)) return 1.0f;
  const float d = std::min(to_outlet(p, at), from_inlet(p, at));
  return std::clamp(d / fade, 0.0f, 1.0f);
}

WrapResult ToroidalWrap::wrap(const glm::vec3& p, const VesselPoint& at, const glm::vec3& v, std::uint64_t seed,
                              const ElementRef& element, std::int64_t step, glm::vec3* carried) const {
  WrapResult out;
  out.position = p;
  out.velocity = v;
  if (m_inlets.empty()) return out;
  const float before = to_outlet(p, at);
  if (before > 0.0f) return out;

  std::uint32_t pick = 0;
  if (m_inlets.size() > 1) {
    const double u = double(element_key(seed, element, step) >> 11) * 0x1.0p-53;
    double acc = 0.0;
    for (pick = 0; pick + 1 < m_inlets.size(); ++pick) {
      acc += m_inlets[pick].share;
      if (u < acc) break;
    }
  }
  const WrapEnd& in = m_inlets[pick];
  const FlowField& flow = *m_flow;
  const VesselCoordinates& vessel = flow.vessel();
  const BranchGraph& g = vessel.graph();

  // Where it is across the outlet, in the outlet's flow frame.
  const Frame fo = flow.flow_frame(at);
  const glm::vec3 bo = fo.binormal();
  glm::vec3 offset = p - at.axis;
  offset -= glm::dot(offset, fo.tangent) * fo.tangent;
  const float a = glm::dot(offset, fo.normal), b = glm::dot(offset, bo);

  const Branch& bi = g.branches()[in.end.branch];
  const float overshoot = std::min(-before, bi.length());
  const float s = in.end.at_start ? overshoot : bi.length() - overshoot;
  Frame fi = vessel.frame_at(in.end.branch, s);
  if (flow.direction(in.end.branch) < 0) fi.tangent = -fi.tangent;
  const glm::vec3 binormal_in = fi.binormal();
  const float scale = at.radius > 0.0f ? g.radius_at(in.end.branch, s) / at.radius : 1.0f;

  auto carry = [&](const glm::vec3& w) {
    return glm::dot(w, fo.tangent) * fi.tangent + glm::dot(w, fo.normal) * fi.normal + glm::dot(w, bo) * binormal_in;
  };
  out.wrapped = true;
  out.inlet = pick;
  out.position = g.point_at(in.end.branch, s) + scale * (a * fi.normal + b * binormal_in);
  out.velocity = carry(v);
  if (carried) *carried = carry(*carried);
  return out;
}

}  // namespace bs::anim
