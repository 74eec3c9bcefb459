#pragma once
// The kiosk's 2D layer: paper, ink, UI, drawn into the currently bound framebuffer.
//
// Per frame cost is kept independent of the amount of ink, because llvmpipe pays per
// triangle: the paper is a texture rendered once per (size, seed); finished ink lives
// in one GPU buffer pair updated by tail (render/ink_batch.hpp) and is baked into a
// "sheet" texture (paper + finished ink): an appended stroke is drawn onto the sheet
// once, any other change (undo, clear, resize, new seed) re-bakes it from the paper and
// the buffers. Each frame copies the sheet (a framebuffer blit, a memcpy on llvmpipe),
// then draws the live strokes (re-tessellated and streamed every frame) and the UI
// (re-uploaded when the draw list's revision changes). Straight-alpha blending, no
// depth test; baking draws exactly what drawing directly would, pixel for pixel.
//
// Layers, bottom to top: paper, 3D shapes (render/shape_pass.hpp) with the fibre fields
// (render/fibre_pass.hpp), finished ink (annotation, always over the shapes), live ink, the
// region being painted (render/region_preview.hpp), UI. The sheet holds the first three:
// paper + 3D + finished ink. It is re-baked when the 3D picture changes (camera, shape
// list, revisions, colours, highlight, model matrices, instances, windows; fibre list,
// revisions, field_to_world, depth, layers, wrap); appended ink still goes straight onto
// it. So a still 3D scene costs a sheet copy per frame, like an ink-only one, while the
// pen paints or writes over it; a moving one pays the shapes and the finished ink (no
// full-screen pass is added). While the camera moves (its matrices differ from the last
// 3D frame's), big meshes are drawn from their motion level of detail (ShapeLook); the
// first frame the camera holds still re-bakes from the full meshes, so a still picture -
// a screenshot, a golden image, a person looking - is always the full one. With neither
// shapes nor fibres the frame is exactly the ink-only path (no depth buffer, no 3D state).
//
// 3D order: opaque shapes (depth written), the fibres (depth tested, not written), the
// transparent shapes, then - with fibres and transparent shapes both present - the
// transparent shapes' front faces into the depth buffer only and the fibres again: a fibre
// behind a membrane is seen through it, tinted; one in front of it passes the second
// depth test and is drawn over it, as it should. The price: a fibre in front of a
// membrane is blended twice (under and over it), which shows only on faint far strokes,
// and the pass costs about a third of the 3D pass on llvmpipe: while the camera moves it is
// skipped (with the motion meshes), and the first still frame is drawn with it.
//
// Every GL object is created in init() or lazily in draw(), and freed in the destructor:
// call all three on the render thread, with the context current.
// GLES 3.0 only (runs under MESA_GLES_VERSION_OVERRIDE=3.0).
#include <cstdint>
#include <expected>
#include <span>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "render/fibre_pass.hpp"
#include "render/gl_program.hpp"
#include "render/ink_batch.hpp"
#include "render/region_preview.hpp"
#include "render/shape_pass.hpp"
#include "render/text_pass.hpp"
#include "sketch/brush_region.hpp"
#include "sketch/stroke.hpp"
#include "draw/overlay_list.hpp"

namespace bs {

struct FrameInput {
  glm::ivec2 size{0};                    // framebuffer size in px
  std::span<const Stroke> ink;           // finished strokes, in drawing order
  std::span<const Stroke> live_ink;      // strokes being drawn now
  const ui::DrawList* ui = nullptr;      // drawn on top; null: no UI
  std::uint32_t paper_seed = 1;

  // 3D: null camera, no 3D pass (the shapes' GPU meshes are still synced: uploads of new
  // revisions and frees of vanished ids happen either way). camera->aspect must be the
  // view's width / height.
  const Camera* camera = nullptr;
  std::span<const ShapeDraw> shapes;  // any order; ids unique
  std::span<const FibreDraw> fibres;  // any order; ids unique (their own id space)

  // The brush region being painted (empty: none): stamps in order, centres and radii in
  // view-height units (u = x_norm * region_aspect, v = y_norm).
  std::span<const BrushStamp> region_preview;
  float region_aspect = 0.0f;                      // <= 0: size.x / size.y
  glm::vec4 region_color{0.8f, 0.3f, 0.3f, 0.35f};  // linear RGB of the category, a = wash opacity
};

struct RenderStats {
  std::size_t ink_vertices = 0, ink_triangles = 0;
  std::size_t live_vertices = 0;
  std::size_t strokes_tessellated = 0;  // finished strokes re-tessellated this frame
  bool paper_rendered = false;          // the paper texture was (re)made this frame
  bool sheet_rebaked = false;           // paper (+ shapes) + all finished ink re-drawn into the sheet
  std::size_t triangles_baked = 0;      // finished-ink triangles drawn into the sheet this frame
  bool shapes_rendered = false;         // the 3D pass ran this frame (else the sheet had them)
  bool shapes_in_motion = false;           // ... from the motion meshes (the camera was moving; ShapeLook)
  ShapePassStats shapes;                // uploads, frees, triangles drawn, ...
  FibrePassStats fibres;                // uploads, frees, strokes and copies drawn, ...
  RegionPreviewStats region;
};

class Renderer {
public:
  Renderer() = default;
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  ~Renderer();

