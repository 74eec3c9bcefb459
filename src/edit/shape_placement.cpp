#include "edit/shape_placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh/ray_cast.hpp"

namespace bs {

namespace {

float median(std::vector<float> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  if (n == 0) return 0.0f;
  return n % 2 == 1 ? v[n / 2] : 0.5f * (v[n / 2 - 1] + v[n / 2]);
}

// The radius of the shape's skeleton nearest to p: over its positive segment and point
// primitives (caps correct segment ends and have no skeleton of their own), the one whose
// surface (distance to its axis minus its radius there) is nearest to p, and its radius at
// the closest point; 0 when none reaches p.
float local_radius(const Field& f, const glm::vec3& p) {
  const glm::dvec3 q(p);
  double best = std::numeric_limits<double>::infinity(), radius = 0.0;
  for (const Primitive& s : f.primitives()) {
    if (s.weight <= 0.0 || s.kind == Primitive::Kind::cap || !s.box.contains(p)) continue;
    double t = 0.0;
    if (s.kind == Primitive::Kind::segment) t = std::clamp(glm::dot(q - s.a, s.u), 0.0, s.length);
    const double r = s.ra + s.slope * t;
    const double gap = std::abs(glm::length(q - (s.a + t * s.u)) - r);
    if (gap < best) {
      best = gap;
      radius = r;
    }
  }
  return float(radius);
}

}  // namespace

Placement place_region(const BrushRegion& view_region, float aspect, const Camera& cam_in,
                       std::span<const PlacementTarget> shapes, const PlacementSettings& settings) {
  Camera cam = cam_in;
  if (std::isfinite(aspect) && aspect > 0.0f) cam.aspect = aspect;
  const float a = cam.aspect;
  auto view_pos = [a](glm::vec2 uv) { return glm::vec2(uv.x / a, uv.y); };

  const glm::vec3 eye = cam.eye(), fwd = cam.forward();
  Placement out;

  // 1. Samples: paint stamps, evenly by index.
  std::vector<std::size_t> paint;
  const auto& stamps = view_region.stamps();
  for (std::size_t i = 0; i < stamps.size(); ++i)
    if (!stamps[i].erase) paint.push_back(i);
  const std::size_t m = std::min(paint.size(), std::max<std::size_t>(1, settings.max_samples));
  out.samples = paint.empty() ? 0 : m;

  // 2. Nearest hit per sample.
  struct Tally {
    std::size_t count = 0;
    std::vector<float> depths;  // of the surface seen (ties between shapes)
    std::vector<float> middles;  // halfway between where the ray enters and leaves the shape
  };
  std::vector<Tally> tally(shapes.size());
  for (std::size_t k = 0; k < out.samples; ++k) {
    const std::size_t idx = paint[k * paint.size() / m];
    const Ray ray = cam.ray_through(view_pos(stamps[idx].center));
    float best_t = std::numeric_limits<float>::infinity();
    std::size_t best = shapes.size();
    glm::vec3 best_point{0.0f};
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const Field* f = shapes[s].field;
      if (!f || !f->has_positive()) continue;
      const auto hit = ray_cast(*f, ray);
      // Equal distances (coincident surfaces) go to the smaller id, whatever the order.
      if (hit && std::isfinite(hit->t) &&
          (hit->t < best_t || (hit->t == best_t && best < shapes.size() && shapes[s].shape_id < shapes[best].shape_id))) {
        best_t = hit->t;
        best = s;
        best_point = hit->point;
      }
    }
    if (best < shapes.size()) {
      tally[best].count++;
      tally[best].depths.push_back(glm::dot(best_point - eye, fwd));
      // The middle of the shape under the ray: halfway to where the ray leaves it again
      // (cast from just inside the entry: the first change of state from inside is the
      // exit, mesh/ray_cast.hpp), but no deeper than the local skeleton's radius past the
      // entry - a tube seen end on is "under" the brush at its near end, not halfway
      // along its length.
      const Field& f = *shapes[best].field;
      const float len = std::max(glm::length(ray.direction), 1e-12f);
      const float nudge = 0.01f * f.min_radius() / len;
      float inside = 0.0f;  // along the ray, entry to middle, world units
      if (const auto out_hit = ray_cast(f, Ray{best_point + ray.direction * nudge, ray.direction});
          out_hit && std::isfinite(out_hit->t))
        inside = 0.5f * glm::length(out_hit->point - best_point);
      if (const float r = local_radius(f, best_point); r > 0.0f) inside = std::min(inside, r);
      tally[best].middles.push_back(glm::dot(best_point + ray.direction * (inside / len) - eye, fwd));
    }
  }

  // 3. The winner.
  std::size_t win = shapes.size();
  float win_depth = 0.0f;
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    if (tally[s].count == 0) continue;
    const float d = median(tally[s].depths);
    const bool better = win == shapes.size() || tally[s].count > tally[win].count ||
                        (tally[s].count == tally[win].count &&
                         (d < win_depth || (d == win_depth && shapes[s].shape_id < shapes[win].shape_id)));
    if (better) {
      win = s;
      win_depth = d;
    }
  }
  float depth = cam.distance;
  if (win < shapes.size() && out.samples > 0 &&
      float(tally[win].count) >= settings.min_hit_fraction * float(out.samples) && win_depth > 0.0f) {
    out.extend_shape_id = shapes[win].shape_id;
    out.hits = tally[win].count;
    depth = median(tally[win].middles);
  }
  out.depth = depth;

  // 4. Plane and stamps.
  PlaneFrame& frame = out.part.frame;
  frame.origin = eye + fwd * depth;
  frame.x_axis = cam.right();
  frame.y_axis = -cam.up();
  const float scale = cam.world_per_view_height(depth);
  out.part.view_height = scale;  // how finely the shape is meshed (model/shape.hpp)
  for (const BrushStamp& s : stamps) {
    const Ray ray = cam.ray_through(view_pos(s.center));
    const float denom = glm::dot(ray.direction, fwd);
    // Rays through the view always point forward (denom >= cos of the half diagonal
    // field of view); anything else is a degenerate camera, and the stamp is dropped.
    if (!(denom > 1e-6f)) continue;
    const glm::vec3 p = ray.origin + ray.direction * (depth / denom);
    const glm::vec3 d = p - frame.origin;
    out.part.region.add_stamp({{glm::dot(d, frame.x_axis), glm::dot(d, frame.y_axis)}, s.radius * scale, s.erase});
  }
  return out;
}

}  // namespace bs
