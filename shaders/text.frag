#version 300 es
// UI text: the glyph's coverage (R8 atlas) scales the colour's alpha (straight alpha,
// blended like the rest of the UI).
precision highp float;

uniform sampler2D u_atlas;

in vec2 v_uv;
flat in vec4 v_color;
out vec4 o_color;

void main() {
  float coverage = texture(u_atlas, v_uv).r;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
