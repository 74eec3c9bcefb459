#pragma once
// The 3D view: an orbit camera around a target point. Fingers (and traces, through the
// camera.* actions) orbit, zoom and pan it; painted regions are placed in 3D through it.
// Scene unit: one micrometre (a red blood cell is about 7.5 units across); glTF export
// converts to metres.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "mesh/ray_cast.hpp"

namespace bs {

struct Camera {
  glm::vec3 target{0.0f};
  float distance = 80.0f;       // from target along the view direction
  float yaw = 0.0f;             // radians, about +Y; 0 looks down -Z
  float pitch = 0.0f;           // radians, clamped to (-pi/2, pi/2)
  float fov_y = 0.7f;           // radians, vertical
  float aspect = 1.6f;          // width / height of the view

  static constexpr float kMinDistance = 2.0f, kMaxDistance = 2000.0f;
  static constexpr float kMaxPitch = 1.55f;

  glm::vec3 forward() const;  // unit, from eye toward target
  glm::vec3 right() const;    // unit, screen +x
  glm::vec3 up() const;       // unit, screen -y (view y grows downward)
  glm::vec3 eye() const { return target - forward() * distance; }
  glm::mat4 view_matrix() const;
  glm::mat4 projection_matrix() const;  // near/far from the distance

  // A ray from the eye through a point of the view, normalised [0,1]^2 with origin top
  // left; its direction is unit length.
  Ray ray_through(glm::vec2 view_pos) const;
  // World units per view-height unit at a given depth along forward() from the eye.
  float world_per_view_height(float depth) const;
  // Projects a world point to normalised view coordinates (and its depth along forward()).
  glm::vec3 project(glm::vec3 world) const;

  // Navigation, as the camera.* actions give it: deltas in view widths (a drag across
  // the whole view = 1 on either axis, see input/view_units.hpp).
  void orbit(glm::vec2 delta);
  void zoom(float factor);   // > 1 moves closer; past kMinDistance the target moves forward (flying)
  void pan(glm::vec2 delta);
  void reset();
  // "front" looks down -Z, "top" down -Y, "side" down -X; false for an unknown name.
  bool preset(const char* name);
};

}  // namespace bs
