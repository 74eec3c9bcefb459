#version 300 es
// UI text: one glyph quad per instance, corner from gl_VertexID (triangle strip of 4).
// The atlas rect is in texels (the atlas may have grown since the quad was made), made
// normalised here with the texture's current size.
#include "include/pixel_space.glsl"

uniform vec2 u_view;
uniform sampler2D u_atlas;

layout(location = 0) in vec4 a_rect;   // min.xy, max.xy in px
layout(location = 1) in vec4 a_uv;     // min.xy, max.xy in atlas texels
layout(location = 2) in vec4 a_color;  // normalised RGBA8, display-encoded, straight alpha

out vec2 v_uv;
flat out vec4 v_color;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
  v_uv = mix(a_uv.xy, a_uv.zw, corner) / vec2(textureSize(u_atlas, 0));
  v_color = a_color;
  gl_Position = bs_pixel_to_clip(mix(a_rect.xy, a_rect.zw, corner), u_view);
}
