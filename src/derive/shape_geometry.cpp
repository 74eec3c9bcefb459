#include "derive/shape_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "derive/hole_field.hpp"
#include "derive/part_skeleton.hpp"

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
    fit_part_skeleton(*skel, part.region);
    out[todo[k]] = std::move(*skel);
  });
  return complete && std::find(failed.begin(), failed.end(), 1) == failed.end();
}

}  // namespace

std::optional<ShapeField> build_shape_field(const Shape& shape, const JobControl& control,
                                            const ShapeField* previous, JobPool* pool) {
  ShapeField out;
  out.parts.reserve(shape.parts.size());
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
    // Free ends get caps (implicit/primitive.hpp), so each reaches its painted tip; holes
    // are dug out after (hole_field.hpp).
    if (!sk.empty()) out.field.add_skeleton(g.points, sk.radii, segments, 1.0f, true);
    for (const Skeleton2D& hole : sk.holes) add_hole_primitives(out.field, hole, part);
    g.primitive_count = std::uint32_t(out.field.primitives().size()) - g.first_primitive;
    for (std::uint32_t k = 0; k < g.primitive_count; ++k)
      g.bounds.grow(out.field.primitives()[g.first_primitive + k].box);
    out.parts.push_back(std::move(g));
  }
  return out;
}

}  // namespace bs
