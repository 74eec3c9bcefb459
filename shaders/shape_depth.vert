#version 300 es
// Shape depth only (render/shape_pass.hpp, Mode::transparent_front_depth): the positions of
// shape.vert without its normals and per-vertex noise, so the depth pass costs a transform.
precision highp float;

uniform mat4 u_model_view;
uniform mat4 u_projection;

layout(location = 0) in vec3 a_position;  // object units

void main() { gl_Position = u_projection * (u_model_view * vec4(a_position, 1.0)); }
