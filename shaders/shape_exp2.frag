#version 300 es
precision highp float;
uniform vec4 u_color;
in vec3 v_view_position;
in vec3 v_view_normal;
in float v_mottle;
out vec4 o_color;
const vec3 kKey = vec3(-0.497, 0.696, 0.518);
void main() {
  vec3 n = normalize(v_view_normal);
  float key = clamp(dot(n, kKey), 0.0, 1.0);
  o_color = vec4(u_color.rgb * (0.3 + 0.7 * key), u_color.a);
}
