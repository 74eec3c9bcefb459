#version 300 es
// Writes the stamp's clamped signed distance: 0.5 on the disc's edge, rising by 1/u_ramp
// per px inwards. Paint stamps are drawn with GL_MAX (union of the discs' distance
// fields), erase stamps with GL_MIN of the complement (difference), in stamp order: the
// mask then holds the clamped distance to the region's boundary, a smooth outline.
precision highp float;

uniform float u_ramp;
uniform float u_erase;  // 0 paint, 1 erase

in vec2 v_local;
flat in float v_radius;
out vec4 o_value;

void main() {
  float inside = clamp(0.5 + (v_radius - length(v_local)) / u_ramp, 0.0, 1.0);
  o_value = vec4(mix(inside, 1.0 - inside, u_erase));
}
