#version 300 es
// A px rectangle (the region's bounds) from gl_VertexID, triangle strip of 4.
#include "include/pixel_space.glsl"

uniform vec2 u_view;
uniform vec4 u_rect;  // min.xy, max.xy in px (origin top left)

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  gl_Position = bs_pixel_to_clip(mix(u_rect.xy, u_rect.zw, corner), u_view);
}
