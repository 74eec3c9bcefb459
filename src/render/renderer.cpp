#include "render/renderer.hpp"

#include <algorithm>
#include <cstddef>
#include <type_traits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "model/camera.hpp"

namespace bs {
namespace {

// llvmpipe builds each frame's scene (tile bins, post-transform vertices: megabytes for a
// 100k-triangle mesh) in heap blocks freed at the end of the frame. With glibc's defaults
// the freed top of the heap goes back to the kernel and big blocks are mmapped afresh, so
// every 3D frame page-faults its working set in again: 15-30% of a 3D frame's CPU time on
// this project's VMs, where a page fault is expensive. Keeping up to 256 MB of free heap
// and a 32 MB mmap threshold is a process-wide choice, made once, by the component that
// causes the churn. (Hardware drivers do not need it; it costs nothing there.)
void keep_heap_for_software_gl() {
#if defined(__GLIBC__)
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 16 << 20);
    return true;
  }();
  (void)done;
#endif
}

struct RectInstance {
  float rect[4];
  float shape[2];  // radius, border width
  std::uint32_t fill;
  std::uint32_t border;
};
static_assert(sizeof(RectInstance) == 32);

void ink_attributes() {
  const GLsizei stride = sizeof(InkVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(InkVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(InkVertex, across)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(InkVertex, half_width)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(InkVertex, color)));
}

}  // namespace

Renderer::~Renderer() {
  if (!m_ready) return;
  destroy_mesh_buffers(m_ink_buf);
  destroy_mesh_buffers(m_live_buf);
  destroy_mesh_buffers(m_ui_line_buf);
  if (m_rect_vbo) glDeleteBuffers(1, &m_rect_vbo);
  if (m_rect_vao) glDeleteVertexArrays(1, &m_rect_vao);
  if (m_empty_vao) glDeleteVertexArrays(1, &m_empty_vao);
  if (m_paper_fbo) glDeleteFramebuffers(1, &m_paper_fbo);
  if (m_paper_tex) glDeleteTextures(1, &m_paper_tex);
  if (m_sheet_fbo) glDeleteFramebuffers(1, &m_sheet_fbo);
  if (m_sheet_tex) glDeleteTextures(1, &m_sheet_tex);
  if (m_sheet_depth) glDeleteRenderbuffers(1, &m_sheet_depth);
  if (m_frame_fbo) glDeleteFramebuffers(1, &m_frame_fbo);
  if (m_frame_tex) glDeleteTextures(1, &m_frame_tex);
  if (m_frame_depth) glDeleteRenderbuffers(1, &m_frame_depth);
}

std::expected<void, std::string> Renderer::init() {
  if (m_ready) return {};
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (!version) return std::unexpected("no current GL context (glGetString(GL_VERSION) is null)");
  if (std::string_view(version).find("OpenGL ES 3") == std::string_view::npos)
    return std::unexpected(std::string("needs OpenGL ES 3.x, the context is \"") + version + "\"");

  auto paper = GlProgram::build("fullscreen.vert", "paper.frag");
  if (!paper) return std::unexpected(paper.error());
  auto blit = GlProgram::build("fullscreen.vert", "blit.frag");
  if (!blit) return std::unexpected(blit.error());
  auto ink = GlProgram::build("ink.vert", "ink.frag");
  if (!ink) return std::unexpected(ink.error());
  auto rect = GlProgram::build("ui_rect.vert", "ui_rect.frag");
  if (!rect) return std::unexpected(rect.error());
  m_paper = std::move(*paper);
  m_blit = std::move(*blit);
  m_ink = std::move(*ink);
  m_rect = std::move(*rect);
  keep_heap_for_software_gl();
  if (auto r = m_shapes.init(); !r) return std::unexpected(r.error());
  if (auto r = m_fibres.init(); !r) return std::unexpected(r.error());
  if (auto r = m_points.init(); !r) return std::unexpected(r.error());
  if (auto r = m_region.init(); !r) return std::unexpected(r.error());
  if (auto r = m_text.init(); !r) return std::unexpected(r.error());
  m_paper_size = m_paper.uniform("u_size");
  m_paper_seed = m_paper.uniform("u_seed");
  m_blit_texture = m_blit.uniform("u_texture");
  m_ink_view = m_ink.uniform("u_view");
  m_ink_margin = m_ink.uniform("u_aa_margin");
  m_rect_view = m_rect.uniform("u_view");

  glGenVertexArrays(1, &m_empty_vao);
  create_mesh_buffers(m_ink_buf);
  create_mesh_buffers(m_live_buf);
  create_mesh_buffers(m_ui_line_buf);

  glGenVertexArrays(1, &m_rect_vao);
  glGenBuffers(1, &m_rect_vbo);
  glBindVertexArray(m_rect_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m_rect_vbo);
  const GLsizei stride = sizeof(RectInstance);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(RectInstance, rect)));
  glVertexAttribDivisor(0, 1);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(RectInstance, shape)));
  glVertexAttribDivisor(1, 1);
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(RectInstance, fill)));
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(RectInstance, border)));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);

  if (const GLenum err = glGetError(); err != GL_NO_ERROR)
    return std::unexpected("GL error " + std::to_string(err) + " while creating the renderer's objects");
  m_ready = true;
  return {};
}

