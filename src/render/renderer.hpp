#pragma once
// The renderer: draws one draw::Frame (draw/frame.hpp) - generic lists of meshes, ribbons,
// points and screen overlays - into the currently bound framebuffer. It knows those kinds
// and no feature: what a shape, a fibre field or a tool's guide is stays with the frame
// builder (app/frame.cpp). The passes behind the kinds: render/shape_pass.hpp (mesh items),
// render/fibre_pass.hpp (ribbon sets), render/point_pass.hpp (point sets),
// render/ink_batch.hpp (ink), render/region_preview.hpp (the region wash); the UI list is
// drawn here.
//
// Per frame cost is kept independent of the amount of ink and of still 3D, because llvmpipe
// pays per triangle: the paper is a texture rendered once per (size, seed); finished ink
// lives in one GPU buffer pair updated by tail (render/ink_batch.hpp) and is baked into a
// "sheet" texture (paper + 3D + finished ink): an appended stroke is drawn onto the sheet
// once, any other change (undo, clear, resize, new seed) re-bakes it from the paper and
// the buffers. Each frame copies the sheet (a framebuffer blit, a memcpy on llvmpipe),
// then draws the live strokes (re-tessellated and streamed every frame), the region wash
// and the UI (re-uploaded when the draw list's revision changes). Straight-alpha blending;
// baking draws exactly what drawing directly would, pixel for pixel.
//
// Layers, bottom to top: paper, the 3D scene (meshes, ribbons, points), finished ink
// (annotation, always over the scene), live ink, the region wash, UI. The sheet's 3D layer
// is re-baked when the still 3D picture changes: the camera, or any bit of a still item
// (id, revision, mesh or strokes or points, material, matrices, instances; a ribbon set's
// depth, layers, wrap), compared bitwise (a NaN does not re-bake every frame). So a still 3D
// scene costs a sheet copy per frame, like an ink-only one, while the pen paints or writes
// over it. With no 3D items the frame is exactly the ink-only path (no depth buffer, no 3D
// state).
//
// Moving items (the items' `moving` flag, draw/mesh_item.hpp): the sheet is keyed on the
// still items only, so things that move every frame do not re-bake it. While any item
// moves, the sheet holds paper + the still 3D scene (no ink), and its depth buffer keeps the
// still scene's OPAQUE depth (saved right after the opaque meshes are drawn and put back
// after the membranes' front depth used below). Each frame then copies the sheet's colour
// and depth into the renderer's own frame target (same formats), draws the moving items
// over it, depth tested against that opaque depth (in the 3D order below among
// themselves), then all finished ink from its buffers (pixel-identical to baking it), and
// copies the result to the target; live ink, the wash and the UI follow as always. Cost: two
// copies, the movers and the ink, instead of the whole 3D scene. An item starting or
// stopping to move (its flag changing) re-bakes once.
// What this simplifies, against drawing everything together: a mover is composited OVER
// everything still that is not opaque - a moving cell inside a still translucent vessel is
// drawn over the vessel's front wall, not tinted by it, and still ribbons and points in
// front of a mover are covered by it; only still opaque meshes hide a mover. A mover in
// front of or beside every still translucent mesh, ribbon and point is drawn as if it were
// still, pixel for pixel but for a moving mesh's antialiased rim (shaders/shape.frag: its
// outermost pixels are partly transparent): moving, the rim blends over the whole still
// scene behind it; still, over only what was drawn before it (a still fibre or farther
// mesh behind it is drawn later and fails the depth test there), so there the moving
// picture is the more faithful one (tests/render/moving_render_test.cpp). Tinting a mover
// by the still membranes in front of it would mean drawing those membranes again over it
// every frame - on llvmpipe the vessel is most of the 3D pass, the very cost saved here.
//
// Camera motion: while the camera moves (its matrices differ from the last 3D frame's),
// big meshes are drawn from their motion level of detail (ShapeLook); the first frame the
// camera holds still re-bakes from the full meshes, so a still picture - a screenshot, a
// golden image, a person looking - is always the full one.
//
// 3D order (the still items into the sheet; the moving ones, among themselves, over it):
// opaque meshes (depth written), the ribbons and points (depth tested, not written), the
// transparent meshes, then - with ribbons or points and transparent meshes both present -
// the transparent meshes' front faces into the depth buffer only and the ribbons and points
// again: a fibre behind a membrane is seen through it, tinted; one in front of it passes
// the second depth test and is drawn over it, as it should. The price: a fibre in front of
// a membrane is blended twice (under and over it), which shows only on faint far strokes,
// and the pass costs about a third of the 3D pass on llvmpipe: while the camera moves it is
// skipped (with the motion meshes), and the first still frame is drawn with it.
//
// Every GL object is created in init() or lazily in draw(), and freed in the destructor:
// call all three on the render thread, with the context current.
// GLES 3.0 only (runs under MESA_GLES_VERSION_OVERRIDE=3.0).
#include <cstddef>
#include <cstdint>
#include <expected>
#include <span>
#include <string>
#include <unordered_set>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "draw/frame.hpp"
#include "render/fibre_pass.hpp"
#include "render/gl_program.hpp"
#include "render/ink_batch.hpp"
#include "render/point_pass.hpp"
#include "render/region_preview.hpp"
#include "render/shape_pass.hpp"
#include "render/text_pass.hpp"

