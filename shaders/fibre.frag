#version 300 es
// Fibre ribbons (render/fibre_pass.hpp, paper 6.2): the stroke's colour in the middle,
// blended smoothly into the outline toward the edges (a cylinder seen side on: the
// silhouette darkens), antialiased over the half-pixel margin the vertex shader added;
// round caps at the ends.
precision highp float;

uniform float u_core;  // |s| below which the ribbon is the pure inner colour

in vec3 v_inner;
in vec3 v_outline;
in float v_alpha;
in float v_s;
in float v_e;
in float v_half_px;
out vec4 o_color;

void main() {
  // On the ribbon v_e = 0 and this is |s|; on a cap, the distance to the end point:
  // a round end with the same cylinder profile.
  float a = length(vec2(v_s, v_e));
  float cover = clamp((1.0 - a) * v_half_px + 0.5, 0.0, 1.0);
  float rim = smoothstep(u_core, 1.0, min(a, 1.0));
  o_color = vec4(mix(v_inner, v_outline, rim), v_alpha * cover);
}
