#version 300 es
precision highp float;
uniform vec4 u_color;
in vec3 v_view_position;
in vec3 v_view_normal;
in float v_mottle;
out vec4 o_color;
void main() { o_color = u_color; }
