// The Editor's distribution tools (paper 4.1 and 4.2): the texture tool that sketches a
// fibre exemplar and grows it into a 3D field with a dolly zoom, and the fill tool that
// picks a container, paints sub-shapes into it and fills it with their clones. Split from
// editor.cpp, which holds the tool state machine, modelling and undo.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "implicit/scalis_kernel.hpp"
#include "mesh/ray_cast.hpp"
#include "edit/editor.hpp"
#include "derive/fill_service.hpp"
#include "derive/geometry_service.hpp"

namespace bs {

namespace {

// Where the view ray through `pos` meets the plane, in plane coordinates.
std::optional<glm::vec2> to_plane(const Camera& cam, const PlaneFrame& plane, glm::vec2 pos) {
  const Ray ray = cam.ray_through(pos);
  const glm::vec3 n = plane.normal();
  const float denom = glm::dot(ray.direction, n);
  if (!(std::fabs(denom) > 1e-6f)) return std::nullopt;  // grazing: the plane is edge-on
  const float t = glm::dot(plane.origin - ray.origin, n) / denom;
  if (!(t > 0.0f) || !std::isfinite(t)) return std::nullopt;
  const glm::vec3 d = ray.origin + t * ray.direction - plane.origin;
  return glm::vec2{glm::dot(d, plane.x_axis), glm::dot(d, plane.y_axis)};
}

struct NamedColor {
  const char* name;
  glm::vec4 color;  // linear
};

// Exemplar palette, after the paper's figures: near-black ink, pink collagen, yellow
// elastin, thin grey reticular fibres, red muscle, pale blue nerve fibres.
constexpr std::array<NamedColor, 6> kPalette{{
    {"ink", {0.018f, 0.016f, 0.014f, 1.0f}},
    {"collagen", {0.80f, 0.35f, 0.42f, 1.0f}},
    {"elastin", {0.85f, 0.66f, 0.12f, 1.0f}},
    {"reticular", {0.35f, 0.33f, 0.32f, 1.0f}},
    {"muscle", {0.60f, 0.08f, 0.08f, 1.0f}},
    {"nerve", {0.35f, 0.55f, 0.80f, 1.0f}},
}};

}  // namespace

void Editor::open_texture_frame() {
  TextureFrame f;
  f.plane.origin = m_camera.target;
  f.plane.x_axis = m_camera.right();
  f.plane.y_axis = -m_camera.up();
  const float half = 0.5f * kTextureFrameSide * m_camera.world_per_view_height(m_camera.distance);
  f.min = glm::vec2(-half);
  f.max = glm::vec2(half);
  m_texture_frame = f;
  m_open_fibre = 0;
}

void Editor::apply_texture(const PointerEvent& e) {
  if (!m_texture_frame) open_texture_frame();  // after a synthesis the next stroke starts anew
  const TextureFrame& frame = *m_texture_frame;
  const float pressure = std::isfinite(e.pressure) ? std::clamp(e.pressure, 0.0f, 1.0f) : 1.0f;
  const StrokeSample sample{e.pos, pressure, e.time};
  switch (e.phase) {
    case PointerPhase::down: {
      // Only strokes that start in the frame belong to the exemplar; they may run past it.
      const auto uv = to_plane(m_camera, frame.plane, e.pos);
      if (!uv || uv->x < frame.min.x || uv->y < frame.min.y || uv->x > frame.max.x || uv->y > frame.max.y) return;
      Stroke s;
      s.color = m_texture_color;
      s.width = kTextureStrokeWidth;
      s.samples.push_back(sample);
      m_live[e.id] = std::move(s);
      return;
    }
    case PointerPhase::move:
      if (auto it = m_live.find(e.id); it != m_live.end()) it->second.samples.push_back(sample);
      return;
    case PointerPhase::cancel:
      m_live.erase(e.id);
      return;
    case PointerPhase::up:
      break;
  }
  auto it = m_live.find(e.id);
  if (it == m_live.end()) return;
  it->second.samples.push_back(sample);
  synth::ExemplarStroke ex;
  ex.color = m_texture_color;
  float pressure_sum = 0.0f;
  for (const StrokeSample& s : it->second.samples) {
    const auto uv = to_plane(m_camera, frame.plane, s.pos);
    if (!uv) continue;
    if (!ex.points.empty() && glm::length(*uv - ex.points.back()) <= 0.0f) continue;  // repeated sample
    ex.points.push_back(*uv);
    pressure_sum += s.pressure;
  }
  m_live.erase(it);
  if (ex.points.empty()) return;
  // The width the stroke was drawn with on screen, in world units at the frame's depth.
  const float depth = glm::dot(frame.plane.origin - m_camera.eye(), m_camera.forward());
  const float mean_pressure = pressure_sum / float(ex.points.size());
  ex.width = kTextureStrokeWidth * (0.5f + 0.5f * mean_pressure) * m_camera.world_per_view_height(depth);

  begin_edit();
  FibreField* field = nullptr;
  for (auto& f : m_doc.fibres)
    if (f.id == m_open_fibre && !f.synthesized) field = &f;
  if (!field) {
    FibreField f;
    f.id = m_doc.next_fibre_id++;
    f.plane = frame.plane;
    f.exemplar.frame_min = frame.min;
    f.exemplar.frame_max = frame.max;
    f.seed = f.id;
    m_doc.fibres.push_back(std::move(f));
    field = &m_doc.fibres.back();
    m_open_fibre = field->id;
  }
  field->exemplar.strokes.push_back(std::move(ex));
  ++field->revision;
  ++m_doc.revision;
  sync_derived();
}

bool Editor::set_texture_color(const std::string& value) {
  for (const NamedColor& c : kPalette)
    if (value == c.name) {
      m_texture_color = c.color;
      return true;
    }
  float rgb[3];
  const char* p = value.c_str();
  for (float& v : rgb) {
    char* end = nullptr;
    v = std::strtof(p, &end);
    if (end == p || !std::isfinite(v) || v < 0.0f || v > 1.0f) {
      log::warn("texture.color needs a palette name or \"r g b\" in [0, 1], got '" + value + "'");
      return false;
    }
    p = end;
  }
  m_texture_color = {rgb[0], rgb[1], rgb[2], 1.0f};
  return true;
}

bool Editor::synthesize_texture() {
  // The field of the open frame, else the latest one still being sketched.
  FibreField* field = nullptr;
  for (auto& f : m_doc.fibres)
    if (!f.synthesized) field = &f;
  for (auto& f : m_doc.fibres)
    if (!f.synthesized && f.id == m_open_fibre) field = &f;
  if (!field || field->exemplar.strokes.empty()) {
    log::warn("texture.synthesize: no exemplar is being sketched (pick the texture tool and draw in its frame)");
    return false;
  }
  begin_edit();
  field->synthesized = true;
  ++field->revision;
  ++m_doc.revision;
  sync_derived();
  m_texture_frame.reset();
  m_open_fibre = 0;
  // Dolly zoom (paper 6.2): the view angle widens while the camera moves in, keeping the
  // sketch plane the same size on screen, so the flat exemplar turns into depth.
  const float fov0 = m_camera.fov_y;
  m_dolly = Dolly{-1.0, fov0, std::max(fov0, kExploreFov), m_camera.distance * std::tan(0.5f * fov0)};
  return true;
}

void Editor::step_dolly(double now) {
  if (!m_dolly) return;
  if (m_dolly->start < 0.0) m_dolly->start = now;
  const double t = std::clamp((now - m_dolly->start) / kDollySeconds, 0.0, 1.0);
  const float s = float(t * t * (3.0 - 2.0 * t));  // smoothstep: eases in and out
  const float fov = m_dolly->fov0 + (m_dolly->fov1 - m_dolly->fov0) * s;
  m_camera.fov_y = fov;
  m_camera.distance = std::clamp(m_dolly->half_height / std::tan(0.5f * fov), Camera::kMinDistance, Camera::kMaxDistance);
  if (t >= 1.0) m_dolly.reset();
}

void Editor::apply_fill(const PointerEvent& e) {
  const bool selected =
      m_fill_container && std::any_of(m_doc.shapes.begin(), m_doc.shapes.end(),
                                      [&](const Shape& s) { return s.id == m_fill_container; });
  if (selected) {
    m_brush.apply(e);  // sub-shapes are painted with the region brush, in the current category
    return;
  }
  m_fill_container = 0;
  m_fill_window = glm::vec4(0.0f);
  if (e.phase != PointerPhase::down) return;
  // A tap picks the nearest painted shape under the pen as the container, and opens a
  // see-through window in its wall there.
  const Ray ray = m_camera.ray_through(e.pos);
  float best = std::numeric_limits<float>::infinity();
  for (const Shape& shape : m_doc.shapes) {
    const Field* f = m_geometry->field(shape.id);
    if (!f || !f->has_positive()) continue;
    if (auto hit = ray_cast(*f, ray); hit && hit->t < best) {
      best = hit->t;
      m_fill_container = shape.id;
      const float depth = glm::dot(hit->point - m_camera.eye(), m_camera.forward());
      m_fill_window = glm::vec4(hit->point, kFillWindowRadius * m_camera.world_per_view_height(depth));
    }
  }
  if (m_fill_container) log::info("fill: container is shape " + std::to_string(m_fill_container));
}

bool Editor::run_fill() {
  const Field* container = m_fill_container ? m_geometry->field(m_fill_container) : nullptr;
  if (!container) {
    log::warn("fill.run: no container selected (pick the fill tool and tap a shape)");
    return false;
  }
  // The exemplar: every other shape whose centre lies inside the container.
  std::vector<std::uint32_t> elements;
  for (const Shape& shape : m_doc.shapes) {
    if (shape.id == m_fill_container) continue;
    glm::vec3 centre = shape.asset_offset;
    if (const Field* f = m_geometry->field(shape.id); f && f->has_positive()) centre = f->bounds().center();
    else if (shape.asset.empty()) continue;
    if (container->value(centre) > float(scalis::kIso)) elements.push_back(shape.id);
  }
  if (elements.empty()) {
    log::warn("fill.run: the container holds no sub-shape to clone (paint a few inside it first)");
    return false;
  }
  begin_edit();
  auto it = std::find_if(m_doc.fills.begin(), m_doc.fills.end(),
                         [&](const ContainerFill& f) { return f.container == m_fill_container; });
  if (it == m_doc.fills.end()) {
    ContainerFill f;
    f.id = m_doc.next_fill_id++;
    f.container = m_fill_container;
    f.seed = f.id;
    m_doc.fills.push_back(std::move(f));
    it = m_doc.fills.end() - 1;
  }
  it->elements = std::move(elements);
  ++it->revision;
  ++m_doc.revision;
  sync_derived();
  return true;
}

}  // namespace bs
