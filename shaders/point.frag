#version 300 es
// Points as discs (render/point_pass.hpp): the point's colour, its coverage ramping from 1
// to 0 over the pixel across the rim.
precision highp float;

in vec4 v_color;
in vec2 v_px;
in float v_radius_px;
out vec4 o_color;

void main() {
  float cover = clamp(v_radius_px - length(v_px) + 0.5, 0.0, 1.0);
  if (cover <= 0.0) discard;
  o_color = vec4(v_color.rgb, v_color.a * cover);
}
