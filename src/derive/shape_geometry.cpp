#include "derive/shape_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

namespace bs {

namespace {

bool same_vec(const glm::vec3& a, const glm::vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

// 10th percentile of the paint stamps' radii (0 when there is none).
float thin_radius(const BrushRegion& region) {
  std::vector<float> r;
  r.reserve(region.stamps().size());
  for (const BrushStamp& s : region.stamps())
    if (!s.erase) r.push_back(s.radius);
  if (r.empty()) return 0.0f;
  const std::size_t k = r.size() / 10;
  std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(k), r.end());
  return r[k];
}

float median_radius(const BrushRegion& region) {
  std::vector<float> r;
  for (const BrushStamp& s : region.stamps())
    if (!s.erase) r.push_back(s.radius);
  if (r.empty()) return 0.0f;
  const std::size_t k = r.size() / 2;
  std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(k), r.end());
  return r[k];
}

// The stamps (in painting order) that can cover points within `reach` of p: one pass over
// the region per skeleton vertex, then every query near it scans only these.
using StampList = std::vector<BrushStamp>;
void stamps_near(const BrushRegion& region, glm::vec2 p, float reach, StampList& out) {
  out.clear();
  for (const BrushStamp& s : region.stamps()) {
    const glm::vec2 d = s.center - p;
    const float m = reach + s.radius;
    if (d.x * d.x + d.y * d.y <= m * m) out.push_back(s);
  }
}

// Last stamp covering q decides (brush_region.hpp); none: outside.
bool inside_region(const StampList& st, glm::vec2 q) {
  for (std::size_t i = st.size(); i-- > 0;) {
    const glm::vec2 d = q - st[i].center;
    if (d.x * d.x + d.y * d.y <= st[i].radius * st[i].radius) return !st[i].erase;
  }
  return false;
}

// Distance from p along unit dir to the region's boundary, searched up to `reach`
// (nullopt when still inside there). p must be inside.
std::optional<float> boundary_distance(const StampList& region, glm::vec2 p, glm::vec2 dir, float reach) {
  float lo = 0.0f, hi = -1.0f;
  for (int k = 1; k <= 12; ++k) {
    const float s = reach * float(k) / 12.0f;
    if (!inside_region(region, p + dir * s)) {
      hi = s;
      break;
    }
    lo = s;
  }
  if (hi < 0.0f) return std::nullopt;
  for (int it = 0; it < 24; ++it) {
    const float m = 0.5f * (lo + hi);
    (inside_region(region, p + dir * m) ? lo : hi) = m;
  }
  return 0.5f * (lo + hi);
}

// See the header: centres interior branch vertices between the boundary crossings
// perpendicular to their branch.
void centre_branch_vertices(Skeleton2D& sk, const BrushRegion& region) {
  const std::size_t n = sk.points.size();
  std::vector<int> degree(n, 0);
  std::vector<std::array<std::uint32_t, 2>> nb(n, {0, 0});
  for (const auto& s : sk.segments) {
    if (s[0] >= n || s[1] >= n || s[0] == s[1]) continue;
    if (degree[s[0]] < 2) nb[s[0]][std::size_t(degree[s[0]])] = s[1];
    if (degree[s[1]] < 2) nb[s[1]][std::size_t(degree[s[1]])] = s[0];
    ++degree[s[0]];
    ++degree[s[1]];
  }
  const std::vector<glm::vec2> before = sk.points;  // directions from unmoved neighbours
  StampList local;
  for (std::size_t i = 0; i < n; ++i) {
    if (degree[i] != 2) continue;
    const glm::vec2 t = before[nb[i][1]] - before[nb[i][0]];
    const float len = glm::length(t);
    const float r = sk.radii[i];
    if (!(len > 0.0f) || !(r > 0.0f) || !std::isfinite(r)) continue;
    stamps_near(region, before[i], 2.0f * r, local);
    if (!inside_region(local, before[i])) continue;
    const glm::vec2 nrm(-t.y / len, t.x / len);
    const auto a = boundary_distance(local, before[i], nrm, 2.0f * r);
    const auto b = boundary_distance(local, before[i], -nrm, 2.0f * r);
    if (!a || !b) continue;
    const float width = 0.5f * (*a + *b);
    // Not a band cross-section (near a junction, in a cap, across a neighbouring stroke):
    // leave the vertex as the skeleton made it.
    if (std::abs(width - r) > kCentreMaxRadiusChange * r) continue;
    sk.points[i] = before[i] + nrm * (0.5f * (*a - *b));
    sk.radii[i] = width;
  }
}

}  // namespace

