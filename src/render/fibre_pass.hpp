#pragma once
// The ribbon pass (paper 6.2), draw::RibbonSet (draw/ribbon_set.hpp): fibre fields of lifted
// vector strokes (synth::Stroke3D) and other 3D strokes (a tool's guides), drawn as
// view-facing ribbons with an inner colour and a grey-to-black outline blended across
// the ribbon (a cylindrical look); per stroke, by the distance of its centre to the eye:
// more transparent, thinner, and lighter (HSL luminance toward 1); the volume repeated in
// depth in `layers` copies every `depth` units (synth/depth_lift.hpp: the window starts at
// max(camera depth, 0) in field coordinates, copies behind the camera move to the
// deepest visible layer).
//
// How (shaders/fibre.vert, fibre.frag):
// - A field's strokes are uploaded once per (id, revision) into one static vertex buffer:
//   two vertices per point (the two sides of the ribbon) and two more per end (the cap),
//   each carrying the point, its tangent and the stroke's centre, colour and width;
//   indexed triangles. Nothing is
//   re-tessellated per frame: the vertex shader places each layer copy (one instance per
//   copy, one instanced draw per field), expands the ribbon toward the camera and
//   evaluates the per-stroke fade from the stroke's centre (the same value at every vertex
//   of a stroke, so the fade is per stroke, as the paper does).
// - Layer copies. With camera depth c (the eye in field coordinates, z) the window is
//   [w0, w0 + L h), w0 = max(c, 0). A stroke with centre depth z has exactly one copy in
//   each slab [w0 + k h, w0 + (k + 1) h), k in [0, L): at fibre_copy_shift(). That is the
//   set of synth::stroke_layer_shift(z, l, w0, h, L) over l in [0, L) (a copy behind the
//   camera moves to the deepest layer), indexed by depth instead of by l so that one
//   instanced draw goes far slab to near slab (instances are drawn in order). All points
//   of a stroke get its centre's shift: strokes never tear at a wrap.
// - Fade law (wrap only), d = |centre - eye| - gap, gap = max(0, -c) (the distance from a
//   camera in front of the volume to its front face, so that the sketching view sees the
//   near layer fully), f = smoothstep(FibreLook::full_within * h, L h, d):
//     opacity  *= mix(1, far_opacity, f)    (faint, not zero, at the back of the window)
//     width    *= mix(1, far_width, f)
//     HSL L     = mix(L, 1, f^lighten_power) (toward white)
//     outline   = mix(near_ink, far_ink, f)  (black near, light grey far)
//   and a near fade, opacity *= smoothstep(0, near_fade * h, copy depth - c), so a stroke
//   that reaches the camera plane fades out before it wraps to the back instead of popping.
//   wrap = false: one copy, as given, f = 0 and no near fade (the flat exemplar preview).
// - Material across the ribbon, s in [-1, 1]: colour = mix(inner, outline,
//   smoothstep(core, 1, |s|)); a ribbon thinner than one pixel keeps a one-pixel width and
//   loses opacity in proportion instead (no dotted sub-pixel strokes); a half-pixel
//   antialiasing margin outside the edge (where the coverage ramp ends); copies too faint
//   to change a pixel are not rasterised. Round ends: a cap quad past each end point whose
//   profile is the distance to that point, so the ribbon reads as a capsule.
// - Depth: tested against the depth buffer (opaque shapes hide fibres), never written;
//   straight-alpha blending as the rest of the renderer.
//
// A stroke of one distinct point (a dot tapped into the exemplar) is drawn as a disc of its
// width. Bad input never crashes: an empty strokes list draws nothing; a stroke with
// no point, a non-finite point, colour or width, or a width <= 0 is skipped at upload
// (FibrePassStats::skipped_strokes); a field with a non-finite or singular
// to_world, depth <= 0 or non-finite (wrap only), or layers < 1 (wrap only) is not
// drawn (FibrePassStats::skipped_fields); more than 64 layers draw 64.
// GL objects are created and freed on the render thread with the context current.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "draw/ribbon_set.hpp"
#include "render/gl_program.hpp"
#include "synth/exemplar.hpp"

