#include "render/fibre_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <glm/geometric.hpp>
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

// As synth/depth_lift.cpp: x mod m in [0, m).
double pos_mod(double x, double m) {
  double r = std::fmod(x, m);
  if (r < 0.0) r += m;
  if (r >= m) r = 0.0;
  return r;
}

bool drawable_period(float h, int layers) { return std::isfinite(h) && h > 0.0f && layers >= 1; }

// More copies than this are a caller's mistake (each costs the whole field's vertices):
// drawn as this many.
constexpr int kMaxLayers = 64;
// Polylines are simplified at upload to within this many ribbon widths (see simplify).
constexpr float kSimplifyWidths = 0.15f;

}  // namespace

float fibre_copy_shift(float center_z, int copy, float camera_z, float h, int layers, bool wrap) {
  if (!wrap || !drawable_period(h, layers) || !std::isfinite(center_z) || !std::isfinite(camera_z)) return 0.0f;
  const double w0 = std::max(double(camera_z), 0.0);
  const int k = std::clamp(copy, 0, layers - 1);
  const double copy_z = w0 + pos_mod(double(center_z) - w0, double(h)) + double(k) * double(h);
  return float(copy_z - double(center_z));
}

namespace {
glm::vec3 box_center(const std::vector<glm::vec3>& points) {
  if (points.empty()) return glm::vec3(0.0f);
  glm::vec3 lo = points.front(), hi = lo;
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return 0.5f * (lo + hi);
}
// Douglas-Peucker: the points of `pts` needed to stay within `tol` of the polyline. The
// vertex work of llvmpipe's (single-threaded) geometry stage is the fibre pass's main cost,
// and a synthesized fibre carries every sample of the pen that drew its exemplar: a
// tolerance of a fraction of the ribbon's width removes most of them with no visible change.
void simplify(const std::vector<glm::vec3>& pts, float tol, std::vector<glm::vec3>& out) {
  out.clear();
  if (pts.size() <= 2) {
    out = pts;
    return;
  }
  std::vector<char> keep(pts.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> todo{{0, pts.size() - 1}};
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    const glm::vec3 ab = pts[b] - pts[a];
    const float len2 = glm::dot(ab, ab);
    float worst = -1.0f;
    std::size_t at = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const glm::vec3 ap = pts[i] - pts[a];
      const float t = len2 > 0.0f ? std::clamp(glm::dot(ap, ab) / len2, 0.0f, 1.0f) : 0.0f;
      const float d = glm::length(ap - t * ab);
      if (d > worst) worst = d, at = i;
    }
    if (worst > tol) {
      keep[at] = 1;
      if (at - a > 1) todo.push_back({a, at});
      if (b - at > 1) todo.push_back({at, b});
    }
  }
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (keep[i]) out.push_back(pts[i]);
}

// RGB (display-encoded) to hue, saturation, lightness, each in [0, 1]: done once per stroke
// here, so the vertex shader only lightens and converts back.
glm::vec3 rgb_to_hsl(glm::vec3 c) {
  const float mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
  const float l = 0.5f * (mx + mn), d = mx - mn;
  if (d < 1e-6f) return {0.0f, 0.0f, l};
  const float sat = std::min(d / std::max(1.0f - std::abs(2.0f * l - 1.0f), 1e-6f), 1.0f);
  float h;
  if (mx == c.r)
    h = std::fmod((c.g - c.b) / d + 6.0f, 6.0f);
  else if (mx == c.g)
    h = (c.b - c.r) / d + 2.0f;
  else
    h = (c.r - c.g) / d + 4.0f;
  return {h / 6.0f, sat, l};
}

}  // namespace

glm::vec3 fibre_stroke_center(const synth::Stroke3D& stroke) { return box_center(stroke.points); }

FibrePass::~FibrePass() {
  for (auto& [id, g] : m_fields) destroy(g);
}

