#version 300 es
// Antialiased ink: coverage falls from 1 to 0 over one pixel centred on the ribbon edge.
precision highp float;

uniform float u_aa_margin;  // px, must match RibbonSettings::aa_margin_px

in float v_across;
in float v_half_width;
in vec4 v_color;
out vec4 o_color;

void main() {
  float d = abs(v_across) * (v_half_width + u_aa_margin);  // px from the centre line
  float coverage = clamp(v_half_width + 0.5 - d, 0.0, 1.0);
  // Lines thinner than a pixel fade instead of breaking up.
  coverage *= min(1.0, 2.0 * v_half_width);
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
