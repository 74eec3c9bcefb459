#version 300 es
// Points as discs facing the camera (render/point_pass.hpp): one instance per point, a
// quad around its centre in view space, at the centre's depth, reaching half a pixel past
// the rim for point.frag's antialiasing ramp.
precision highp float;

uniform mat4 u_model_view;      // view * the set's to_world
uniform mat4 u_projection;
uniform float u_px_per_unit;    // px per world unit at view depth 1: view height / 2 * P[1][1]
uniform float u_min_radius_px;  // thinner discs are drawn this wide, fainter

layout(location = 0) in vec3 a_position;  // the set's coordinates
layout(location = 1) in vec4 a_color;     // display-encoded RGBA
layout(location = 2) in float a_size;     // diameter, world units

out vec4 v_color;
out vec2 v_px;          // from the centre, px
out float v_radius_px;

void main() {
  // Triangle strip corners (-1,-1) (1,-1) (-1,1) (1,1).
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vec4 c = u_model_view * vec4(a_position, 1.0);
  float px_per_world = u_px_per_unit / max(-c.z, 1e-4);
  float radius_px = 0.5 * a_size * px_per_world;
  float alpha = a_color.a;
  // A disc below the minimum keeps its ink (area x opacity) rather than its size.
  if (radius_px < u_min_radius_px) {
    float k = radius_px / u_min_radius_px;
    alpha *= k * k;
    radius_px = u_min_radius_px;
  }
  float geom_px = radius_px + 0.5;
  c.xy += corner * (geom_px / px_per_world);
  v_px = corner * geom_px;
  v_radius_px = radius_px;
  v_color = vec4(a_color.rgb, alpha);
  gl_Position = u_projection * c;
  // Too faint to change a pixel: not rasterised.
  if (alpha < 0.5 / 255.0) gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
}
