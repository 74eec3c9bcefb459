#pragma once
// Stroke ribbon: tessellates a processed stroke path (sketch/stroke_path.hpp) into
// indexed triangles in pixel coordinates, ready to upload as-is.
//
//   input   StrokePath::points (m >= 0, pixels, half widths in pixels), a colour
//   output  appended to InkMesh: vertices (pos px, across, half_width, colour) and
//           triangle indices (3 per triangle, absolute into InkMesh::vertices)
//
// Geometry: every vertex is pushed out by half_width + aa_margin_px so the fragment
// shader has room for a one-pixel antialiased edge. `across` is the signed position
// across the ribbon in units of that extent: 0 on the centre line, +-1 on the outer
// boundary. The shader reconstructs the distance to the centre line as
// |across| * (half_width + aa_margin_px) and fades coverage around half_width
// (shaders/ink.frag). Fans (caps, joins, dots) use across 0 at their centre, 1 on the rim.
//
// Joins: between segments turning less than join_angle the strip continues through one
// shared pair of vertices on the mitre (the mitre is at most 1/cos(join_angle/2) long, so
// never a spike); at a sharper turn the strip is ended, a round fan fills the wedge on the
// outer side, and the strip restarts (the inner side is covered twice, which opaque ink
// does not show). Caps are half discs, a single point is a full disc. Fans are split so
// that the chord is within max_sagitta_px of the true circle.
//
// Simplification (simplify_px) drops points that the ribbon would not show.
//
// Limitation: overlapping parts are drawn twice, so translucent ink (alpha < 1) is darker
// where a stroke folds over itself or turns sharply; ink here is opaque.
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "sketch/stroke_path.hpp"

namespace bs {

struct InkVertex {
  glm::vec2 pos{0.0f};      // pixels, top left origin
  float across = 0.0f;      // [-1, 1], see above
  float half_width = 0.5f;  // pixels
  std::uint32_t color = 0;  // RGBA8, R in the lowest byte (display-encoded, see pack_rgba8)
};
static_assert(sizeof(InkVertex) == 20);

struct InkMesh {
  std::vector<InkVertex> vertices;
  std::vector<std::uint32_t> indices;
  void clear() {
    vertices.clear();
    indices.clear();
  }
};

struct RibbonSettings {
  float aa_margin_px = 1.0f;
  float join_angle = 0.35f;      // radians (about 20 degrees)
  float max_sagitta_px = 0.2f;
  // Before tessellating, interior points are dropped while the centre line stays within
  // simplify_px of every dropped point and the half width within simplify_px of its
  // linear interpolation: smooth arcs need a fraction of the 2 px resampled points, and
  // triangle count is what a software rasteriser pays for. 0 keeps every point.
  float simplify_px = 0.15f;
};

// RGBA in [0,1] to RGBA8 with R in the lowest byte. Values are clamped; non-finite -> 0.
std::uint32_t pack_rgba8(glm::vec4 rgba);
// Linear RGB to sRGB-encoded (alpha untouched): Stroke::color is linear, the framebuffer
// holds display values.
glm::vec4 linear_to_srgb(glm::vec4 linear);

void append_ribbon(const StrokePath& path, std::uint32_t color, const RibbonSettings& settings,
                   InkMesh& out);

}  // namespace bs
