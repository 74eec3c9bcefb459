#version 300 es
// Signed distance to a rounded box; the border is drawn inside the rect.
precision highp float;

in vec2 v_local;
flat in vec2 v_half;
flat in vec2 v_shape;
flat in vec4 v_fill;
flat in vec4 v_border;
out vec4 o_color;

void main() {
  float r = min(v_shape.x, min(v_half.x, v_half.y));
  vec2 q = abs(v_local) - v_half + r;
  float sd = length(max(q, 0.0)) + min(max(q.x, q.y), 0.0) - r;  // < 0 inside
  float coverage = clamp(0.5 - sd, 0.0, 1.0);
  float in_border = clamp(sd + v_shape.y + 0.5, 0.0, 1.0);
  vec4 c = mix(v_fill, v_border, v_shape.y > 0.0 ? in_border : 0.0);
  o_color = vec4(c.rgb, c.a * coverage);
}
