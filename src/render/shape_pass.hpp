#pragma once
// The mesh pass: draw::MeshItem (draw/mesh_item.hpp; TriMesh, CCW outward) in the
// illustration material of shaders/shape.frag (Phong x value noise, pen-and-ink contour),
// partly transparent, nested meshes visible through their containers. "Shape" below is
// any mesh item (a modelled shape, a clone, an imported mesh).
//
// GPU meshes are cached by item id and uploaded only when (id, mesh_revision) is new;
// buffers of ids absent from a frame's list are freed in that frame. A mesh whose indices
// point past its vertices is refused (not drawn, counted in ShapePassStats::rejected);
// missing or mismatched normals are recomputed (area-weighted) at upload; non-finite
// positions are left to the clipper and ignored by the bounds. A shape with a non-finite
// or singular model matrix, or a non-finite opacity, is not drawn.
//
// Order (per frame): opaque shapes first, front faces only, depth written, front to back
// (cheap early depth rejection on llvmpipe). Then the transparent ones, depth tested but
// not written, as 2 layers each: back faces and front faces (culling). Layers are sorted
// back to front by an interval key on the shape's bounding sphere of radius r at eye
// distance c: back layer c + r, front layer c - r. For a shape apart from the others this
// is "back faces, then front faces" in centre order; for a cell inside a vessel it puts the
// vessel's back wall first and its front wall last, so the cell is seen THROUGH the
// container's front wall and in front of its back wall (a plain per-shape centre sort
// draws one of them wrongly on top). Ties break by id, then layer: deterministic.
//
// Cost model (llvmpipe, DESIGN §2): a transparent shape costs two culled passes over its
// triangles and at most two blended layers of fragments; no full-screen pass is added.
// All GL objects are created and freed on the render thread with the context current.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "draw/mesh_item.hpp"
#include "mesh/tri_mesh.hpp"
#include "render/gl_program.hpp"

namespace bs {

struct Camera;

// Per frame. Drawing counters (shapes_drawn, triangles, layers, culled) are summed over this
// frame's 3D draws (a re-bake of the cached picture and the moving items, see Renderer):
// zero when the cached picture held everything.
struct ShapePassStats {
  std::size_t shapes_drawn = 0;   // placements drawn (a shape and each of its instances)
  std::size_t triangles = 0;      // triangles of the shapes drawn (each shape once)
  std::size_t layers = 0;         // draw calls (a transparent shape is 2)
  std::size_t uploads = 0;        // meshes uploaded this frame
  std::size_t freed = 0;          // meshes whose buffers were freed this frame
  std::size_t resident = 0;       // meshes held on the GPU after this frame
  std::size_t rejected = 0;       // shapes refused (bad indices)
  std::size_t duplicates = 0;     // repeated ids skipped
  std::size_t culled = 0;         // outside the view frustum
  std::size_t motion_meshes = 0;  // placements drawn from their motion level of detail
};

// Per-shape material constants, documented at their use in shaders/shape.frag.
struct ShapeLook {
  float outline_px = 2.0f;             // contour band width
  float highlight_outline_px = 3.5f;
  float highlight_lift = 0.2f;         // mix toward white of a highlighted shape's colour
  float noise_frequency = 0.55f;       // mottling lattice cells per object unit (um)
  std::uint32_t noise_seed = 1;
  glm::vec3 ink{0.07f, 0.065f, 0.06f};  // display-encoded contour colour
  // Motion level of detail: while the camera moves (draw(..., camera_moving = true)) a mesh
  // of at least motion_lod_min_triangles is drawn from a simplified index list over its own
  // vertices (meshoptimizer's quadric edge collapse, made once at upload): about
  // motion_lod_fraction of its triangles, never moving the surface by more than
  // motion_lod_error object units (um; a cell is ~7.5 across). On llvmpipe a 100k-triangle
  // vessel is geometry-bound (two culled passes over every vertex), so this is what keeps
  // orbiting smooth; the first still frame is drawn from the full mesh.
  std::size_t motion_lod_min_triangles = 20000;
  float motion_lod_fraction = 0.1f;
  float motion_lod_error = 0.15f;
};

class ShapePass {
public:
  ShapePass() = default;
  ShapePass(const ShapePass&) = delete;
  ShapePass& operator=(const ShapePass&) = delete;
  ~ShapePass();

  std::expected<void, std::string> init();
  // Uploads new/changed meshes and frees the buffers of shapes no longer listed. Cheap
  // when nothing changed (a map walk).
  void sync(std::span<const draw::MeshItem> items);
  // Draws the listed, synced shapes into the bound framebuffer (viewport already set), which
  // must have a depth buffer, cleared or holding the depth of what is already drawn there. Shapes whose bounding sphere is outside the
  // view frustum are skipped (ShapePassStats::culled).
  // color: the shapes as described above. transparent_front_depth: only the depth of the
  // transparent shapes' front faces (no colour, no stats), written over what is there - the
  // renderer uses it to draw the fibres in front of membranes over them.
  enum class Mode { color, transparent_front_depth };
  void draw(std::span<const draw::MeshItem> items, const Camera& camera, bool camera_moving = false,
            Mode mode = Mode::color);

  const ShapePassStats& stats() const { return m_stats; }
  void reset_frame_stats();
  ShapeLook look;

private:
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ibo = 0;
    std::uint64_t revision = 0;
    std::size_t index_count = 0;
    std::size_t lod_first = 0, lod_count = 0;  // the motion LOD's indices in the same buffer (0: none)
    glm::vec3 center{0.0f};  // bounding sphere, object units
    float radius = 0.0f;
    bool valid = false;  // false: refused (bad indices), nothing to draw
    std::uint64_t frame = 0;  // last frame listed (sync)
    std::uint64_t drawn = 0;  // last frame drawn (draw)
  };
  void upload(GpuMesh& g, const TriMesh& mesh);
  struct Layer;
  void draw_depth(std::span<const Layer> layers, const glm::mat4& view, const glm::mat4& proj, bool camera_moving);
  void destroy(GpuMesh& g);

  bool m_ready = false;
  GlProgram m_program;
  GlProgram m_depth_program;  // positions only: Mode::transparent_front_depth
  GLint m_u_depth_model_view = -1, m_u_depth_projection = -1;
  GLint m_u_model_view = -1, m_u_projection = -1, m_u_normal = -1, m_u_noise_frequency = -1, m_u_seed = -1,
        m_u_color = -1, m_u_ink = -1, m_u_outline = -1, m_u_window = -1;
  std::map<std::uint32_t, GpuMesh> m_meshes;
  std::uint64_t m_frame = 0;
  std::vector<float> m_scratch;
  ShapePassStats m_stats;
};

}  // namespace bs
