#version 300 es
// Ink ribbons (sketch/stroke_ribbon.hpp): vertices in px, `across` in [-1,1] over the
// ribbon extent half_width + u_aa_margin.
#include "include/pixel_space.glsl"

uniform vec2 u_view;  // viewport in px

layout(location = 0) in vec2 a_pos;
layout(location = 1) in float a_across;
layout(location = 2) in float a_half_width;
layout(location = 3) in vec4 a_color;  // normalised RGBA8

out float v_across;
out float v_half_width;
out vec4 v_color;

void main() {
  v_across = a_across;
  v_half_width = a_half_width;
  v_color = a_color;
  gl_Position = bs_pixel_to_clip(a_pos, u_view);
}
