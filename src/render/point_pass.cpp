#include "render/point_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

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

}  // namespace

PointPass::~PointPass() {
  for (auto& [id, g] : m_sets) destroy(g);
}

std::expected<void, std::string> PointPass::init() {
  if (m_ready) return {};
  auto p = GlProgram::build("point.vert", "point.frag");
  if (!p) return std::unexpected(p.error());
  m_program = std::move(*p);
  m_u_model_view = m_program.uniform("u_model_view");
  m_u_projection = m_program.uniform("u_projection");
  m_u_px_per_unit = m_program.uniform("u_px_per_unit");
  m_u_min_radius_px = m_program.uniform("u_min_radius_px");
  m_ready = true;
  return {};
}

void PointPass::reset_frame_stats() {
  m_stats = PointPassStats{};
  m_stats.resident = m_sets.size();
}

void PointPass::destroy(GpuSet& g) {
  if (g.vbo) glDeleteBuffers(1, &g.vbo);
  if (g.vao) glDeleteVertexArrays(1, &g.vao);
  g.vao = g.vbo = 0;
  g.count = 0;
}

void PointPass::upload(GpuSet& g, std::span<const draw::Point> points) {
  ++m_stats.uploads;
  m_scratch.clear();
  m_scratch.reserve(points.size());
  for (const draw::Point& p : points) {
    if (!finite(p.position) || !finite(p.color) || !std::isfinite(p.size) || !(p.size > 0.0f) ||
        m_scratch.size() >= std::size_t(std::numeric_limits<GLsizei>::max())) {
      ++m_stats.skipped_points;
      continue;
    }
    const glm::vec4 srgb = linear_to_srgb(glm::clamp(p.color, glm::vec4(0.0f), glm::vec4(1.0f)));
    m_scratch.push_back({{p.position.x, p.position.y, p.position.z}, pack_rgba8(srgb), p.size});
  }
  g.count = m_scratch.size();
  if (m_scratch.empty()) {
    destroy(g);
    return;
  }
  if (!g.vao) {
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    const GLsizei stride = sizeof(Instance);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Instance, position)));
    glVertexAttribDivisor(0, 1);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Instance, color)));
    glVertexAttribDivisor(1, 1);
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Instance, size)));
    glVertexAttribDivisor(2, 1);
  } else {
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  }
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_scratch.size() * sizeof(Instance)), m_scratch.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  // A big set's staging copy is not kept between uploads.
  if (m_scratch.capacity() > (std::size_t(1) << 16)) std::vector<Instance>().swap(m_scratch);
}

void PointPass::sync(std::span<const draw::PointSet> sets) {
  ++m_frame;
  for (const draw::PointSet& s : sets) {
    if (s.points.empty()) continue;
    auto [it, inserted] = m_sets.try_emplace(s.id);
    GpuSet& g = it->second;
    if (!inserted && g.frame == m_frame) {
      ++m_stats.duplicates;
      continue;
    }
    g.frame = m_frame;
    if (inserted || g.revision != s.revision) {
      upload(g, s.points);
      g.revision = s.revision;
    }
  }
  for (auto it = m_sets.begin(); it != m_sets.end();) {
    if (it->second.frame != m_frame) {
      destroy(it->second);
      it = m_sets.erase(it);
      ++m_stats.freed;
    } else {
      ++it;
    }
  }
  m_stats.resident = m_sets.size();
}

void PointPass::draw(std::span<const draw::PointSet> sets, const Camera& camera, glm::ivec2 view_px, bool again) {
  if (!m_ready || sets.empty() || view_px.y < 1) return;
  const glm::mat4 view = camera.view_matrix(), proj = camera.projection_matrix();
  if (!finite(view) || !finite(proj)) return;

  bool state_set = false;
  for (const draw::PointSet& s : sets) {
    if (s.points.empty()) continue;
    auto it = m_sets.find(s.id);
    if (it == m_sets.end() || it->second.frame != m_frame) continue;
    GpuSet& g = it->second;
    if (again) {
      if (g.redrawn == m_frame) continue;
      g.redrawn = m_frame;
    } else {
      if (g.drawn == m_frame) continue;  // a repeated id: the first entry only (sync() counted it)
      g.drawn = m_frame;
    }
    if (!g.vao || g.count == 0) continue;  // every point refused at upload
    if (!finite(s.to_world) || !(std::abs(glm::determinant(glm::mat3(s.to_world))) > 1e-30f)) {
      if (!again) ++m_stats.skipped_sets;
      continue;
    }
    const glm::mat4 mv = view * s.to_world;
    if (!state_set) {
      state_set = true;
      glUseProgram(m_program.id());
      glUniformMatrix4fv(m_u_projection, 1, GL_FALSE, &proj[0][0]);
      glUniform1f(m_u_px_per_unit, 0.5f * float(view_px.y) * proj[1][1]);
      glUniform1f(m_u_min_radius_px, std::max(look.min_radius_px, 0.05f));
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_FALSE);
      glDisable(GL_CULL_FACE);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    glUniformMatrix4fv(m_u_model_view, 1, GL_FALSE, &mv[0][0]);
    glBindVertexArray(g.vao);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(g.count));
    if (again) continue;  // counted by the first draw
    ++m_stats.sets_drawn;
    m_stats.points_drawn += g.count;
  }
  if (!state_set) return;
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace bs