namespace bs {

struct Camera;

// Per frame. Drawing counters are summed over this frame's 3D draws (a re-bake of the
// cached picture and the moving items, see Renderer): zero when the cached picture held
// everything. A "field" is one ribbon set.
struct FibrePassStats {
  std::size_t fields_drawn = 0;
  std::size_t strokes_drawn = 0;    // strokes of the fields drawn (each stroke once)
  std::size_t instances = 0;        // stroke copies drawn: strokes x layers
  std::size_t layers = 0;           // copies per field, summed over the fields drawn
  std::size_t uploads = 0;          // fields uploaded this frame
  std::size_t freed = 0;            // fields whose buffers were freed this frame
  std::size_t resident = 0;         // fields held on the GPU after this frame
  std::size_t skipped_strokes = 0;  // strokes refused at this frame's uploads
  std::size_t skipped_fields = 0;   // fields not drawn (bad matrix, depth, layers)
  std::size_t duplicates = 0;       // repeated ids skipped
};

// The look's constants, documented with the fade law above.
struct FibreLook {
  glm::vec3 near_ink{0.04f, 0.04f, 0.045f};  // display-encoded outline of near strokes
  glm::vec3 far_ink{0.80f, 0.80f, 0.80f};    // ... of strokes at the back of the window
  float full_within = 0.5f;   // strokes nearer than this many h keep their full look
  float far_opacity = 0.1f;   // opacity factor at L h and beyond
  float far_width = 0.45f;    // width factor at L h and beyond
  float lighten_power = 0.7f; // < 1: whitening leads the transparency a little
  float near_fade = 0.15f;    // h: copies this close to the camera plane fade in
  float core = 0.2f;          // |s| below which the ribbon is the pure inner colour
  float min_half_px = 0.5f;   // thinner ribbons are drawn this wide, fainter
};

// Where copy k in [0, layers) of a stroke whose centre has depth center_z lies, as a shift
// to add to every point's z: its copy sits in the slab [w0 + k h, w0 + (k + 1) h),
// w0 = max(camera_z, 0). wrap = false or a bad h/layers: 0 (the strokes as given).
// shaders/fibre.vert mirrors this (there split into a multiple of h folded into the
// model-view matrix and a small remainder, for float precision far from the origin).
float fibre_copy_shift(float center_z, int copy, float camera_z, float h, int layers, bool wrap);
// A stroke's centre: the middle of its points' bounding box (for an oblique billboard
// stroke of the lift, its midpoint depth d_e).
glm::vec3 fibre_stroke_center(const synth::Stroke3D& stroke);

class FibrePass {
public:
  FibrePass() = default;
  FibrePass(const FibrePass&) = delete;
  FibrePass& operator=(const FibrePass&) = delete;
  ~FibrePass();

  std::expected<void, std::string> init();
  // Uploads new/changed fields and frees the buffers of fields no longer listed (or
  // listed with empty strokes). Cheap when nothing changed (a map walk).
  void sync(std::span<const draw::RibbonSet> fields);
  // Draws the synced fields into the bound framebuffer (viewport of view_px already set),
  // depth tested against its depth buffer, not written. again = true: a second draw in the
  // same frame (over membranes, after their depth: see Renderer), not counted in the stats.
  void draw(std::span<const draw::RibbonSet> fields, const Camera& camera, glm::ivec2 view_px, bool again = false);

  const FibrePassStats& stats() const { return m_stats; }
  void reset_frame_stats();
  FibreLook look;

private:
  struct GpuField {
    GLuint vao = 0, vbo = 0, ibo = 0;
    std::uint64_t revision = 0;
    std::size_t index_count = 0;
    std::size_t strokes = 0;  // strokes in the buffers
    std::uint64_t frame = 0;  // last frame listed (sync)
    std::uint64_t drawn = 0;    // last frame drawn (draw)
    std::uint64_t redrawn = 0;  // last frame drawn again (draw, again = true)
  };
  // Two per stroke point (the ribbon's sides); shaders/fibre.vert declares the same.
  struct Vertex {
    float position[3];  // field coordinates
    float tangent[3];   // unit, field coordinates
    float center[3];    // the stroke's centre (fibre_stroke_center)
    float side_half_width;  // +-width / 2: the side of the ribbon and its half width
    float end;              // 0 on the ribbon; -1 / +1: the outer edge of the first / last cap
    std::uint32_t color;    // display-encoded RGBA8
  };
  void upload(GpuField& g, std::span<const synth::Stroke3D> strokes);
  void destroy(GpuField& g);

  bool m_ready = false;
  GlProgram m_program;
  struct Uniforms {
    GLint model_view = -1, projection = -1, px_per_unit = -1, period = -1, layers = -1, wrap = -1,
          w0_frac = -1, camera_rel = -1, gap = -1, near_ink = -1, far_ink = -1, full_within = -1,
          far_opacity = -1, far_width = -1, lighten_power = -1, near_fade = -1, core = -1,
          min_half_px = -1;
  } m_u;
  std::map<std::uint32_t, GpuField> m_fields;
  std::uint64_t m_frame = 0;
  std::vector<Vertex> m_vertices;
  std::vector<std::uint32_t> m_indices;
  FibrePassStats m_stats;
};

}  // namespace bs