namespace bs {

struct RenderStats {
  std::size_t ink_vertices = 0, ink_triangles = 0;
  std::size_t live_vertices = 0;
  std::size_t strokes_tessellated = 0;  // finished strokes re-tessellated this frame
  bool paper_rendered = false;          // the paper texture was (re)made this frame
  bool sheet_rebaked = false;           // the sheet was re-drawn: paper (+ still 3D) (+ all finished ink)
  std::size_t triangles_baked = 0;      // finished-ink triangles drawn into the sheet this frame
  bool shapes_rendered = false;         // the still 3D scene was drawn this frame (else the sheet had it)
  bool shapes_in_motion = false;        // ... from the motion meshes (the camera was moving; ShapeLook)
  bool movers_rendered = false;         // moving items were drawn over a copy of the sheet this frame
  std::size_t ink_triangles_drawn = 0;  // finished-ink triangles drawn over the movers (not baked) this frame
  // The passes' counters, summed over this frame's 3D draws (re-bake and movers).
  ShapePassStats shapes;                // mesh items: uploads, frees, triangles drawn, ...
  FibrePassStats fibres;                // ribbon sets: uploads, frees, strokes and copies drawn, ...
  PointPassStats points;                // point sets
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
  void draw(const draw::Frame& in);
  const RenderStats& stats() const { return m_stats; }

private:
  struct MeshBuffers {
    GLuint vao = 0, vbo = 0, ibo = 0;
    std::size_t vertex_capacity = 0, index_capacity = 0;
    std::size_t index_count = 0;
  };
  // The frame's drawable 3D items (camera set, non-empty, the first entry of each id), split
  // into the still and the moving ones.
  struct Scene {
    std::vector<draw::MeshItem> meshes;
    std::vector<draw::RibbonSet> ribbons;
    std::vector<draw::PointSet> points;
    bool empty() const { return meshes.empty() && ribbons.empty() && points.empty(); }
    void clear();
  };
  void create_mesh_buffers(MeshBuffers& m);
  void destroy_mesh_buffers(MeshBuffers& m);
  // Uploads [vertex_from, end) and [index_from, end), growing the buffers when needed.
  void upload(MeshBuffers& m, const InkMesh& mesh, std::size_t vertex_from, std::size_t index_from);
  // Draws indices [first, end) of the mesh.
  void draw_mesh(const MeshBuffers& m, glm::vec2 view, std::size_t first = 0);
  void ensure_paper(glm::ivec2 size, std::uint32_t seed, GLint target_fbo);
  void ensure_sheet(glm::ivec2 size);
  void ensure_sheet_depth();
  void ensure_frame_target();
  // Copies a colour texture (with its framebuffer) of the view's size onto the target.
  void copy_to(GLuint src_fbo, GLuint src_tex, GLint target_fbo);
  // Copies depth only between two of the renderer's own framebuffers (same formats).
  void copy_depth(GLuint src_fbo, GLuint dst_fbo);
  void sync_ui(const ui::DrawList& list);
  void split_scene(const draw::Frame& in);
  // The bytes the sheet's picture depends on beyond the paper and the ink: the layout (with
  // or without movers), and with still 3D items the camera and every bit of those items.
  void make_sheet_key(std::vector<std::byte>& key, const glm::mat4& view, const glm::mat4& projection,
                      bool movers) const;
  // A scene's items into the bound framebuffer, in the 3D order of the header comment.
  // save_opaque_depth: the framebuffer is the sheet, whose depth must end holding the
  // opaque meshes' depth only (see "Moving items"). True when a motion shortcut was taken
  // (motion meshes, ribbons left under the membranes): the picture is redrawn once the
  // camera stops.
  bool draw_3d(const Scene& scene, const draw::Frame& in, bool save_opaque_depth);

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
  GLuint m_sheet_depth = 0;         // depth renderbuffer of the sheet, made with the first 3D item
  // The frame target (colour texture + depth renderbuffer, the sheet's formats), made with
  // the first moving item: the sheet copied, the movers and the ink drawn over it.
  GLuint m_frame_tex = 0, m_frame_depth = 0, m_frame_fbo = 0;

  Scene m_still, m_moving;
  std::unordered_set<std::uint32_t> m_seen;     // split_scene's ids
  std::vector<draw::MeshItem> m_opaque_scratch;  // draw_3d's opaque / transparent lists
  std::vector<std::byte> m_sheet_key, m_key_scratch;
  bool m_had_3d = false;  // the last frame had 3D items, seen with this camera:
  glm::mat4 m_last_view{0.0f}, m_last_projection{0.0f};
  bool m_camera_moved = false;     // this frame's camera differs from the last 3D frame's
  bool m_sheet_in_motion = false;  // the sheet's 3D layer was drawn with motion shortcuts
  ShapePass m_shapes;
  FibrePass m_fibres;
  PointPass m_points;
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
