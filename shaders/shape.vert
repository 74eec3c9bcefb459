#version 300 es
// Implicit shapes (render/shape_pass.hpp): world-space TriMesh vertices through the
// shape's model matrix and the camera. The paper-like mottling is object-space value
// noise evaluated per vertex and interpolated: it sticks to the surface when the camera
// or the shape moves, and costs a vertex-rate evaluation instead of a fragment-rate one
// (meshes have edges well under the mottling's cell size, so nothing is lost).
precision highp float;
precision highp int;

#include "include/noise.glsl"

uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform mat3 u_normal_matrix;  // inverse transpose of mat3(u_model_view)
uniform float u_noise_frequency;  // lattice cells per object unit
uniform uint u_seed;

layout(location = 0) in vec3 a_position;  // object units
layout(location = 1) in vec3 a_normal;    // unit, outward

out vec3 v_view_position;
out vec3 v_view_normal;
out float v_mottle;  // in [0, 1)

void main() {
  vec4 p = u_model_view * vec4(a_position, 1.0);
  v_view_position = p.xyz;
  v_view_normal = u_normal_matrix * a_normal;
  vec3 q = a_position * u_noise_frequency;
  v_mottle = 0.65 * value_noise3(q, u_seed) + 0.35 * value_noise3(q * 2.7 + 11.0, u_seed ^ 0x5bu);
  gl_Position = u_projection * p;
}
