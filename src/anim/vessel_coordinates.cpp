#include "anim/vessel_coordinates.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "implicit/field.hpp"
#include "implicit/scalis_kernel.hpp"

namespace bs::anim {

namespace {

constexpr std::size_t kDepthSamples = 1025;
constexpr std::size_t kMaxGridCells = 32768;

glm::vec3 normalised_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float len = glm::length(v);
  return len > 1e-6f && std::isfinite(len) ? v / len : fallback;
}

}  // namespace

VesselCoordinates::VesselCoordinates(const FlowSkeleton& skeleton, const Field* field, float iso)
    : m_graph(sanitised(skeleton)), m_field(field), m_iso(std::isfinite(iso) && iso > 0.0f ? iso : 1.0f) {
  m_frames = graph_frames(m_graph);
  // F(x) / kIso = y^3 sqrt(y), y = (R^2 - x^2) / (R^2 - 1): the infinite segment's profile
  // normalised to the iso-value at x = 1 (scalis_kernel.hpp), without pow.
  const double r2 = scalis::kSupport2;
  m_depth_value.resize(kDepthSamples);
  for (std::size_t k = 0; k < kDepthSamples; ++k) {
    const double x = double(kDepthTableEnd) * double(k) / double(kDepthSamples - 1);
    const double y = std::max(0.0, (r2 - x * x) / (r2 - 1.0));
    m_depth_value[k] = float(double(m_iso) * y * y * y * std::sqrt(y));
  }
  build_grid();
}

float VesselCoordinates::value_at_depth(float x) const {
  if (!(x > 0.0f)) return m_depth_value.front();
  if (!(x < kDepthTableEnd)) return m_depth_value.back();
  const float u = x / kDepthTableEnd * float(kDepthSamples - 1);
  const auto k = std::min<std::size_t>(std::size_t(u), kDepthSamples - 2);
  const float f = u - float(k);
  return m_depth_value[k] + f * (m_depth_value[k + 1] - m_depth_value[k]);
}

float VesselCoordinates::depth(float v) const {
  if (std::isnan(v)) return kDepthTableEnd;
  if (v >= m_depth_value.front()) return 0.0f;
  if (v <= m_depth_value.back()) return kDepthTableEnd;
  // Largest k with value[k] >= v (values decrease with k).
  std::size_t lo = 0, hi = kDepthSamples - 1;
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    if (m_depth_value[mid] >= v)
      lo = mid;
    else
      hi = mid;
  }
  const float a = m_depth_value[lo], b = m_depth_value[hi];
  const float f = a > b ? (a - v) / (a - b) : 0.0f;
  return (float(lo) + f) * kDepthTableEnd / float(kDepthSamples - 1);
}

float VesselCoordinates::depth(const glm::vec3& p, const VesselPoint& at) const {
  if (m_field) return depth(m_field->value(p));
  return at.valid && at.radius > 0.0f ? at.distance / at.radius : kDepthTableEnd;
}

void VesselCoordinates::build_grid() {
  const FlowSkeleton& s = m_graph.skeleton();
  if (s.segments.empty()) return;
  std::vector<AABB> boxes(s.segments.size());
  std::vector<float> radii;
  for (std::size_t k = 0; k < s.segments.size(); ++k) {
    const auto [a, b] = s.segments[k];
    const float r = std::max(s.radii[a], s.radii[b]);
    boxes[k].grow(s.points[a]);
    boxes[k].grow(s.points[b]);
    boxes[k] = boxes[k].expanded(2.0f * r);
    m_grid_box.grow(boxes[k]);
    radii.push_back(r);
  }
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  const glm::vec3 size = m_grid_box.size();
  const float volume = std::max(size.x * size.y * size.z, 1e-30f);
  m_cell = std::max(2.0f * radii[radii.size() / 2], std::cbrt(volume / float(kMaxGridCells)));
  for (;;) {
    std::size_t cells = 1;
    for (int a = 0; a < 3; ++a) {
      m_dims[a] = std::max(1, int(std::ceil(size[a] / m_cell)));
      cells *= std::size_t(m_dims[a]);
    }
    if (cells <= kMaxGridCells) break;
    m_cell *= 1.25f;
  }
  const std::size_t cells = std::size_t(m_dims[0]) * m_dims[1] * m_dims[2];
  auto cell_range = [&](const AABB& box, int lo[3], int hi[3]) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::clamp(int(std::floor((box.min[a] - m_grid_box.min[a]) / m_cell)), 0, m_dims[a] - 1);
      hi[a] = std::clamp(int(std::floor((box.max[a] - m_grid_box.min[a]) / m_cell)), 0, m_dims[a] - 1);
    }
  };
  m_cell_start.assign(cells + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<std::uint32_t> fill;
    if (pass == 1) {
      for (std::size_t c = 0; c < cells; ++c) m_cell_start[c + 1] += m_cell_start[c];
      m_cell_segments.resize(m_cell_start[cells]);
      fill.assign(m_cell_start.begin(), m_cell_start.end() - 1);
    }
    for (std::uint32_t k = 0; k < boxes.size(); ++k) {
      int lo[3], hi[3];
      cell_range(boxes[k], lo, hi);
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x) {
            const std::size_t c = (std::size_t(z) * m_dims[1] + y) * m_dims[0] + x;
            if (pass == 0)
              ++m_cell_start[c + 1];
            else
              m_cell_segments[fill[c]++] = k;
          }
    }
  }
}