std::expected<void, std::string> FibrePass::init() {
  if (m_ready) return {};
  auto p = GlProgram::build("fibre.vert", "fibre.frag");
  if (!p) return std::unexpected(p.error());
  m_program = std::move(*p);
  m_u.model_view = m_program.uniform("u_model_view");
  m_u.projection = m_program.uniform("u_projection");
  m_u.px_per_unit = m_program.uniform("u_px_per_unit");
  m_u.period = m_program.uniform("u_period");
  m_u.layers = m_program.uniform("u_layers");
  m_u.wrap = m_program.uniform("u_wrap");
  m_u.w0_frac = m_program.uniform("u_w0_frac");
  m_u.camera_rel = m_program.uniform("u_camera_rel");
  m_u.gap = m_program.uniform("u_gap");
  m_u.near_ink = m_program.uniform("u_near_ink");
  m_u.far_ink = m_program.uniform("u_far_ink");
  m_u.full_within = m_program.uniform("u_full_within");
  m_u.far_opacity = m_program.uniform("u_far_opacity");
  m_u.far_width = m_program.uniform("u_far_width");
  m_u.lighten_power = m_program.uniform("u_lighten_power");
  m_u.near_fade = m_program.uniform("u_near_fade");
  m_u.core = m_program.uniform("u_core");
  m_u.min_half_px = m_program.uniform("u_min_half_px");
  m_ready = true;
  return {};
}

void FibrePass::reset_frame_stats() {
  m_stats = FibrePassStats{};
  m_stats.resident = m_fields.size();
}

void FibrePass::destroy(GpuField& g) {
  if (g.vbo) glDeleteBuffers(1, &g.vbo);
  if (g.ibo) glDeleteBuffers(1, &g.ibo);
  if (g.vao) glDeleteVertexArrays(1, &g.vao);
  g.vao = g.vbo = g.ibo = 0;
}