bool same_part(const ShapePart& a, const ShapePart& b) {
  if (!same_vec(a.frame.origin, b.frame.origin) || !same_vec(a.frame.x_axis, b.frame.x_axis) ||
      !same_vec(a.frame.y_axis, b.frame.y_axis) || a.view_height != b.view_height)
    return false;
  const auto& sa = a.region.stamps();
  const auto& sb = b.region.stamps();
  if (sa.size() != sb.size()) return false;
  for (std::size_t i = 0; i < sa.size(); ++i)
    if (sa[i].center.x != sb[i].center.x || sa[i].center.y != sb[i].center.y ||
        sa[i].radius != sb[i].radius || sa[i].erase != sb[i].erase)
      return false;
  return true;
}

float reference_radius(const Field& field) {
  std::vector<std::pair<double, double>> rw;  // (radius, weight)
  double total = 0.0;
  for (const Primitive& p : field.primitives()) {
    // Weak primitives (the free-end cap points, weight < 1) are no features of their own.
    if (p.weight < 1.0) continue;
    const double w = p.kind == Primitive::Kind::segment ? p.length : 2.0 * p.ra;
    rw.emplace_back(p.min_radius(), w);
    total += w;
  }
  if (rw.empty()) return 0.0f;
  std::sort(rw.begin(), rw.end());
  double r_ref = rw.front().first, acc = 0.0;
  for (const auto& [r, w] : rw) {
    acc += w;
    r_ref = r;
    if (acc >= 0.1 * total) break;
  }
  return float(r_ref);
}

float pixel_cell_size(float radius, float pixel_size, float silhouette_px) {
  if (!(radius > 0.0f) || !(pixel_size > 0.0f) || !(silhouette_px > 0.0f) || !std::isfinite(radius * pixel_size))
    return 0.0f;
  return std::sqrt(silhouette_px / kFacetDepth * radius * pixel_size);
}

float shape_cell_size(const Field& field, float pixel_size, const LatticeRule& rule) {
  if (!field.has_positive()) return 0.0f;
  const float r_ref = reference_radius(field);
  if (!(r_ref > 0.0f)) return 0.0f;
  const float cpr = rule.cells_per_radius > 0.0f && std::isfinite(rule.cells_per_radius) ? rule.cells_per_radius
                                                                                           : kCellsPerRadius;
  const float along = rule.max_cells_along > 0.0f && std::isfinite(rule.max_cells_along) ? rule.max_cells_along : 256.0f;
  float h = r_ref / cpr;
  const float h_px = pixel_cell_size(r_ref, pixel_size, rule.silhouette_px);
  if (h_px > 0.0f) h = std::min(h, h_px);
  const glm::vec3 ext = field.bounds().size();
  const float longest = std::max({ext.x, ext.y, ext.z});
  return std::max(h, longest / along);
}

float painting_pixel_size(const Shape& shape) {
  float px = 0.0f;
  for (const ShapePart& part : shape.parts) {
    float view_height = part.view_height;
    if (!(view_height > 0.0f) || !std::isfinite(view_height)) {
      float r = 0.0f;
      for (const BrushStamp& s : part.region.stamps())
        if (!s.erase && std::isfinite(s.radius)) r = std::max(r, s.radius);
      view_height = r / kBrushRadiusViewHeights;
    }
    if (!(view_height > 0.0f) || !std::isfinite(view_height)) continue;
    const float p = view_height / kReferenceViewHeightPx;
    px = px > 0.0f ? std::min(px, p) : p;
  }
  return px;
}

RegionToSkeletonSettings skeleton_settings_for(const BrushRegion& region, const JobControl& control) {
  RegionToSkeletonSettings s;
  s.control = control;
  s.raster.target_cells_across = kTargetCellsAcross;
  // region_raster applies cell <= median / min_cells_per_radius; ask for the thin end.
  const float thin = thin_radius(region), med = median_radius(region);
  s.raster.min_cells_per_radius = kCellsPerThinRadius;
  if (thin > 0.0f && med > thin && std::isfinite(med / thin))
    s.raster.min_cells_per_radius = kCellsPerThinRadius * (med / thin);
  return s;
}