void Renderer::create_mesh_buffers(MeshBuffers& m) {
  glGenVertexArrays(1, &m.vao);
  glGenBuffers(1, &m.vbo);
  glGenBuffers(1, &m.ibo);
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  ink_attributes();
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);  // recorded in the VAO
  glBindVertexArray(0);
}

void Renderer::destroy_mesh_buffers(MeshBuffers& m) {
  if (m.vbo) glDeleteBuffers(1, &m.vbo);
  if (m.ibo) glDeleteBuffers(1, &m.ibo);
  if (m.vao) glDeleteVertexArrays(1, &m.vao);
  m = MeshBuffers{};
}

void Renderer::upload(MeshBuffers& m, const InkMesh& mesh, std::size_t vertex_from, std::size_t index_from) {
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  const std::size_t nv = mesh.vertices.size(), ni = mesh.indices.size();
  if (nv > m.vertex_capacity) {
    // Grow by half again so that appending strokes reallocates rarely.
    m.vertex_capacity = std::max<std::size_t>(nv + nv / 2, 1024);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m.vertex_capacity * sizeof(InkVertex)), nullptr, GL_DYNAMIC_DRAW);
    vertex_from = 0;
  }
  if (nv > vertex_from)
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(vertex_from * sizeof(InkVertex)),
                    GLsizeiptr((nv - vertex_from) * sizeof(InkVertex)), mesh.vertices.data() + vertex_from);
  if (ni > m.index_capacity) {
    m.index_capacity = std::max<std::size_t>(ni + ni / 2, 2048);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m.index_capacity * sizeof(std::uint32_t)), nullptr,
                 GL_DYNAMIC_DRAW);
    index_from = 0;
  }
  if (ni > index_from)
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, GLintptr(index_from * sizeof(std::uint32_t)),
                    GLsizeiptr((ni - index_from) * sizeof(std::uint32_t)), mesh.indices.data() + index_from);
  m.index_count = ni;
  glBindVertexArray(0);
}

void Renderer::draw_mesh(const MeshBuffers& m, glm::vec2 view, std::size_t first) {
  if (m.index_count <= first) return;
  glUseProgram(m_ink.id());
  glUniform2f(m_ink_view, view.x, view.y);
  glUniform1f(m_ink_margin, m_batch.ribbon_settings.aa_margin_px);
  glBindVertexArray(m.vao);
  glDrawElements(GL_TRIANGLES, GLsizei(m.index_count - first), GL_UNSIGNED_INT,
                 reinterpret_cast<void*>(first * sizeof(std::uint32_t)));
  glBindVertexArray(0);
}

void Renderer::ensure_paper(glm::ivec2 size, std::uint32_t seed, GLint target_fbo) {
  if (m_paper_tex && size == m_paper_size_px && seed == m_paper_seed_value) return;
  if (m_paper_fbo) glDeleteFramebuffers(1, &m_paper_fbo);
  if (m_paper_tex) glDeleteTextures(1, &m_paper_tex);
  glGenTextures(1, &m_paper_tex);
  glBindTexture(GL_TEXTURE_2D, m_paper_tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, size.x, size.y);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &m_paper_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_paper_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_paper_tex, 0);
  glViewport(0, 0, size.x, size.y);
  glDisable(GL_BLEND);
  glUseProgram(m_paper.id());
  glUniform2f(m_paper_size, float(size.x), float(size.y));
  glUniform1ui(m_paper_seed, seed);
  glBindVertexArray(m_empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
  m_paper_size_px = size;
  m_paper_seed_value = seed;
  m_stats.paper_rendered = true;
}

