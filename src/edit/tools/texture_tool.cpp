#include "edit/tools/texture_tool.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "core/log.hpp"
#include "edit/edit_context.hpp"

namespace bs {

namespace {

// Exemplar palette, after the paper's figures: near-black ink, pink collagen, yellow
// elastin, thin grey reticular fibres, red muscle, pale blue nerve fibres.
constexpr std::array<std::string_view, 6> kPaletteNames{"ink", "collagen", "elastin", "reticular", "muscle", "nerve"};
constexpr std::array<glm::vec4, 6> kPaletteColors{{
    {0.018f, 0.016f, 0.014f, 1.0f},
    {0.80f, 0.35f, 0.42f, 1.0f},
    {0.85f, 0.66f, 0.12f, 1.0f},
    {0.35f, 0.33f, 0.32f, 1.0f},
    {0.60f, 0.08f, 0.08f, 1.0f},
    {0.35f, 0.55f, 0.80f, 1.0f},
}};

using A = ActionArity;
using K = ActionValueKind;
constexpr std::array kActions = {
    ActionInfo{"texture.color", A::required, K::color, kPaletteNames, -1e308, false,
               "Colour of the next exemplar strokes: a palette name (ink, collagen, elastin, reticular, muscle, nerve) or "
               "\"r g b\", linear, each in [0, 1]."},
    ActionInfo{"texture.synthesize", A::none, K::none, {}, -1e308, false,
               "Grows the exemplar being sketched into an endless 3D field of fibres (2D synthesis, 3D lift, layers in "
               "depth) and dolly-zooms from the sketching view into it."},
    ActionInfo{"texture.k", A::required, K::number, {}, 1.0, false,
               "Sets k, the size of the synthesis domain in exemplar frames along each side (default 4), of the latest "
               "fibre field."},
};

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

// The frame as four thin grey strokes in its plane, drawn like an exemplar (once, flat), so
// the person sees where the exemplar goes.
std::vector<synth::Stroke3D> frame_outline(const TextureFrame& f) {
  const glm::vec2 c[4] = {f.min, {f.max.x, f.min.y}, f.max, {f.min.x, f.max.y}};
  const float width = 0.004f * (f.max.x - f.min.x);
  std::vector<synth::Stroke3D> out;
  for (int i = 0; i < 4; ++i) {
    synth::Stroke3D s;
    s.points = {{c[i], 0.0f}, {c[(i + 1) % 4], 0.0f}};
    s.color = {0.25f, 0.25f, 0.25f, 0.8f};
    s.width = width;
    out.push_back(std::move(s));
  }
  return out;
}

// A revision for the outline's upload: changes whenever the frame does.
std::uint64_t bits_of(const TextureFrame& f) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* p = reinterpret_cast<const unsigned char*>(&f);
  for (std::size_t i = 0; i < sizeof f; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace

std::span<const ActionInfo> TextureTool::actions() { return kActions; }

void TextureTool::select(EditContext& ctx) {
  m_selected = true;
  open_frame(ctx);
}

void TextureTool::deselect(EditContext&) {
  m_selected = false;
  m_frame.reset();
  m_open_field = 0;
  m_live.clear();
}

void TextureTool::open_frame(const EditContext& ctx) {
  const Camera& cam = ctx.camera();
  TextureFrame f;
  f.plane.origin = cam.target;
  f.plane.x_axis = cam.right();
  f.plane.y_axis = -cam.up();
  const float half = 0.5f * kFrameSide * cam.world_per_view_height(cam.distance);
  f.min = glm::vec2(-half);
  f.max = glm::vec2(half);
  m_frame = f;
  m_open_field = 0;
}

void TextureTool::pointer(EditContext& ctx, const PointerEvent& e) {
  if (!m_frame) open_frame(ctx);  // after a synthesis the next stroke starts anew
  const TextureFrame frame = *m_frame;
  const Camera& cam = ctx.camera();
  const float pressure = std::isfinite(e.pressure) ? std::clamp(e.pressure, 0.0f, 1.0f) : 1.0f;
  const StrokeSample sample{e.pos, pressure, e.time};
  switch (e.phase) {
    case PointerPhase::down: {
      // Only strokes that start in the frame belong to the exemplar; they may run past it.
      const auto uv = to_plane(cam, frame.plane, e.pos);
      if (!uv || uv->x < frame.min.x || uv->y < frame.min.y || uv->x > frame.max.x || uv->y > frame.max.y) return;
      Stroke s;
      s.color = m_color;
      s.width = kStrokeWidth;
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
  ex.color = m_color;
  float pressure_sum = 0.0f;
  for (const StrokeSample& s : it->second.samples) {
    const auto uv = to_plane(cam, frame.plane, s.pos);
    if (!uv) continue;
    if (!ex.points.empty() && glm::length(*uv - ex.points.back()) <= 0.0f) continue;  // repeated sample
    ex.points.push_back(*uv);
    pressure_sum += s.pressure;
  }
  m_live.erase(it);
  if (ex.points.empty()) return;
  // The width the stroke was drawn with on screen, in world units at the frame's depth.
  const float depth = glm::dot(frame.plane.origin - cam.eye(), cam.forward());
  const float mean_pressure = pressure_sum / float(ex.points.size());
  ex.width = kStrokeWidth * (0.5f + 0.5f * mean_pressure) * cam.world_per_view_height(depth);

  std::uint32_t field_id = m_open_field;
  ctx.change([&](Document& d) {
    FibreField* field = nullptr;
    for (auto& f : d.fibres)
      if (f.id == m_open_field && !f.synthesized) field = &f;
    if (!field) {
      FibreField f;
      f.id = d.next_fibre_id++;
      f.plane = frame.plane;
      f.exemplar.frame_min = frame.min;
      f.exemplar.frame_max = frame.max;
      f.seed = f.id;
      d.fibres.push_back(std::move(f));
      field = &d.fibres.back();
    }
    field->exemplar.strokes.push_back(std::move(ex));
    field_id = field->id;
  });
  m_open_field = field_id;
}

bool TextureTool::action(EditContext& ctx, std::string_view name, const ActionValue& value) {
  if (name == "texture.synthesize") return synthesize(ctx);
  if (name == "texture.color") return set_color(value);
  if (name == "texture.k") return set_k(ctx, value.number);
  return false;
}

bool TextureTool::set_color(const ActionValue& value) {
  if (value.color_is_rgb) {
    m_color = {value.color, 1.0f};
    return true;
  }
  for (std::size_t i = 0; i < kPaletteNames.size(); ++i)
    if (value.text == kPaletteNames[i]) {
      m_color = kPaletteColors[i];
      return true;
    }
  return false;  // the registry only lets palette names and "r g b" through
}

bool TextureTool::set_k(EditContext& ctx, double k) {
  if (ctx.document().fibres.empty()) {
    log::warn("texture.k: there is no fibre field yet");
    return false;
  }
  ctx.change([&](Document& d) { d.fibres.back().k = float(std::fmin(k, 64.0)); });  // synthesis clamps to 64 too
  return true;
}

bool TextureTool::synthesize(EditContext& ctx) {
  // The field of the open frame, else the latest one still being sketched.
  const FibreField* field = nullptr;
  for (const auto& f : ctx.document().fibres)
    if (!f.synthesized) field = &f;
  for (const auto& f : ctx.document().fibres)
    if (!f.synthesized && f.id == m_open_field) field = &f;
  if (!field || field->exemplar.strokes.empty()) {
    log::warn("texture.synthesize: no exemplar is being sketched (pick the texture tool and draw in its frame)");
    return false;
  }
  const std::uint32_t id = field->id;
  ctx.change([&](Document& d) {
    for (auto& f : d.fibres)
      if (f.id == id) f.synthesized = true;
  });
  m_frame.reset();
  m_open_field = 0;
  // Dolly zoom (paper 6.2): the view angle widens while the camera moves in, keeping the
  // sketch plane the same size on screen, so the flat exemplar turns into depth.
  const Camera& cam = ctx.camera();
  const float fov0 = cam.fov_y;
  m_dolly = Dolly{-1.0, fov0, std::max(fov0, kExploreFov), cam.distance * std::tan(0.5f * fov0)};
  return true;
}

void TextureTool::step(EditContext& ctx, double now, double) {
  if (!m_dolly) return;
  if (m_dolly->start < 0.0) m_dolly->start = now;
  const double t = std::clamp((now - m_dolly->start) / kDollySeconds, 0.0, 1.0);
  const float s = float(t * t * (3.0 - 2.0 * t));  // smoothstep: eases in and out
  const float fov = m_dolly->fov0 + (m_dolly->fov1 - m_dolly->fov0) * s;
  Camera& cam = ctx.edit_camera();
  cam.fov_y = fov;
  cam.distance = std::clamp(m_dolly->half_height / std::tan(0.5f * fov), Camera::kMinDistance, Camera::kMaxDistance);
  if (t >= 1.0) m_dolly.reset();
}

void TextureTool::overlay(const EditContext&, ToolOverlay& out) const {
  for (const auto& [id, s] : m_live) out.live_ink.push_back(s);
  if (!m_frame) return;
  ToolOverlay::Guide g;
  g.id = 1;
  g.revision = bits_of(*m_frame);
  g.strokes = frame_outline(*m_frame);
  FibreField plane_only;
  plane_only.plane = m_frame->plane;
  g.to_world = plane_only.field_to_world();
  out.guides.push_back(std::move(g));
}

}  // namespace bs
