#include "render/shape_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <meshoptimizer.h>

#include "model/camera.hpp"
#include "sketch/stroke_ribbon.hpp"

namespace bs {
namespace {

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(glm::vec4 v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

// Area-weighted vertex normals (the cross product's length is twice the area), for meshes
// handed over without normals. Degenerate neighbourhoods get +Z rather than NaN.
std::vector<glm::vec3> area_weighted_normals(const TriMesh& mesh) {
  std::vector<glm::vec3> n(mesh.positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const glm::vec3 f = glm::cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
    if (!finite(f)) continue;
    n[a] += f;
    n[b] += f;
    n[c] += f;
  }
  for (glm::vec3& v : n) {
    const float l = glm::length(v);
    v = l > 0.0f && std::isfinite(l) ? v / l : glm::vec3(0, 0, 1);
  }
  return n;
}

}  // namespace

struct ShapePass::Layer {
  float key;
  std::uint32_t id;
  int pass;  // 0 back faces, 1 front faces
  const draw::MeshItem* shape;
  const void* gpu;
  const glm::mat4* model;  // s.model or one of s.instances
  std::uint32_t instance;  // 0: the shape itself, i + 1: instances[i] (sort tie-break)
};

ShapePass::~ShapePass() {
  for (auto& [id, g] : m_meshes) destroy(g);
}

std::expected<void, std::string> ShapePass::init() {
  if (m_ready) return {};
  auto p = GlProgram::build("shape.vert", "shape.frag");
  if (!p) return std::unexpected(p.error());
  m_program = std::move(*p);
  m_u_model_view = m_program.uniform("u_model_view");
  m_u_projection = m_program.uniform("u_projection");
  m_u_normal = m_program.uniform("u_normal_matrix");
  m_u_noise_frequency = m_program.uniform("u_noise_frequency");
  m_u_seed = m_program.uniform("u_seed");
  m_u_color = m_program.uniform("u_color");
  m_u_ink = m_program.uniform("u_ink");
  m_u_outline = m_program.uniform("u_outline_px");
  auto d = GlProgram::build("shape_depth.vert", "depth_only.frag");
  if (!d) return std::unexpected(d.error());
  m_depth_program = std::move(*d);
  m_u_depth_model_view = m_depth_program.uniform("u_model_view");
  m_u_depth_projection = m_depth_program.uniform("u_projection");
  m_u_window = m_program.uniform("u_window");
  m_ready = true;
  return {};
}

void ShapePass::reset_frame_stats() {
  m_stats = ShapePassStats{};
  m_stats.resident = m_meshes.size();
}

void ShapePass::destroy(GpuMesh& g) {
  if (g.vbo) glDeleteBuffers(1, &g.vbo);
  if (g.ibo) glDeleteBuffers(1, &g.ibo);
  if (g.vao) glDeleteVertexArrays(1, &g.vao);
  g.vao = g.vbo = g.ibo = 0;
}

void ShapePass::upload(GpuMesh& g, const TriMesh& mesh) {
  const std::size_t nv = mesh.positions.size();
  const std::size_t ni = mesh.indices.size() - mesh.indices.size() % 3;
  g.valid = false;
  g.index_count = 0;
  ++m_stats.uploads;
  if (ni == 0 || nv == 0 || ni > std::size_t(std::numeric_limits<GLsizei>::max())) return;
  for (std::size_t i = 0; i < ni; ++i)
    if (mesh.indices[i] >= nv) return;  // refused: would read past the vertex buffer

  std::vector<glm::vec3> computed;
  const std::vector<glm::vec3>* normals = &mesh.normals;
  if (mesh.normals.size() != nv) {
    computed = area_weighted_normals(mesh);
    normals = &computed;
  }
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  m_scratch.resize(nv * 6);
  for (std::size_t i = 0; i < nv; ++i) {
    const glm::vec3 p = mesh.positions[i], n = (*normals)[i];
    if (finite(p)) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    float* v = &m_scratch[i * 6];
    v[0] = p.x, v[1] = p.y, v[2] = p.z, v[3] = n.x, v[4] = n.y, v[5] = n.z;
  }
  if (!(lo.x <= hi.x)) return;  // no finite vertex
  g.center = 0.5f * (lo + hi);
  g.radius = 0.5f * glm::length(hi - lo);

  if (!g.vao) {
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glGenBuffers(1, &g.ibo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);  // recorded in the VAO
  } else {
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  }
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_scratch.size() * sizeof(float)), m_scratch.data(), GL_STATIC_DRAW);
  // The motion level of detail: the same vertices, a simplified index list after the full
  // one in the same buffer (see ShapeLook::motion_lod_*).
  std::vector<std::uint32_t> indices(mesh.indices.begin(), mesh.indices.begin() + std::ptrdiff_t(ni));
  g.lod_first = ni;
  g.lod_count = 0;
  if (ni / 3 >= look.motion_lod_min_triangles) {
    std::vector<std::uint32_t> lod(ni);
    const float error = look.motion_lod_error /
                        std::max(meshopt_simplifyScale(&mesh.positions[0].x, nv, sizeof(glm::vec3)), 1e-20f);
    const std::size_t target = std::size_t(double(ni) * look.motion_lod_fraction) / 3 * 3;
    lod.resize(meshopt_simplify(lod.data(), indices.data(), ni, &mesh.positions[0].x, nv, sizeof(glm::vec3), target,
                                error));
    if (!lod.empty() && lod.size() < ni) {
      g.lod_count = lod.size();
      indices.insert(indices.end(), lod.begin(), lod.end());
    }
  }
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  g.index_count = ni;
  g.valid = true;
  // A big mesh's staging copy is not kept between uploads.
  if (m_scratch.capacity() > (std::size_t(1) << 20)) std::vector<float>().swap(m_scratch);
}