namespace {

// The skeletons of the parts that cannot reuse `previous`'s, on parallel_for: each part is
// independent (region_to_skeleton keeps its buffers per thread) and lands at its own index,
// so the result does not depend on the thread timing. false when cancelled.
bool skeletonise_parts(const Shape& shape, const JobControl& control, const ShapeField* previous, JobPool* pool,
                       std::vector<std::optional<Skeleton2D>>& out) {
  out.assign(shape.parts.size(), std::nullopt);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < shape.parts.size(); ++i)
    if (!(previous && i < previous->parts.size() && same_part(previous->parts[i].source, shape.parts[i])))
      todo.push_back(i);
  // Only the calling thread (lane 0) reports progress, so the callback never runs concurrently.
  JobControl quiet = control;
  quiet.progress = {};
  std::vector<char> failed(todo.size(), 0);
  const bool complete = parallel_for(pool, todo.size(), control, [&](std::size_t k, unsigned lane) {
    const ShapePart& part = shape.parts[todo[k]];
    auto skel = region_to_skeleton(part.region, skeleton_settings_for(part.region, lane == 0 ? control : quiet));
    if (!skel) {
      failed[k] = 1;
      return;
    }
    centre_branch_vertices(*skel, part.region);
    out[todo[k]] = std::move(*skel);
  });
  return complete && std::find(failed.begin(), failed.end(), 1) == failed.end();
}

}  // namespace

std::optional<ShapeField> build_shape_field(const Shape& shape, const JobControl& control,
                                            const ShapeField* previous, JobPool* pool) {
  ShapeField out;
  out.parts.reserve(shape.parts.size());
  std::vector<glm::vec3> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  std::vector<std::optional<Skeleton2D>> skeletons;
  if (!skeletonise_parts(shape, control, previous, pool, skeletons)) return std::nullopt;
  for (std::size_t i = 0; i < shape.parts.size(); ++i) {
    if (control.cancelled()) return std::nullopt;
    const ShapePart& part = shape.parts[i];
    PartGeometry g;
    g.source = part;
    if (skeletons[i]) {
      g.skeleton = std::move(*skeletons[i]);
    } else {
      g.skeleton = previous->parts[i].skeleton;
    }
    const Skeleton2D& sk = g.skeleton;
    g.points.resize(sk.points.size());
    for (std::size_t p = 0; p < sk.points.size(); ++p) g.points[p] = part.frame.to_world(sk.points[p]);
    segments.clear();
    for (const auto& s : sk.segments) segments.emplace_back(s[0], s[1]);
    g.first_primitive = std::uint32_t(out.field.primitives().size());
    if (!sk.empty()) {
      // Free-end caps (see the header): an extension segment and a weak point primitive.
      std::vector<glm::vec3> pts = g.points, cap_points;
      std::vector<float> radii = sk.radii, cap_radii;
      std::vector<int> degree(sk.points.size(), 0);
      std::vector<std::uint32_t> other(sk.points.size(), 0);
      for (const auto& s : sk.segments) {
        if (s[0] >= sk.points.size() || s[1] >= sk.points.size() || s[0] == s[1]) continue;
        ++degree[s[0]];
        ++degree[s[1]];
        other[s[0]] = s[1];
        other[s[1]] = s[0];
      }
      for (std::size_t p = 0; p < sk.points.size(); ++p) {
        if (degree[p] != 1) continue;
        const glm::vec2 d = sk.points[p] - sk.points[other[p]];
        const float len = glm::length(d), r = sk.radii[p];
        if (!(len > 0.0f) || !std::isfinite(len) || !(r > 0.0f)) continue;
        const glm::vec2 dir = d / len;
        pts.push_back(part.frame.to_world(sk.points[p] + dir * (kCapExtension * r)));
        radii.push_back(r);
        segments.emplace_back(std::uint32_t(p), std::uint32_t(pts.size() - 1));
        cap_points.push_back(part.frame.to_world(sk.points[p] + dir * (kCapPointOffset * r)));
        cap_radii.push_back(kCapPointRadius * r);
      }
      out.field.add_skeleton(pts, radii, segments);
      if (!cap_points.empty()) out.field.add_skeleton(cap_points, cap_radii, {}, kCapPointWeight);
    }
    g.primitive_count = std::uint32_t(out.field.primitives().size()) - g.first_primitive;
    for (std::uint32_t k = 0; k < g.primitive_count; ++k)
      g.bounds.grow(out.field.primitives()[g.first_primitive + k].box);
    out.parts.push_back(std::move(g));
  }
  return out;
}

}  // namespace bs