void FibrePass::upload(GpuField& g, std::span<const synth::Stroke3D> strokes) {
  ++m_stats.uploads;
  m_vertices.clear();
  m_indices.clear();
  std::vector<glm::vec3> raw, pts;
  g.strokes = 0;
  for (const synth::Stroke3D& s : strokes) {
    // Consecutive repeats carry no direction: dropped. A stroke with a non-finite value
    // is dropped whole (a hole in it would look like two strokes).
    raw.clear();
    bool ok = std::isfinite(s.width) && s.width > 0.0f && finite(s.color);
    for (const glm::vec3& p : s.points) {
      if (!finite(p)) ok = false;
      if (!ok) break;
      if (raw.empty() || p != raw.back()) raw.push_back(p);
    }
    if (ok) simplify(raw, kSimplifyWidths * s.width, pts);
    // A dot (a tap in the exemplar: one distinct point) is a ribbon of length zero: its two
    // round caps make a disc of the stroke's width, facing the camera.
    if (ok && pts.size() == 1) pts.push_back(pts.front());
    if (!ok || pts.empty()) {
      ++m_stats.skipped_strokes;
      continue;
    }
    const std::size_t base = m_vertices.size();
    if (base + 2 * pts.size() + 4 > std::size_t(std::numeric_limits<std::uint32_t>::max())) {
      ++m_stats.skipped_strokes;
      continue;
    }
    const glm::vec3 c = box_center(raw);  // fibre_stroke_center (repeats dropped: same box)
    const glm::vec4 srgb = linear_to_srgb(glm::clamp(s.color, glm::vec4(0.0f), glm::vec4(1.0f)));
    const std::uint32_t color = pack_rgba8(glm::vec4(rgb_to_hsl(glm::vec3(srgb)), srgb.a));
    const std::size_t n = pts.size();
    auto push = [&](std::size_t i, float end) {
      const glm::vec3 d = pts[std::min(i + 1, n - 1)] - pts[i == 0 ? 0 : i - 1];
      const float l = glm::length(d);
      const glm::vec3 t = l > 0.0f && std::isfinite(l) ? d / l : glm::vec3(1, 0, 0);
      for (float side : {-1.0f, 1.0f})
        m_vertices.push_back({{pts[i].x, pts[i].y, pts[i].z}, {t.x, t.y, t.z}, {c.x, c.y, c.z},
                              side * 0.5f * s.width, end, color});
    };
    auto quad = [&](std::size_t a, std::size_t b) {  // vertex pairs a and b
      const auto i = std::uint32_t(a), j = std::uint32_t(b);
      m_indices.insert(m_indices.end(), {i, i + 1, j, j, i + 1, j + 1});
    };
    // Pairs: the first cap's outer edge, the n points, the last cap's outer edge.
    push(0, -1.0f);
    for (std::size_t i = 0; i < n; ++i) push(i, 0.0f);
    push(n - 1, 1.0f);
    for (std::size_t k = 0; k + 1 < n + 2; ++k) quad(base + 2 * k, base + 2 * k + 2);
    ++g.strokes;
  }
  g.index_count = m_indices.size();
  if (m_indices.empty()) {
    destroy(g);
    return;
  }
  if (!g.vao) {
    glGenVertexArrays(1, &g.vao);
    glGenBuffers(1, &g.vbo);
    glGenBuffers(1, &g.ibo);
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
    const GLsizei stride = sizeof(Vertex);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, tangent)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, center)));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, side_half_width)));
    glEnableVertexAttribArray(5);
    glVertexAttribPointer(5, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, end)));
    glEnableVertexAttribArray(4);
    glVertexAttribPointer(4, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(Vertex, color)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);  // recorded in the VAO
  } else {
    glBindVertexArray(g.vao);
    glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  }
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(m_vertices.size() * sizeof(Vertex)), m_vertices.data(), GL_STATIC_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(m_indices.size() * sizeof(std::uint32_t)), m_indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);
  // A big field's staging copy is not kept between uploads.
  if (m_vertices.capacity() > (std::size_t(1) << 16)) {
    std::vector<Vertex>().swap(m_vertices);
    std::vector<std::uint32_t>().swap(m_indices);
  }
}

void FibrePass::sync(std::span<const draw::RibbonSet> fields) {
  ++m_frame;
  for (const draw::RibbonSet& f : fields) {
    if (f.strokes.empty()) continue;
    auto [it, inserted] = m_fields.try_emplace(f.id);
    GpuField& g = it->second;
    if (!inserted && g.frame == m_frame) {
      ++m_stats.duplicates;
      continue;
    }
    g.frame = m_frame;
    if (inserted || g.revision != f.revision) {
      upload(g, f.strokes);
      g.revision = f.revision;
    }
  }
  for (auto it = m_fields.begin(); it != m_fields.end();) {
    if (it->second.frame != m_frame) {
      destroy(it->second);
      it = m_fields.erase(it);
      ++m_stats.freed;
    } else {
      ++it;
    }
  }
  m_stats.resident = m_fields.size();
}

