#version 300 es
// The illustration material (paper 6.1, DESIGN §3 Rendering): Phong shading under a soft
// key light from the upper left, a fill light and ambient; multiplied by value noise (the
// paper look) and closed by a black pen-and-ink contour.
//
// - Lighting is in view space, so the key light stays at the illustrator's upper left
//   whatever the orbit. Back faces (seen through a transparent front) are lit with the
//   flipped normal: they are the inside of the far wall.
// - Shading happens on display-encoded colour (u_color is sRGB-encoded on the CPU): an
//   illustrative choice, cheap (no per-fragment pow), and it keeps the stated colour in the
//   lit half-tones.
// - Paper look: object-space value-noise mottling (v_mottle, per vertex, so it sticks to the
//   surface), multiplying the lit colour like pigment soaked unevenly into paper; the sheet's
//   own tooth and fibres show through the transparent surfaces. (Reading the paper texture
//   here to grain opaque shapes too cost about a third of the 3D pass on llvmpipe: dropped.)
// - Contour: |N.V| divided by its screen-space derivative estimates the distance in pixels
//   to the contour (near a contour N.V grows like sqrt(distance), so ratio = 2 * distance);
//   the ink band is u_outline_px wide whatever the zoom, antialiased on its inner side, and
//   the outermost pixel's coverage fades with the same estimate (silhouette antialiasing
//   without multisampling).
precision highp float;
precision highp int;

uniform vec4 u_color;           // display-encoded RGB, opacity
uniform vec3 u_ink;             // display-encoded outline colour
uniform float u_outline_px;     // contour band width
// A see-through window (the container being filled, paper 4.2): view-space centre and
// radius; the surface fades out over the outer fifth of the radius and is fully
// transparent inside. Radius <= 0: none.
uniform vec4 u_window;

in vec3 v_view_position;
in vec3 v_view_normal;
in float v_mottle;
out vec4 o_color;

const vec3 kKey = vec3(-0.497, 0.696, 0.518);  // normalize(-0.5, 0.7, 0.52): upper left, in front
const vec3 kFill = vec3(0.625, -0.469, 0.625);  // lower right, weaker

void main() {
  vec3 n = normalize(v_view_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(-v_view_position);
  float ndv = abs(dot(n, v));

  // Soft key (wrapped Lambert), fill, ambient, modest Phong specular (exponent 16).
  float key = clamp((dot(n, kKey) + 0.3) * (1.0 / 1.3), 0.0, 1.0);
  float fill = max(dot(n, kFill), 0.0);
  float s = max(dot(reflect(-kKey, n), v), 0.0);
  s *= s;
  s *= s;
  s *= s;
  s *= s;
  float mottle = 0.78 + 0.36 * v_mottle;
  vec3 col = u_color.rgb * ((0.24 + 0.68 * key + 0.14 * fill) * mottle) + 0.12 * s;

  // A membrane thickens toward its contour (more material along the view ray).
  float rim = 1.0 - ndv;
  float alpha = u_color.a + (1.0 - u_color.a) * 0.45 * rim * rim * rim;

  float d = 0.5 * ndv / max(fwidth(ndv), 1e-6);  // px to the contour
  float ink = 1.0 - smoothstep(u_outline_px - 0.6, u_outline_px + 0.6, d);
  col = mix(col, u_ink, ink);
  alpha = mix(alpha, 1.0, ink) * clamp(d + 0.5, 0.0, 1.0);
  if (u_window.w > 0.0) alpha *= smoothstep(0.8 * u_window.w, u_window.w, length(v_view_position - u_window.xyz));
  o_color = vec4(clamp(col, 0.0, 1.0), alpha);
}
