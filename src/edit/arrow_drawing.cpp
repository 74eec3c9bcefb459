#include "edit/arrow_drawing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "input/view_units.hpp"
#include "model/camera.hpp"

namespace bs {

namespace {

constexpr glm::vec4 kArrowColor{0.45f, 0.05f, 0.04f, 0.95f};
constexpr glm::vec4 kSelectedColor{0.95f, 0.45f, 0.05f, 1.0f};
constexpr std::size_t kMaxPathPoints = 96;

}  // namespace

ToolOverlay::Guide arrow_guide(const Trajectory& t, float width, bool selected) {
  ToolOverlay::Guide g;
  g.id = kArrowGuideIdBase + t.id;
  g.revision = t.revision * 2 + (selected ? 1 : 0) + (std::uint64_t(std::bit_cast<std::uint32_t>(width)) << 40);
  synth::Stroke3D path;
  path.color = selected ? kSelectedColor : kArrowColor;
  path.width = width;
  const std::size_t n = t.samples.size();
  const std::size_t step = std::max<std::size_t>(1, (n + kMaxPathPoints - 1) / kMaxPathPoints);
  for (std::size_t i = 0; i < n; i += step) path.points.push_back(t.origin + t.samples[i].d);
  if (n && (n - 1) % step) path.points.push_back(t.origin + t.samples.back().d);
  if (path.points.size() < 2) return g;
  // The head: two barbs back from the tip at 28 degrees, 6 ribbon widths long, in the plane
  // of the last segment and the path's own bend (or any perpendicular when it is straight).
  const glm::vec3 tip = path.points.back();
  glm::vec3 back = path.points[path.points.size() - 2] - tip;
  for (std::size_t k = path.points.size() - 1; k-- > 0 && glm::length(back) < 2.0f * width;)
    back = path.points[k] - tip;
  const float len = glm::length(back);
  g.strokes.push_back(path);
  if (!(len > 0.0f)) return g;
  back /= len;
  glm::vec3 side = glm::cross(back, glm::vec3(0, 0, 1));
  if (glm::length(side) < 1e-3f) side = glm::cross(back, glm::vec3(0, 1, 0));
  side = glm::normalize(side);
  const float barb = 5.0f * width;
  const float c = std::cos(0.49f), s = std::sin(0.49f);
  for (float sign : {1.0f, -1.0f}) {
    synth::Stroke3D b;
    b.color = path.color;
    b.width = width;
    b.points = {tip, tip + barb * (c * back + sign * s * side)};
    g.strokes.push_back(b);
  }
  return g;
}

float arrow_width(const Trajectory& t, const Camera& cam) {
  const float depth = glm::dot(t.origin - cam.eye(), cam.forward());
  return kArrowWidth * cam.world_per_view_height(std::max(depth, Camera::kMinDistance));
}

float arrow_view_distance(const Trajectory& t, const Camera& cam, glm::vec2 p) {
  auto to_view = [&](const glm::vec3& w, glm::vec2& out) {
    const glm::vec3 v = cam.project(w);
    if (!(v.z > 0.0f)) return false;
    out = {v.x, v.y};
    return true;
  };
  float best = std::numeric_limits<float>::infinity();
  glm::vec2 prev;
  bool have_prev = false;
  for (const TrajectorySample& s : t.samples) {
    glm::vec2 q;
    if (!to_view(t.origin + s.d, q)) {
      have_prev = false;
      continue;
    }
    if (have_prev) {
      const glm::vec2 a = to_view_widths(prev - p, cam.aspect), b = to_view_widths(q - p, cam.aspect);
      const glm::vec2 ab = b - a;
      const float l2 = glm::dot(ab, ab);
      const float u = l2 > 0.0f ? std::clamp(-glm::dot(a, ab) / l2, 0.0f, 1.0f) : 0.0f;
      best = std::min(best, glm::length(a + u * ab));
    } else {
      best = std::min(best, glm::length(to_view_widths(q - p, cam.aspect)));
    }
    prev = q;
    have_prev = true;
  }
  return best;
}

}  // namespace bs
