#pragma once
// The region being painted with the brush (sketch/brush_region.hpp), drawn in screen space
// as a translucent wash of the category colour with a thin darker edge.
//
// Stamps are drawn in order into an R8 mask as a clamped signed distance to their disc
// (0.5 on the edge, slope 1/ramp_px per px): paint stamps with GL_MAX (union), erase
// stamps with GL_MIN of the complement (difference), so the mask follows the region's
// rule "the last stamp covering a point decides" and holds the distance to the region's
// own boundary: one smooth outline, not a pile of circles. One composite over the
// region's bounds turns the mask into the wash, the edge and the antialiasing.
//
// The mask is incremental: stamps appended since the last frame (the normal case while
// painting) are drawn onto it; any other change (undo, commit, new size) redraws it.
//
// Units: stamp centres and radii in view-height units (u = x_norm * aspect, v = y_norm,
// origin top left), as RegionBrush records them. Non-finite stamps and radii <= 0 are
// skipped. GL objects: render thread only, context current.
#include <cstddef>
#include <expected>
#include <span>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "render/gl_program.hpp"
#include "sketch/brush_region.hpp"

namespace bs {

struct RegionPreviewLook {
  float ramp_px = 8.0f;       // distance range the mask resolves (>= 2 * edge_px + 2)
  float edge_px = 1.6f;       // the darker edge's width, inside the boundary
  float edge_darken = 0.55f;  // edge colour = wash colour * this (display-encoded)
  float edge_opacity = 0.85f;
};

struct RegionPreviewStats {
  std::size_t stamps_drawn = 0;  // stamps rasterised into the mask this frame
  bool rebuilt = false;          // the mask was cleared and redrawn from the first stamp
};

class RegionPreview {
public:
  RegionPreview() = default;
  RegionPreview(const RegionPreview&) = delete;
  RegionPreview& operator=(const RegionPreview&) = delete;
  ~RegionPreview();

  std::expected<void, std::string> init();
  // Composites the region onto target_fbo (viewport = size). color: linear RGB, a = wash
  // opacity. aspect: the view's width / height the stamps were recorded with (<= 0 or
  // non-finite: size.x / size.y).
  void draw(std::span<const BrushStamp> stamps, float aspect, glm::vec4 color, glm::ivec2 size, GLint target_fbo);
  const RegionPreviewStats& stats() const { return m_stats; }
  RegionPreviewLook look;

private:
  void ensure_mask(glm::ivec2 size);

  bool m_ready = false;
  GlProgram m_stamp, m_composite;
  GLint m_s_view = -1, m_s_ramp = -1, m_s_erase = -1;
  GLint m_c_view = -1, m_c_rect = -1, m_c_mask = -1, m_c_ramp = -1, m_c_wash = -1, m_c_edge = -1, m_c_edge_px = -1,
        m_c_view_height = -1;
  GLuint m_vao = 0, m_vbo = 0, m_empty_vao = 0;
  std::size_t m_vbo_capacity = 0;
  GLuint m_mask_tex = 0, m_mask_fbo = 0;
  glm::ivec2 m_mask_size{0};

  // What the mask holds: these stamps, at this aspect and ramp.
  std::vector<BrushStamp> m_drawn;
  float m_drawn_aspect = 0.0f, m_drawn_ramp = 0.0f;
  bool m_mask_clean = false;  // cleared, nothing drawn
  glm::vec4 m_bounds{0.0f};   // px box of the paint stamps drawn (min.xy, max.xy)
  RegionPreviewStats m_stats;
};

}  // namespace bs
