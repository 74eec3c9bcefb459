#version 300 es
// One brush stamp of the region being painted (render/region_preview.hpp), as an
// instanced quad in px covering the disc and its distance ramp.
#include "include/pixel_space.glsl"

uniform vec2 u_view;   // mask size in px
uniform float u_ramp;  // px over which the stored distance goes from 0 to 1

layout(location = 0) in vec3 a_stamp;  // centre px (origin top left), radius px

out vec2 v_local;  // px from the centre
flat out float v_radius;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  float extent = a_stamp.z + 0.5 * u_ramp + 1.0;
  v_local = corner * extent;
  v_radius = a_stamp.z;
  gl_Position = bs_pixel_to_clip(a_stamp.xy + v_local, u_view);
}
