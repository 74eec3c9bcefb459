#version 300 es
// The region being painted, from its distance mask: a translucent wash of the category
// colour, slightly uneven like a watercolour wash (low-frequency value noise in view
// units), with a thin darker pigment edge along the boundary, antialiased.
precision highp float;
precision highp int;

#include "include/noise.glsl"

uniform sampler2D u_mask;  // R: clamped distance (render/region_stamp.frag)
uniform float u_ramp;
uniform vec4 u_wash;       // display-encoded RGB, opacity
uniform vec4 u_edge;       // display-encoded RGB, opacity
uniform float u_edge_px;
uniform float u_view_height;

out vec4 o_color;

void main() {
  float m = texelFetch(u_mask, ivec2(gl_FragCoord.xy), 0).r;
  float sd = (m - 0.5) * u_ramp;  // px inside the boundary (< 0 outside)
  float cover = clamp(sd + 0.5, 0.0, 1.0);
  if (cover <= 0.0) discard;
  float edge = 1.0 - clamp(sd - u_edge_px + 0.5, 0.0, 1.0);
  vec2 p = gl_FragCoord.xy / u_view_height;
  float wash = u_wash.a * (0.85 + 0.3 * value_noise(p * 18.0, 0x6du));
  vec3 col = mix(u_wash.rgb, u_edge.rgb, edge);
  float alpha = mix(wash, u_edge.a, edge) * cover;
  o_color = vec4(col, alpha);
}
