#version 300 es
// Fibre ribbons (render/fibre_pass.hpp, paper 6.2): one instance per layer copy of a
// field's strokes. Per vertex: the layer shift of its stroke's centre, the per-stroke fade
// from that centre's distance to the eye, and the ribbon expanded toward the camera.
// Everything the fade depends on is the stroke's (centre, colour, width, instance), so it
// is the same at every vertex of a stroke: the fade is per stroke, not per vertex.
precision highp float;
precision highp int;

// view * field_to_world * translate(0, 0, w0 - u_w0_frac): the window start's whole
// periods are folded in on the CPU (in double), so the local depths below stay small.
uniform mat4 u_model_view;
uniform mat4 u_projection;
uniform float u_px_per_unit;  // px per world unit at view depth 1: view height / 2 * P[1][1]
uniform float u_period;       // h
uniform int u_layers;         // L
uniform int u_wrap;           // 0: the strokes as given, one copy, no fade
uniform float u_w0_frac;      // window start w0 = max(camera depth, 0), modulo h
uniform float u_camera_rel;   // camera depth - (w0 - u_w0_frac)
uniform float u_gap;          // max(0, -camera depth)
uniform vec3 u_near_ink;
uniform vec3 u_far_ink;
uniform float u_full_within;
uniform float u_far_opacity;
uniform float u_far_width;
uniform float u_lighten_power;
uniform float u_near_fade;  // > 0 (guarded on the CPU)
uniform float u_min_half_px;

layout(location = 0) in vec3 a_position;  // field coordinates
layout(location = 1) in vec3 a_tangent;   // unit, field coordinates
layout(location = 2) in vec3 a_center;    // the stroke's centre, field coordinates
layout(location = 3) in float a_side_half_width;  // +-width / 2
layout(location = 4) in vec4 a_color;     // hue, saturation, lightness of the display-encoded colour; opacity
layout(location = 5) in float a_end;      // 0 on the ribbon, -1 / +1 at the outer edge of a cap

out vec3 v_inner;
out vec3 v_outline;
out float v_alpha;
out float v_s;        // across the ribbon: +-1 at its edges (beyond: the AA margin)
out float v_e;        // along a cap, from its end point: 1 at the cap's rim (0 on the ribbon)
out float v_half_px;  // half width in px

vec3 hsl_to_rgb(vec3 hsl) {
  vec3 hue = clamp(abs(mod(hsl.x * 6.0 + vec3(0.0, 4.0, 2.0), 6.0) - 3.0) - 1.0, 0.0, 1.0);
  float chroma = (1.0 - abs(2.0 * hsl.z - 1.0)) * hsl.y;
  return hsl.z + chroma * (hue - 0.5);
}

void main() {
  float shift = 0.0, f = 0.0, near = 1.0;
  if (u_wrap != 0) {
    // Mirrors fibre_copy_shift (render/fibre_pass.cpp), i.e. synth::stroke_layer_shift's
    // set of copies (synth/depth_lift.hpp) indexed by depth: copy k lies in the slab
    // [w0 + k h, w0 + (k + 1) h). Instances run far to near (k = L - 1 first), so the
    // blended slabs are drawn back to front.
    int k = u_layers - 1 - gl_InstanceID;
    float copy_z = u_w0_frac + mod(a_center.z - u_w0_frac, u_period) + float(k) * u_period;
    shift = copy_z - a_center.z;
    vec3 c = (u_model_view * vec4(a_center.xy, copy_z, 1.0)).xyz;
    float d = length(c) - u_gap;
    f = smoothstep(u_full_within * u_period, float(u_layers) * u_period, d);
    near = smoothstep(0.0, u_near_fade * u_period, copy_z - u_camera_rel);
  }
  vec4 p = u_model_view * vec4(a_position.xy, a_position.z + shift, 1.0);
  vec3 t = mat3(u_model_view) * a_tangent;
  // Perpendicular to the stroke and to the view ray: the ribbon faces the camera.
  vec3 n = cross(t, p.xyz);
  float nl = length(n);
  n = nl > 1e-20 ? n / nl : vec3(1.0, 0.0, 0.0);

  float px_per_world = u_px_per_unit / max(-p.z, 1e-4);
  float half_px = abs(a_side_half_width) * mix(1.0, u_far_width, f) * px_per_world;
  float alpha = a_color.a * mix(1.0, u_far_opacity, f) * near;
  // Sub-pixel ribbons keep a minimum width and give up opacity instead: the same ink per
  // unit length, without dropping out between pixel centres.
  if (half_px < u_min_half_px) {
    alpha *= half_px / u_min_half_px;
    half_px = u_min_half_px;
  }
  float side = a_side_half_width < 0.0 ? -1.0 : 1.0;
  // Half a pixel of antialiasing margin outside the edge: fibre.frag's coverage ramp reaches
  // zero there, and on llvmpipe every pixel of margin on a thin far stroke is fill paid for.
  float geom_px = half_px + 0.5;
  // A cap reaches past its end point along the stroke as seen (the tangent less its
  // component along the view ray), as far as the ribbon reaches sideways.
  vec3 along = cross(normalize(p.xyz), n);
  p.xyz += (n * side + along * a_end) * (geom_px / px_per_world);
  v_s = side * geom_px / half_px;
  v_e = a_end * geom_px / half_px;
  v_half_px = half_px;

  vec3 hsl = a_color.xyz;
  hsl.z = mix(hsl.z, 1.0, pow(f, u_lighten_power));
  v_inner = clamp(hsl_to_rgb(hsl), 0.0, 1.0);
  v_outline = mix(u_near_ink, u_far_ink, f);
  v_alpha = alpha;
  gl_Position = u_projection * p;
  // A copy too faint to change a pixel is not rasterised at all: alpha is the stroke's, the
  // same at all its vertices, so the whole ribbon goes outside the clip volume together.
  if (alpha < 0.5 / 255.0) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
}
