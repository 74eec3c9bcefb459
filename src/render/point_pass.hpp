#pragma once
// The point pass: draw::PointSet (draw/point_set.hpp) as flat antialiased discs facing the
// camera, each its own colour and world-unit diameter (shaders/point.vert, point.frag).
//
// How: a set's points are uploaded once per (id, revision) into one static instance
// buffer (position, display-encoded colour, size); one instanced draw of a 4-vertex strip
// per set, its to_world folded into the model-view matrix, so moving a set costs no
// upload. Each disc is a quad in view space at its centre's depth: depth tested (opaque
// meshes hide it), never written, straight-alpha blended in list order (no sort: points
// of one set overlapping each other blend in their given order).
//
// Bad input never crashes: points with a non-finite position, colour or size, or a size
// <= 0, are skipped at upload (PointPassStats::skipped_points); a set with a non-finite or
// singular to_world is not drawn (skipped_sets); a repeated id is drawn once, the first
// entry (duplicates). GL objects: created and freed on the render thread, context current.
#include <cstddef>
#include <cstdint>
#include <expected>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <GLES3/gl3.h>
#include <glm/vec2.hpp>

#include "draw/point_set.hpp"
#include "render/gl_program.hpp"

namespace bs {

struct Camera;

// Per frame, summed over the frame's draws (the drawing counters are zero when the cached
// picture already held the sets).
struct PointPassStats {
  std::size_t sets_drawn = 0;
  std::size_t points_drawn = 0;
  std::size_t uploads = 0;         // sets uploaded this frame
  std::size_t freed = 0;           // sets whose buffers were freed this frame
  std::size_t resident = 0;        // sets held on the GPU after this frame
  std::size_t skipped_points = 0;  // points refused at this frame's uploads
  std::size_t skipped_sets = 0;    // sets not drawn (bad to_world)
  std::size_t duplicates = 0;      // repeated ids skipped
};

struct PointLook {
  float min_radius_px = 0.5f;  // smaller discs are drawn this big, fainter (same ink)
};

class PointPass {
public:
  PointPass() = default;
  PointPass(const PointPass&) = delete;
  PointPass& operator=(const PointPass&) = delete;
  ~PointPass();

  std::expected<void, std::string> init();
  // Uploads new/changed sets and frees the buffers of sets no longer listed (or listed
  // empty). Cheap when nothing changed (a map walk).
  void sync(std::span<const draw::PointSet> sets);
  // Draws the listed, synced sets into the bound framebuffer (viewport of view_px already
  // set), depth tested, not written. again = true: a second draw in the same frame (over
  // membranes, see Renderer), not counted in the stats.
  void draw(std::span<const draw::PointSet> sets, const Camera& camera, glm::ivec2 view_px, bool again = false);

  const PointPassStats& stats() const { return m_stats; }
  void reset_frame_stats();
  PointLook look;

private:
  struct GpuSet {
    GLuint vao = 0, vbo = 0;
    std::uint64_t revision = 0;
    std::size_t count = 0;      // points in the buffer
    std::uint64_t frame = 0;    // last frame listed (sync)
    std::uint64_t drawn = 0;    // last frame drawn (draw)
    std::uint64_t redrawn = 0;  // last frame drawn again (draw, again = true)
  };
  // One per point; shaders/point.vert declares the same.
  struct Instance {
    float position[3];
    std::uint32_t color;  // display-encoded RGBA8
    float size;
  };
  void upload(GpuSet& g, std::span<const draw::Point> points);
  void destroy(GpuSet& g);

  bool m_ready = false;
  GlProgram m_program;
  GLint m_u_model_view = -1, m_u_projection = -1, m_u_px_per_unit = -1, m_u_min_radius_px = -1;
  std::map<std::uint32_t, GpuSet> m_sets;
  std::uint64_t m_frame = 0;
  std::vector<Instance> m_scratch;
  PointPassStats m_stats;
};

}  // namespace bs