Frame VesselCoordinates::blend(std::uint32_t b, std::uint32_t i, float t) const {
  const Frame& f0 = m_frames.branch[b][i];
  const Frame& f1 = m_frames.branch[b][i + 1];
  Frame f;
  f.tangent = normalised_or(f0.tangent + t * (f1.tangent - f0.tangent), f0.tangent);
  const glm::vec3 n = f0.normal + t * (f1.normal - f0.normal);
  f.normal = normalised_or(n - glm::dot(n, f.tangent) * f.tangent, any_normal(f.tangent));
  return f;
}

Frame VesselCoordinates::frame_at(std::uint32_t b, float s) const {
  const auto [i, t] = m_graph.arc_place(b, s);
  return blend(b, i, t);
}

VesselPoint VesselCoordinates::locate(const glm::vec3& p) const {
  VesselPoint out;
  const FlowSkeleton& s = m_graph.skeleton();
  if (s.segments.empty() || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return out;
  const std::uint32_t* first = nullptr;
  const std::uint32_t* last = nullptr;
  if (m_grid_box.contains(p)) {
    const int x = std::min(int((p.x - m_grid_box.min.x) / m_cell), m_dims[0] - 1);
    const int y = std::min(int((p.y - m_grid_box.min.y) / m_cell), m_dims[1] - 1);
    const int z = std::min(int((p.z - m_grid_box.min.z) / m_cell), m_dims[2] - 1);
    const std::size_t c = (std::size_t(z) * m_dims[1] + y) * m_dims[0] + x;
    first = m_cell_segments.data() + m_cell_start[c];
    last = m_cell_segments.data() + m_cell_start[c + 1];
  }
  std::uint32_t best = kNoIndex;
  float best_score = 0.0f;
  SegmentFoot best_foot;
  auto consider = [&](std::uint32_t k) {
    const auto [a, b] = s.segments[k];
    const SegmentFoot f = segment_foot(p, s.points[a], s.points[b], s.radii[a], s.radii[b]);
    const float score = f.distance - f.radius;
    if (best == kNoIndex || score < best_score) best = k, best_score = score, best_foot = f;
  };
  if (first != last) {
    for (const std::uint32_t* k = first; k != last; ++k) consider(*k);
  } else {
    for (std::uint32_t k = 0; k < s.segments.size(); ++k) consider(k);
  }

  const BranchGraph::SegmentPlace place = m_graph.place(best);
  const Branch& br = m_graph.branches()[place.branch];
  const bool forward = br.vertices[place.index] == s.segments[best][0];
  out.valid = true;
  out.segment = best;
  out.branch = place.branch;
  out.index = place.index;
  out.t = forward ? best_foot.t : 1.0f - best_foot.t;
  out.s = br.arc[place.index] + out.t * (br.arc[place.index + 1] - br.arc[place.index]);
  const glm::vec3 a = m_graph.vertex_point(place.branch, place.index);
  const glm::vec3 b = m_graph.vertex_point(place.branch, place.index + 1);
  out.axis = a + out.t * (b - a);
  out.frame = blend(place.branch, place.index, out.t);
  out.radius = best_foot.radius;
  out.distance = best_foot.distance;
  return out;
}

}  // namespace bs::anim
