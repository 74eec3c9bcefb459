#include "model/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>

namespace bs {

glm::vec3 Camera::forward() const {
  return {std::cos(pitch) * std::sin(yaw), -std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0, 1, 0))); }

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

glm::mat4 Camera::view_matrix() const { return glm::lookAt(eye(), target, up()); }

glm::mat4 Camera::projection_matrix() const {
  const float near = std::max(0.05f, distance * 0.01f), far = distance * 20.0f + 500.0f;
  return glm::perspective(fov_y, aspect, near, far);
}

Ray Camera::ray_through(glm::vec2 p) const {
  const float th = std::tan(0.5f * fov_y);
  const float sx = (2.0f * p.x - 1.0f) * th * aspect;
  const float sy = (1.0f - 2.0f * p.y) * th;
  return Ray{eye(), glm::normalize(forward() + sx * right() + sy * up())};
}

float Camera::world_per_view_height(float depth) const { return 2.0f * depth * std::tan(0.5f * fov_y); }

glm::vec3 Camera::project(glm::vec3 w) const {
  const glm::vec3 d = w - eye();
  const float z = glm::dot(d, forward());
  const float th = std::tan(0.5f * fov_y);
  const float safe = std::abs(z) > 1e-6f ? z : 1e-6f;
  const float sx = glm::dot(d, right()) / (safe * th * aspect);
  const float sy = glm::dot(d, up()) / (safe * th);
  return {0.5f * (sx + 1.0f), 0.5f * (1.0f - sy), z};
}

void Camera::orbit(glm::vec2 delta) {
  // A drag across the whole view turns half a revolution: precise enough for small
  // corrections, fast enough to look behind a shape in one gesture.
  yaw += delta.x * 3.14159265f;
  pitch = std::clamp(pitch + delta.y * 3.14159265f, -kMaxPitch, kMaxPitch);
}

void Camera::zoom(float factor) {
  if (!(factor > 0.0f) || !std::isfinite(factor)) return;
  const float wanted = distance / factor;
  // Past the nearest orbit distance the camera flies: the target moves forward by what
  // the distance could not lose, so a pinch carries on into an endless fibre field.
  if (wanted < kMinDistance) target += forward() * (kMinDistance - wanted);
  distance = std::clamp(wanted, kMinDistance, kMaxDistance);
}

void Camera::pan(glm::vec2 delta) {
  // Content follows the fingers: the target moves opposite to the drag.
  const float w = world_per_view_height(distance) * aspect;  // world units per view width
  target -= right() * (delta.x * w) - up() * (delta.y * w);
}

void Camera::reset() {
  const float a = aspect;
  *this = Camera{};
  aspect = a;
}

bool Camera::preset(const char* name) {
  if (std::strcmp(name, "front") == 0) {
    yaw = 0, pitch = 0;
  } else if (std::strcmp(name, "top") == 0) {
    yaw = 0, pitch = kMaxPitch;
  } else if (std::strcmp(name, "side") == 0) {
    yaw = -1.5707963f, pitch = 0;
  } else {
    return false;
  }
  return true;
}

}  // namespace bs
