// Value noise and fractional Brownian motion from an integer hash, so that the same
// seed gives the same pattern on every driver (no sin() hashes, whose precision varies).
// Needs highp int/float (GLSL ES 3.00 guarantees them in fragment shaders).

uint bs_hash(uvec3 v) {
  uint h = v.x * 0x8da6b343u ^ v.y * 0xd8163841u ^ v.z * 0xcb1ab31fu;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return h;
}

// Uniform in [0, 1) at an integer lattice point.
float bs_lattice(ivec2 p, uint seed) {
  return float(bs_hash(uvec3(uvec2(p), seed)) >> 8) * (1.0 / 16777216.0);
}

// Smoothly interpolated lattice values, in [0, 1).
float value_noise(vec2 p, uint seed) {
  vec2 i = floor(p);
  vec2 f = p - i;
  vec2 u = f * f * (3.0 - 2.0 * f);
  ivec2 c = ivec2(i);
  float a = bs_lattice(c, seed);
  float b = bs_lattice(c + ivec2(1, 0), seed);
  float d = bs_lattice(c + ivec2(0, 1), seed);
  float e = bs_lattice(c + ivec2(1, 1), seed);
  return mix(mix(a, b, u.x), mix(d, e, u.x), u.y);
}

// Sum of `octaves` noises, each at twice the frequency and half the amplitude; in [0, 1).
float fbm(vec2 p, uint seed, int octaves) {
  float sum = 0.0;
  float amp = 0.5;
  float norm = 0.0;
  for (int i = 0; i < octaves; ++i) {
    sum += amp * value_noise(p, seed + uint(i) * 0x9e37u);
    norm += amp;
    // Rotate between octaves so that lattice axes do not line up into a grid.
    p = mat2(1.6, 1.2, -1.2, 1.6) * p;
    amp *= 0.5;
  }
  return sum / norm;
}

// Uniform in [0, 1) at an integer lattice point of 3D space.
float bs_lattice3(ivec3 p, uint seed) {
  return float(bs_hash(uvec3(p) ^ uvec3(0u, 0u, seed * 0x27d4eb2du)) >> 8) * (1.0 / 16777216.0);
}

// Trilinearly smoothed lattice values in 3D, in [0, 1).
float value_noise3(vec3 p, uint seed) {
  vec3 i = floor(p);
  vec3 f = p - i;
  vec3 u = f * f * (3.0 - 2.0 * f);
  ivec3 c = ivec3(i);
  float x00 = mix(bs_lattice3(c, seed), bs_lattice3(c + ivec3(1, 0, 0), seed), u.x);
  float x10 = mix(bs_lattice3(c + ivec3(0, 1, 0), seed), bs_lattice3(c + ivec3(1, 1, 0), seed), u.x);
  float x01 = mix(bs_lattice3(c + ivec3(0, 0, 1), seed), bs_lattice3(c + ivec3(1, 0, 1), seed), u.x);
  float x11 = mix(bs_lattice3(c + ivec3(0, 1, 1), seed), bs_lattice3(c + ivec3(1, 1, 1), seed), u.x);
  return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}