void ShapePass::sync(std::span<const draw::MeshItem> items) {
  ++m_frame;
  for (const draw::MeshItem& s : items) {
    if (!s.mesh || s.mesh->empty()) continue;
    auto [it, inserted] = m_meshes.try_emplace(s.id);
    GpuMesh& g = it->second;
    if (!inserted && g.frame == m_frame) {
      ++m_stats.duplicates;
      continue;
    }
    g.frame = m_frame;
    if (inserted || g.revision != s.mesh_revision) {
      upload(g, *s.mesh);
      g.revision = s.mesh_revision;
    }
    if (!g.valid) ++m_stats.rejected;
  }
  for (auto it = m_meshes.begin(); it != m_meshes.end();) {
    if (it->second.frame != m_frame) {
      destroy(it->second);
      it = m_meshes.erase(it);
      ++m_stats.freed;
    } else {
      ++it;
    }
  }
  m_stats.resident = m_meshes.size();
}

void ShapePass::draw(std::span<const draw::MeshItem> items, const Camera& camera, bool camera_moving, Mode mode) {
  const bool depth_only = mode == Mode::transparent_front_depth;
  if (!m_ready) return;
  const glm::mat4 view = camera.view_matrix(), proj = camera.projection_matrix();
  const glm::vec3 eye = camera.eye();
  if (!finite(view) || !finite(proj) || !finite(eye)) return;
  // Frustum planes (Gribb-Hartmann) from the rows of proj * view, normalised: a sphere is
  // outside when it lies entirely on the negative side of one of them.
  const glm::mat4 pv = proj * view;
  std::array<glm::vec4, 6> planes;
  for (int i = 0; i < 3; ++i) {
    const glm::vec4 row_w{pv[0][3], pv[1][3], pv[2][3], pv[3][3]};
    const glm::vec4 row_i{pv[0][i], pv[1][i], pv[2][i], pv[3][i]};
    planes[std::size_t(2 * i)] = row_w + row_i;
    planes[std::size_t(2 * i + 1)] = row_w - row_i;
  }
  for (glm::vec4& p : planes) p /= std::max(glm::length(glm::vec3(p)), 1e-20f);

  std::vector<Layer> opaque, layers;
  std::vector<std::uint32_t> depth_ids;  // depth_only: ids already listed
  for (const draw::MeshItem& s : items) {
    if (!s.mesh || s.mesh->empty()) continue;
    auto it = m_meshes.find(s.id);
    if (it == m_meshes.end() || it->second.frame != m_frame) continue;
    GpuMesh& g = it->second;
    if (depth_only) {
      // Transparent shapes whose front surface hides what is behind it (a see-through
      // window lets it through: such a shape is left out). Drawn again after the colour
      // pass, so the frame's "drawn" marks are not used here.
      const glm::vec4& c = s.material.color;
      const glm::vec4& w = s.material.window;
      if (!(c.a > 0.0f && c.a < 0.999f) || (w.w > 0.0f && finite(w))) continue;
      if (std::find(depth_ids.begin(), depth_ids.end(), s.id) != depth_ids.end()) continue;
      depth_ids.push_back(s.id);
    } else {
      if (g.drawn == m_frame) continue;  // a repeated id: the first entry only (sync() counted it)
      g.drawn = m_frame;
    }
    if (!g.valid) continue;
    const float alpha = s.material.color.a;
    if (!std::isfinite(alpha)) continue;
    // The shape itself, then its instances (clones of a cell share its GPU mesh): each
    // placement is culled and sorted on its own.
    for (std::uint32_t k = 0; k <= s.instances.size(); ++k) {
      const glm::mat4& model = k == 0 ? s.model : s.instances[k - 1];
      if (!finite(model)) continue;
      const glm::vec3 c = glm::vec3(model * glm::vec4(g.center, 1.0f));
      const glm::mat3 m3(model);
      const float det = glm::determinant(m3);
      if (!(std::abs(det) > 1e-30f)) continue;  // a flattened shape shows nothing (and has no normal matrix)
      const float scale = std::max({glm::length(m3[0]), glm::length(m3[1]), glm::length(m3[2])});
      const float r = g.radius * scale;
      const float dist = glm::length(c - eye);
      bool outside = false;
      for (const glm::vec4& p : planes) outside = outside || glm::dot(glm::vec3(p), c) + p.w < -r;
      if (outside) {
        if (!depth_only) ++m_stats.culled;
        continue;
      }
      if (depth_only) {
        opaque.push_back({dist - r, s.id, 1, &s, &g, &model, k});  // front faces, front to back
      } else if (alpha >= 0.999f) {
        opaque.push_back({dist - r, s.id, 1, &s, &g, &model, k});
      } else if (alpha > 0.0f) {
        layers.push_back({dist + r, s.id, 0, &s, &g, &model, k});
        layers.push_back({dist - r, s.id, 1, &s, &g, &model, k});
      }
    }
  }
  std::sort(opaque.begin(), opaque.end(), [](const Layer& a, const Layer& b) {
    if (a.key != b.key) return a.key < b.key;
    return a.id != b.id ? a.id < b.id : a.instance < b.instance;
  });
  std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) {
    if (a.key != b.key) return a.key > b.key;
    if (a.id != b.id) return a.id < b.id;
    if (a.instance != b.instance) return a.instance < b.instance;
    return a.pass < b.pass;
  });
  if (opaque.empty() && layers.empty()) return;

  if (depth_only) {
    draw_depth(opaque, view, proj, camera_moving);
    return;
  }
  glUseProgram(m_program.id());
  glUniformMatrix4fv(m_u_projection, 1, GL_FALSE, &proj[0][0]);
  glUniform1f(m_u_noise_frequency, look.noise_frequency);
  glUniform1ui(m_u_seed, look.noise_seed);
  glUniform3f(m_u_ink, look.ink.r, look.ink.g, look.ink.b);

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  const void* last_uniforms = nullptr;
  auto draw_layer = [&](const Layer& l) {
    const draw::MeshItem& s = *l.shape;
    const draw::Material& mat = s.material;
    const GpuMesh& g = *static_cast<const GpuMesh*>(l.gpu);
    if (last_uniforms != l.model) {
      last_uniforms = l.model;
      const glm::mat4 mv = view * *l.model;
      const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(mv)));
      glUniformMatrix4fv(m_u_model_view, 1, GL_FALSE, &mv[0][0]);
      glUniformMatrix3fv(m_u_normal, 1, GL_FALSE, &nm[0][0]);
      glm::vec4 c = glm::clamp(mat.color, glm::vec4(0.0f), glm::vec4(1.0f));
      if (mat.highlighted) c = glm::vec4(glm::mix(glm::vec3(c), glm::vec3(1.0f), look.highlight_lift), c.a);
      const glm::vec4 d = linear_to_srgb(c);
      glUniform4f(m_u_color, d.r, d.g, d.b, c.a);
      glUniform1f(m_u_outline, mat.highlighted ? look.highlight_outline_px : look.outline_px);
      const bool window = mat.window.w > 0.0f && finite(mat.window);
      const glm::vec3 wc = window ? glm::vec3(view * glm::vec4(glm::vec3(mat.window), 1.0f)) : glm::vec3(0.0f);
      glUniform4f(m_u_window, wc.x, wc.y, wc.z, window ? mat.window.w : 0.0f);
    }
    glCullFace(l.pass == 0 ? GL_FRONT : GL_BACK);
    glBindVertexArray(g.vao);
    const bool lod = camera_moving && g.lod_count > 0;
    glDrawElements(GL_TRIANGLES, GLsizei(lod ? g.lod_count : g.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(lod ? g.lod_first * sizeof(std::uint32_t) : 0));
    ++m_stats.layers;
    if (l.pass == 1) {
      ++m_stats.shapes_drawn;
      m_stats.triangles += (lod ? g.lod_count : g.index_count) / 3;
      m_stats.motion_meshes += lod;
    }
  };
  glDepthMask(GL_TRUE);
  for (const Layer& l : opaque) draw_layer(l);
  glDepthMask(GL_FALSE);
  for (const Layer& l : layers) draw_layer(l);

  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

void ShapePass::draw_depth(std::span<const Layer> layers, const glm::mat4& view, const glm::mat4& proj,
                           bool camera_moving) {
  glUseProgram(m_depth_program.id());
  glUniformMatrix4fv(m_u_depth_projection, 1, GL_FALSE, &proj[0][0]);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glEnable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
  glCullFace(GL_BACK);
  for (const Layer& l : layers) {
    const GpuMesh& g = *static_cast<const GpuMesh*>(l.gpu);
    const glm::mat4 mv = view * *l.model;
    glUniformMatrix4fv(m_u_depth_model_view, 1, GL_FALSE, &mv[0][0]);
    glBindVertexArray(g.vao);
    const bool lod = camera_moving && g.lod_count > 0;
    glDrawElements(GL_TRIANGLES, GLsizei(lod ? g.lod_count : g.index_count), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(lod ? g.lod_first * sizeof(std::uint32_t) : 0));
  }
  glBindVertexArray(0);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glEnable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
}

}  // namespace bs