void FibrePass::draw(std::span<const draw::RibbonSet> fields, const Camera& camera, glm::ivec2 view_px, bool again) {
  if (!m_ready || fields.empty() || view_px.y < 1) return;
  const glm::mat4 view = camera.view_matrix(), proj = camera.projection_matrix();
  const glm::vec3 eye = camera.eye();
  if (!finite(view) || !finite(proj) || !finite(eye)) return;
  const glm::dmat4 dview(view);

  bool state_set = false;
  for (const draw::RibbonSet& f : fields) {
    if (f.strokes.empty()) continue;
    auto it = m_fields.find(f.id);
    if (it == m_fields.end() || it->second.frame != m_frame) continue;
    GpuField& g = it->second;
    if (again) {
      if (g.redrawn == m_frame) continue;
      g.redrawn = m_frame;
    } else {
      if (g.drawn == m_frame) continue;  // a repeated id: the first entry only (sync() counted it)
      g.drawn = m_frame;
    }
    if (!g.vao || g.index_count == 0) continue;  // every stroke refused at upload
    const glm::dmat4 to_world(f.to_world);
    const double det = glm::determinant(glm::dmat3(to_world));
    if (!finite(f.to_world) || !(std::abs(det) > 1e-30) ||
        (f.wrap && !drawable_period(f.depth, f.layers))) {
      ++m_stats.skipped_fields;
      continue;
    }
    const bool wrap = f.wrap;
    const int layers = wrap ? std::min(f.layers, kMaxLayers) : 1;
    const double h = wrap ? double(f.depth) : 1.0;
    // The eye in field coordinates (to_world is affine; its inverse, in double, also
    // serves a scaled frame).
    const glm::dvec4 eye_field = glm::inverse(to_world) * glm::dvec4(glm::dvec3(eye), 1.0);
    const double cam_z = eye_field.z;
    const double w0 = std::max(cam_z, 0.0);
    const double w0_frac = wrap ? pos_mod(w0, h) : 0.0;
    const double w0_whole = wrap ? w0 - w0_frac : 0.0;  // a multiple of h
    glm::dmat4 shift(1.0);
    shift[3][2] = w0_whole;
    const glm::mat4 mv(dview * to_world * shift);
    if (!finite(mv) || !std::isfinite(cam_z)) {
      ++m_stats.skipped_fields;
      continue;
    }

    if (!state_set) {
      state_set = true;
      glUseProgram(m_program.id());
      glUniformMatrix4fv(m_u.projection, 1, GL_FALSE, &proj[0][0]);
      glUniform1f(m_u.px_per_unit, 0.5f * float(view_px.y) * proj[1][1]);
      glUniform3f(m_u.near_ink, look.near_ink.r, look.near_ink.g, look.near_ink.b);
      glUniform3f(m_u.far_ink, look.far_ink.r, look.far_ink.g, look.far_ink.b);
      // smoothstep needs edge0 < edge1: the far end is at least one period away.
      glUniform1f(m_u.full_within, std::clamp(look.full_within, 0.0f, 0.99f));
      glUniform1f(m_u.far_opacity, std::clamp(look.far_opacity, 0.0f, 1.0f));
      glUniform1f(m_u.far_width, std::clamp(look.far_width, 0.0f, 1.0f));
      glUniform1f(m_u.lighten_power, std::max(look.lighten_power, 1e-3f));
      glUniform1f(m_u.near_fade, std::max(look.near_fade, 1e-6f));
      glUniform1f(m_u.core, std::clamp(look.core, 0.0f, 0.99f));
      glUniform1f(m_u.min_half_px, std::max(look.min_half_px, 0.05f));
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_FALSE);
      glDisable(GL_CULL_FACE);
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    }
    glUniformMatrix4fv(m_u.model_view, 1, GL_FALSE, &mv[0][0]);
    glUniform1f(m_u.period, float(h));
    glUniform1i(m_u.layers, layers);
    glUniform1i(m_u.wrap, wrap ? 1 : 0);
    glUniform1f(m_u.w0_frac, float(w0_frac));
    glUniform1f(m_u.camera_rel, float(cam_z - w0_whole));
    glUniform1f(m_u.gap, float(std::max(0.0, -cam_z)));
    glBindVertexArray(g.vao);
    glDrawElementsInstanced(GL_TRIANGLES, GLsizei(g.index_count), GL_UNSIGNED_INT, nullptr, GLsizei(layers));
    if (again) continue;  // counted by the first draw
    ++m_stats.fields_drawn;
    m_stats.strokes_drawn += g.strokes;
    m_stats.instances += g.strokes * std::size_t(layers);
    m_stats.layers += std::size_t(layers);
  }
  if (!state_set) return;
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
}

}  // namespace bs