void Renderer::ensure_sheet(glm::ivec2 size) {
  if (m_sheet_tex && size == m_sheet_size_px) return;
  if (m_sheet_fbo) glDeleteFramebuffers(1, &m_sheet_fbo);
  if (m_sheet_tex) glDeleteTextures(1, &m_sheet_tex);
  if (m_sheet_depth) glDeleteRenderbuffers(1, &m_sheet_depth);
  m_sheet_depth = 0;
  if (m_frame_fbo) glDeleteFramebuffers(1, &m_frame_fbo);
  if (m_frame_tex) glDeleteTextures(1, &m_frame_tex);
  if (m_frame_depth) glDeleteRenderbuffers(1, &m_frame_depth);
  m_frame_fbo = m_frame_tex = m_frame_depth = 0;
  glGenTextures(1, &m_sheet_tex);
  glBindTexture(GL_TEXTURE_2D, m_sheet_tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, size.x, size.y);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &m_sheet_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_sheet_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_sheet_tex, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  m_sheet_size_px = size;
  m_sheet_valid = false;
}

void Renderer::copy_to(GLuint src_fbo, GLuint src_tex, GLint target_fbo) {
  // A same-size, same-format framebuffer blit is a plain copy on llvmpipe (several times
  // cheaper than sampling a texture over the screen); multisampled targets cannot take
  // a blit from a single-sampled one in ES 3.0, so they get a textured triangle.
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLE_BUFFERS, &samples);
  if (samples == 0 && m_blit_ok) {
    while (glGetError() != GL_NO_ERROR) {
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, src_fbo);
    glBlitFramebuffer(0, 0, m_paper_size_px.x, m_paper_size_px.y, 0, 0, m_paper_size_px.x, m_paper_size_px.y,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target_fbo));
    if (glGetError() == GL_NO_ERROR) return;
    m_blit_ok = false;  // e.g. a target format the blit cannot convert to: never try again
  }
  glDisable(GL_BLEND);
  glUseProgram(m_blit.id());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, src_tex);
  glUniform1i(m_blit_texture, 0);
  glBindVertexArray(m_empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
}

void Renderer::ensure_sheet_depth() {
  if (m_sheet_depth) return;
  glGenRenderbuffers(1, &m_sheet_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m_sheet_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, m_sheet_size_px.x, m_sheet_size_px.y);
  glBindFramebuffer(GL_FRAMEBUFFER, m_sheet_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_sheet_depth);
}

void Renderer::ensure_frame_target() {
  if (m_frame_fbo) return;
  // The sheet's formats (RGBA8 colour, DEPTH_COMPONENT24): ES 3.0 blits depth only between
  // identical formats, and the target's own depth (if any) need not be one.
  glGenTextures(1, &m_frame_tex);
  glBindTexture(GL_TEXTURE_2D, m_frame_tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, m_sheet_size_px.x, m_sheet_size_px.y);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenRenderbuffers(1, &m_frame_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, m_frame_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, m_sheet_size_px.x, m_sheet_size_px.y);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &m_frame_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, m_frame_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_frame_tex, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_frame_depth);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
}

void Renderer::copy_depth(GLuint src_fbo, GLuint dst_fbo) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, src_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, dst_fbo);
  glBlitFramebuffer(0, 0, m_sheet_size_px.x, m_sheet_size_px.y, 0, 0, m_sheet_size_px.x, m_sheet_size_px.y,
                    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
}

void Renderer::Scene::clear() {
  meshes.clear();
  ribbons.clear();
  points.clear();
}

void Renderer::split_scene(const draw::Frame& in) {
  m_still.clear();
  m_moving.clear();
  if (!in.camera) return;
  // The first entry of a repeated id, as the passes draw it (they count the duplicates).
  m_seen.clear();
  for (const draw::MeshItem& m : in.meshes)
    if (m.mesh && !m.mesh->empty() && m_seen.insert(m.id).second) (m.moving ? m_moving : m_still).meshes.push_back(m);
  m_seen.clear();
  for (const draw::RibbonSet& r : in.ribbons)
    if (!r.strokes.empty() && m_seen.insert(r.id).second) (r.moving ? m_moving : m_still).ribbons.push_back(r);
  m_seen.clear();
  for (const draw::PointSet& p : in.points)
    if (!p.points.empty() && m_seen.insert(p.id).second) (p.moving ? m_moving : m_still).points.push_back(p);
}

