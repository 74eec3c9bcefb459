// Pixel coordinates (origin top left, y down) to clip space for a viewport of u_view px.
vec4 bs_pixel_to_clip(vec2 px, vec2 view) {
  vec2 ndc = px / view * 2.0 - 1.0;
  return vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
