#version 300 es
// Rounded UI rectangles, one instance each; the quad is grown by a pixel for the
// antialiased edge. Corner from gl_VertexID (triangle strip of 4).
#include "include/pixel_space.glsl"

uniform vec2 u_view;

layout(location = 0) in vec4 a_rect;         // min.xy, max.xy in px
layout(location = 1) in vec2 a_shape;        // corner radius, border width (px)
layout(location = 2) in vec4 a_fill;         // normalised RGBA8
layout(location = 3) in vec4 a_border;

out vec2 v_local;   // px from the rect centre
flat out vec2 v_half;
flat out vec2 v_shape;
flat out vec4 v_fill;
flat out vec4 v_border;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  vec2 lo = a_rect.xy - 1.0;
  vec2 hi = a_rect.zw + 1.0;
  vec2 px = mix(lo, hi, corner);
  v_half = 0.5 * (a_rect.zw - a_rect.xy);
  v_local = px - 0.5 * (a_rect.xy + a_rect.zw);
  v_shape = a_shape;
  v_fill = a_fill;
  v_border = a_border;
  gl_Position = bs_pixel_to_clip(px, u_view);
}