namespace {

template <class T>
void put(std::vector<std::byte>& key, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  const auto* p = reinterpret_cast<const std::byte*>(&value);
  key.insert(key.end(), p, p + sizeof(T));
}

// The sheet key below lists every member of the item kinds and of the material. These
// mirror them, so that a new member (which changes the size, as almost any does) fails the
// build here until it is keyed too.
struct KeyedMaterial {
  glm::vec4 color;
  bool highlighted;
  glm::vec4 window;
};
struct KeyedMeshItem {
  std::uint32_t id;
  std::uint64_t mesh_revision;
  const TriMesh* mesh;
  draw::Material material;
  glm::mat4 model;
  std::span<const glm::mat4> instances;
  bool moving;
};
struct KeyedRibbonSet {
  std::uint32_t id;
  std::uint64_t revision;
  std::span<const synth::Stroke3D> strokes;
  glm::mat4 to_world;
  float depth;
  int layers;
  bool wrap, moving;
};
struct KeyedPointSet {
  std::uint32_t id;
  std::uint64_t revision;
  std::span<const draw::Point> points;
  glm::mat4 to_world;
  bool moving;
};
static_assert(sizeof(draw::Material) == sizeof(KeyedMaterial), "a new Material member must join the sheet key");
static_assert(sizeof(draw::MeshItem) == sizeof(KeyedMeshItem), "a new MeshItem member must join the sheet key");
static_assert(sizeof(draw::RibbonSet) == sizeof(KeyedRibbonSet), "a new RibbonSet member must join the sheet key");
static_assert(sizeof(draw::PointSet) == sizeof(KeyedPointSet), "a new PointSet member must join the sheet key");

}  // namespace

void Renderer::make_sheet_key(std::vector<std::byte>& key, const glm::mat4& view, const glm::mat4& projection,
                              bool movers) const {
  key.clear();
  put(key, std::uint8_t(movers));
  // Without still 3D items the camera does not matter: orbiting an empty scene keeps the sheet.
  if (m_still.empty()) return;
  put(key, view);
  put(key, projection);
  put(key, m_still.meshes.size());
  for (const draw::MeshItem& m : m_still.meshes) {
    put(key, m.id);
    put(key, m.mesh_revision);
    put(key, m.mesh);
    put(key, m.material.color);
    put(key, std::uint8_t(m.material.highlighted));
    put(key, m.material.window);
    put(key, m.model);
    put(key, m.instances.size());
    const auto* p = reinterpret_cast<const std::byte*>(m.instances.data());
    key.insert(key.end(), p, p + m.instances.size_bytes());  // clones streaming in change the picture too
  }
  put(key, m_still.ribbons.size());
  for (const draw::RibbonSet& r : m_still.ribbons) {
    put(key, r.id);
    put(key, r.revision);
    put(key, r.strokes.data());
    put(key, r.strokes.size());
    put(key, r.to_world);
    put(key, r.depth);
    put(key, r.layers);
    put(key, std::uint8_t(r.wrap));
  }
  put(key, m_still.points.size());
  for (const draw::PointSet& p : m_still.points) {
    put(key, p.id);
    put(key, p.revision);
    put(key, p.points.data());
    put(key, p.points.size());
    put(key, p.to_world);
  }
}