  // Compiles the shaders and creates the buffers. Needs a current GLES 3.0 context.
  std::expected<void, std::string> init();
  void draw(const FrameInput& in);
  const RenderStats& stats() const { return m_stats; }

private:
  struct MeshBuffers {
    GLuint vao = 0, vbo = 0, ibo = 0;
    std::size_t vertex_capacity = 0, index_capacity = 0;
    std::size_t index_count = 0;
  };
  void create_mesh_buffers(MeshBuffers& m);
  void destroy_mesh_buffers(MeshBuffers& m);
  // Uploads [vertex_from, end) and [index_from, end), growing the buffers when needed.
  void upload(MeshBuffers& m, const InkMesh& mesh, std::size_t vertex_from, std::size_t index_from);
  // Draws indices [first, end) of the mesh.
  void draw_mesh(const MeshBuffers& m, glm::vec2 view, std::size_t first = 0);
  void ensure_paper(glm::ivec2 size, std::uint32_t seed, GLint target_fbo);
  void ensure_sheet(glm::ivec2 size);
  // Copies a colour texture (with its framebuffer) of the view's size onto the target.
  void copy_to(GLuint src_fbo, GLuint src_tex, GLint target_fbo);
  void sync_ui(const ui::DrawList& list);
  // True when the 3D picture (shapes, fibres, camera) differs from the one baked into the
  // sheet.
  bool shapes_changed(const FrameInput& in);
  // The 3D pass with fibres: opaque shapes, fibres, transparent shapes.
  void draw_3d_with_fibres(const FrameInput& in);
  void ensure_sheet_depth();
  // Shapes (their motion meshes while the camera moves) and fibres, into the bound target.
  void draw_3d(const FrameInput& in);

  bool m_ready = false;
  GlProgram m_paper, m_blit, m_ink, m_rect;
  GLint m_ink_view = -1, m_ink_margin = -1, m_rect_view = -1, m_paper_size = -1, m_paper_seed = -1,
        m_blit_texture = -1;
  GLuint m_empty_vao = 0;
  bool m_blit_ok = true;

  GLuint m_paper_tex = 0, m_paper_fbo = 0;
  glm::ivec2 m_paper_size_px{0};
  std::uint32_t m_paper_seed_value = 0;
  GLuint m_sheet_tex = 0, m_sheet_fbo = 0;
  glm::ivec2 m_sheet_size_px{0};
  bool m_sheet_valid = false;
  std::size_t m_sheet_indices = 0;  // finished-ink indices already baked into the sheet
  GLuint m_sheet_depth = 0;         // depth renderbuffer of the sheet, made with the first shape

  // What the sheet's shapes were drawn from.
  struct ShapeKey {
    std::uint32_t id;
    std::uint64_t revision;
    const TriMesh* mesh;
    glm::vec4 color;
    bool highlighted;
    glm::mat4 model;
    std::vector<glm::mat4> instances;  // clones streaming in change the picture too
    glm::vec4 window;
    bool operator==(const ShapeKey&) const = default;
  };
  std::vector<ShapeKey> m_shape_keys;
  struct FibreKey {
    std::uint32_t id;
    std::uint64_t revision;
    const std::vector<synth::Stroke3D>* strokes;
    glm::mat4 field_to_world;
    float depth;
    int layers;
    bool wrap;
    // Bitwise on the floats: a NaN in the input must not re-bake every frame.
    bool operator==(const FibreKey& o) const;
  };
  std::vector<FibreKey> m_fibre_keys;
  std::vector<ShapeDraw> m_split_scratch;  // draw_3d_with_fibres' opaque / transparent lists
  glm::mat4 m_view_key{0.0f}, m_projection_key{0.0f};
  bool m_camera_moved = false;  // this frame's camera differs from the last 3D frame's
  bool m_sheet_in_motion = false;  // the sheet's 3D layer was drawn with motion shortcuts
  bool m_fibres_over_membranes_skipped = false;  // this bake left fibres under the membranes
  ShapePass m_shapes;
  FibrePass m_fibres;
  RegionPreview m_region;
  TextPass m_text;  // the UI's texts, over its rects and lines

  InkBatch m_batch;
  MeshBuffers m_ink_buf, m_live_buf, m_ui_line_buf;
  InkMesh m_scratch;

  GLuint m_rect_vao = 0, m_rect_vbo = 0;
  std::size_t m_rect_capacity = 0, m_rect_count = 0;
  const ui::DrawList* m_ui_list = nullptr;
  std::uint64_t m_ui_revision = ~std::uint64_t(0);

  RenderStats m_stats;
};

}  // namespace bs
