#include "scene/shape_geometry.hpp"

#include <algorithm>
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

}  // namespace

bool same_part(const ShapePart& a, const ShapePart& b) {
  if (!same_vec(a.frame.origin, b.frame.origin) || !same_vec(a.frame.x_axis, b.frame.x_axis) ||
      !same_vec(a.frame.y_axis, b.frame.y_axis))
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

std::optional<ShapeField> build_shape_field(const Shape& shape, const JobControl& control,
                                            const ShapeField* previous) {
  ShapeField out;
  out.parts.reserve(shape.parts.size());
  std::vector<glm::vec3> points;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> segments;
  for (std::size_t i = 0; i < shape.parts.size(); ++i) {
    if (control.cancelled()) return std::nullopt;
    const ShapePart& part = shape.parts[i];
    PartGeometry g;
    g.source = part;
    if (previous && i < previous->parts.size() && same_part(previous->parts[i].source, part)) {
      g.skeleton = previous->parts[i].skeleton;
    } else {
      auto skel = region_to_skeleton(part.region, skeleton_settings_for(part.region, control));
      if (!skel) return std::nullopt;
      g.skeleton = std::move(*skel);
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