bool Renderer::draw_3d(const Scene& scene, const draw::Frame& in, bool save_opaque_depth) {
  const Camera& camera = *in.camera;
  const std::size_t motion_meshes = m_shapes.stats().motion_meshes;
  bool skipped_over_membranes = false;
  if (scene.ribbons.empty() && scene.points.empty()) {
    m_shapes.draw(scene.meshes, camera, m_camera_moved);
  } else {
    // ShapePass draws its opaque meshes then its transparent ones in one call; called once
    // per half (split by its own opacity rule), it draws exactly what one call draws, with
    // the ribbons and points between.
    m_opaque_scratch.assign(scene.meshes.begin(), scene.meshes.end());
    auto is_opaque = [](const draw::MeshItem& m) { return m.material.color.a >= 0.999f; };
    const auto opaque = std::size_t(
        std::stable_partition(m_opaque_scratch.begin(), m_opaque_scratch.end(), is_opaque) - m_opaque_scratch.begin());
    const std::span<const draw::MeshItem> all(m_opaque_scratch);
    if (opaque > 0) m_shapes.draw(all.first(opaque), camera, m_camera_moved);
    m_fibres.draw(scene.ribbons, camera, in.size);
    m_points.draw(scene.points, camera, in.size);
    if (opaque < all.size()) {
      const auto transparent = all.subspan(opaque);
      m_shapes.draw(transparent, camera, m_camera_moved);
      // Ribbons and points in front of a membrane: the membrane's depth, then them again,
      // now passing only where they lie in front of it and drawn over it, untinted. About a
      // third of the 3D pass on llvmpipe, so a moving camera goes without (they are tinted
      // for those frames) and the first still frame redraws with it.
      if (m_camera_moved) {
        skipped_over_membranes = true;
      } else {
        if (save_opaque_depth) copy_depth(m_sheet_fbo, m_frame_fbo);
        m_shapes.draw(transparent, camera, false, ShapePass::Mode::transparent_front_depth);
        m_fibres.draw(scene.ribbons, camera, in.size, true);
        m_points.draw(scene.points, camera, in.size, true);
        if (save_opaque_depth) copy_depth(m_frame_fbo, m_sheet_fbo);
      }
    }
  }
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  return skipped_over_membranes || m_shapes.stats().motion_meshes > motion_meshes;
}

void Renderer::sync_ui(const ui::DrawList& list) {
  if (&list == m_ui_list && list.revision == m_ui_revision) return;
  m_ui_list = &list;
  m_ui_revision = list.revision;

  std::vector<RectInstance> rects;
  rects.reserve(list.rects.size());
  for (const ui::DrawRect& r : list.rects)
    rects.push_back({{r.min.x, r.min.y, r.max.x, r.max.y}, {r.radius, r.border_width}, pack_rgba8(r.fill),
                     pack_rgba8(r.border)});
  glBindBuffer(GL_ARRAY_BUFFER, m_rect_vbo);
  if (rects.size() > m_rect_capacity) {
    m_rect_capacity = std::max<std::size_t>(rects.size() * 2, 64);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_rect_capacity * sizeof(RectInstance)), nullptr, GL_DYNAMIC_DRAW);
  }
  if (!rects.empty())
    glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(rects.size() * sizeof(RectInstance)), rects.data());
  m_rect_count = rects.size();

  m_scratch.clear();
  for (const ui::DrawPolyline& l : list.lines) {
    std::vector<glm::vec2> pts = l.points;
    if (l.closed && pts.size() > 2) pts.push_back(pts.front());
    append_ribbon(polyline_path(pts, l.width), pack_rgba8(l.color), m_batch.ribbon_settings, m_scratch);
  }
  upload(m_ui_line_buf, m_scratch, 0, 0);
}

