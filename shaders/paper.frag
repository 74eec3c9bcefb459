#version 300 es
// Illustration paper: a warm off-white with low-frequency mottling, fine grain and a
// few faint fibres. Coordinates are in units of the view height, so the look is the
// same at any resolution; everything derives from u_seed.
precision highp float;
precision highp int;

#include "include/noise.glsl"

uniform vec2 u_size;  // viewport size in px
uniform uint u_seed;

in vec2 v_uv;
out vec4 o_color;

void main() {
  vec2 p = v_uv * u_size / u_size.y;  // view-height units, y up
  vec2 offset = vec2(float(bs_hash(uvec3(u_seed, 1u, 7u)) >> 16), float(bs_hash(uvec3(u_seed, 2u, 9u)) >> 16));
  p += offset * (1.0 / 64.0);

  vec3 base = vec3(0.957, 0.937, 0.890);
  float mottle = fbm(p * 5.0, u_seed, 4) - 0.5;                 // clouds of pulp
  float grain = value_noise(p * 480.0, u_seed ^ 0x51u) - 0.5;  // tooth of the paper
  float grain2 = value_noise(p * 170.0, u_seed ^ 0xa3u) - 0.5;

  // Fibres: thin iso-lines of a stretched, warped noise, kept only where a sparse mask is high.
  vec2 q = mat2(0.8, 0.6, -0.6, 0.8) * p;
  vec2 warp = vec2(value_noise(q * 3.0, u_seed ^ 0x1fu), value_noise(q * 3.0 + 17.0, u_seed ^ 0x2fu));
  // Short hairs (a few hundredths of the view height long), not long scribbles.
  float n = value_noise(q * vec2(70.0, 24.0) + warp * 3.0, u_seed ^ 0x3fu);
  float fibre = 1.0 - smoothstep(0.0, 0.03, abs(n - 0.5));
  float mask = smoothstep(0.7, 0.85, value_noise(q * 14.0, u_seed ^ 0x4fu));

  float shade = 1.0 + 0.045 * mottle + 0.022 * grain + 0.014 * grain2 - 0.035 * fibre * mask;
  // A faint vignette, as an illustration plate under soft light.
  vec2 c = v_uv - 0.5;
  shade *= 1.0 - 0.06 * dot(c, c);
  vec3 col = base * shade;
  col.b -= 0.012 * mottle;  // warmer in the darker clouds
  o_color = vec4(clamp(col, 0.0, 1.0), 1.0);
}