void Renderer::draw(const draw::Frame& in) {
  m_stats = RenderStats{};
  m_shapes.reset_frame_stats();
  m_fibres.reset_frame_stats();
  m_points.reset_frame_stats();
  if (!m_ready || in.size.x < 1 || in.size.y < 1) return;
  GLint target = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &target);
  const glm::vec2 view{in.size};

  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

  ensure_paper(in.size, in.paper_seed, target);
  ensure_sheet(in.size);
  if (m_stats.paper_rendered) m_sheet_valid = false;
  m_shapes.sync(in.meshes);
  m_fibres.sync(in.ribbons);
  m_points.sync(in.points);
  split_scene(in);
  const bool movers = !m_moving.empty();

  // A camera change only counts as motion against an earlier 3D frame (the first picture
  // of a scene is a still one).
  const bool has_3d = !m_still.empty() || movers;
  glm::mat4 view_m{0.0f}, projection{0.0f};
  if (has_3d) {
    view_m = in.camera->view_matrix();
    projection = in.camera->projection_matrix();
  }
  m_camera_moved = has_3d && m_had_3d && (view_m != m_last_view || projection != m_last_projection);
  m_had_3d = has_3d;
  m_last_view = view_m;
  m_last_projection = projection;

  make_sheet_key(m_key_scratch, view_m, projection, movers);
  if (m_key_scratch != m_sheet_key) {
    m_sheet_valid = false;
    m_sheet_key.swap(m_key_scratch);
  } else if (m_sheet_in_motion) {
    m_sheet_valid = false;  // the camera has stopped: a picture drawn with motion shortcuts is redrawn in full
  }
  glViewport(0, 0, in.size.x, in.size.y);

  if (auto dirty = m_batch.sync(in.ink, view)) {
    upload(m_ink_buf, m_batch.mesh(), dirty->vertex_from, dirty->index_from);
    if (dirty->index_from < m_sheet_indices) m_sheet_valid = false;  // baked ink changed
  }
  m_stats.strokes_tessellated = m_batch.strokes_tessellated_last_sync();
  m_stats.ink_vertices = m_batch.mesh().vertices.size();
  m_stats.ink_triangles = m_batch.mesh().indices.size() / 3;
  if (!m_sheet_valid) {
    copy_to(m_paper_fbo, m_paper_tex, GLint(m_sheet_fbo));
    m_sheet_indices = 0;
    m_sheet_valid = true;
    m_stats.sheet_rebaked = true;
    m_sheet_in_motion = false;
    if (has_3d) {
      ensure_sheet_depth();
      if (movers) ensure_frame_target();
      glBindFramebuffer(GL_FRAMEBUFFER, m_sheet_fbo);
      glDepthMask(GL_TRUE);
      glClear(GL_DEPTH_BUFFER_BIT);
      if (!m_still.empty()) {
        // Only a picture drawn with motion shortcuts needs redrawing once the camera stops.
        m_sheet_in_motion = draw_3d(m_still, in, movers);
        m_stats.shapes_in_motion = m_sheet_in_motion;
        m_stats.shapes_rendered = true;
      }
    }
  }
  // Straight alpha for colour; alpha accumulates coverage so a read-back image is opaque.
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  if (!movers) {
    if (m_batch.mesh().indices.size() > m_sheet_indices) {
      glBindFramebuffer(GL_FRAMEBUFFER, m_sheet_fbo);
      glEnable(GL_BLEND);
      draw_mesh(m_ink_buf, view, m_sheet_indices);
      m_stats.triangles_baked = (m_batch.mesh().indices.size() - m_sheet_indices) / 3;
      m_sheet_indices = m_batch.mesh().indices.size();
    }
    copy_to(m_sheet_fbo, m_sheet_tex, target);
  } else {
    // The sheet (still scene, its opaque depth) into the frame target, the movers over it,
    // then the finished ink, which stays over the whole scene.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m_sheet_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m_frame_fbo);
    glBlitFramebuffer(0, 0, in.size.x, in.size.y, 0, 0, in.size.x, in.size.y,
                      GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, m_frame_fbo);
    draw_3d(m_moving, in, false);
    m_stats.movers_rendered = true;
    glEnable(GL_BLEND);
    draw_mesh(m_ink_buf, view);
    m_stats.ink_triangles_drawn = m_batch.mesh().indices.size() / 3;
    copy_to(m_frame_fbo, m_frame_tex, target);
  }
  glEnable(GL_BLEND);

  m_scratch.clear();
  for (const Stroke& s : in.live_ink)
    tessellate_stroke(s, view, m_batch.path_settings, m_batch.ribbon_settings, m_scratch);
  m_stats.live_vertices = m_scratch.vertices.size();
  if (!m_scratch.indices.empty()) {
    upload(m_live_buf, m_scratch, 0, 0);
    draw_mesh(m_live_buf, view);
  }

  m_region.draw(in.region.stamps, in.region.aspect, in.region.color, in.size, target);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  m_stats.region = m_region.stats();
  m_stats.shapes = m_shapes.stats();
  m_stats.fibres = m_fibres.stats();
  m_stats.points = m_points.stats();

  if (in.ui) {
    sync_ui(*in.ui);
    if (m_rect_count) {
      glUseProgram(m_rect.id());
      glUniform2f(m_rect_view, view.x, view.y);
      glBindVertexArray(m_rect_vao);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(m_rect_count));
      glBindVertexArray(0);
    }
    draw_mesh(m_ui_line_buf, view);
    m_text.draw(*in.ui, view);
  }
  glDisable(GL_BLEND);
  glUseProgram(0);
}

}  // namespace bs
