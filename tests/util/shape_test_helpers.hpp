#pragma once
// Shared by the shape tests: painting through the real RegionBrush with synthetic pointer
// events, and running the rest of the pipeline (placement, field, mesh).
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include "input/pointer_event.hpp"
#include "mesh/polygonizer.hpp"
#include "edit/region_brush.hpp"
#include "model/camera.hpp"
#include "model/shape.hpp"
#include "derive/shape_geometry.hpp"
#include "edit/shape_placement.hpp"

namespace bs::test {

// Pointer events on the simulation clock, 1/120 s apart.
struct Painter {
  RegionBrush tool;
  double t = 0.0;
  std::int32_t id = 1;

  explicit Painter(float aspect = 1.6f) : tool(aspect) {}

  PointerEvent event(PointerPhase phase, glm::vec2 pos, float pressure, bool eraser,
                     PointerSource source = PointerSource::pen) {
    PointerEvent e;
    e.id = id;
    e.source = source;
    e.phase = phase;
    e.pos = pos;
    e.pressure = pressure;
    e.eraser = eraser;
    e.time = t;
    t += 1.0 / 120.0;
    return e;
  }
  // One stroke through normalised view points (down, moves, up).
  void stroke(const std::vector<glm::vec2>& pts, float pressure = 1.0f, bool eraser = false) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const PointerPhase ph = i == 0 ? PointerPhase::down : PointerPhase::move;
      tool.apply(event(ph, pts[i], pressure, eraser));
    }
    tool.apply(event(PointerPhase::up, pts.back(), pressure, eraser));
    ++id;
  }
  // Steps the clock past the commit delay and takes the region.
  std::optional<CommittedRegion> commit() {
    t += RegionBrush::kCommitDelay + 0.1;
    tool.step(t);
    return tool.take_committed();
  }
};

// Dense samples of a polyline (normalised view coordinates), every `step` view heights
// measured isotropically (aspect-corrected).
inline std::vector<glm::vec2> polyline(const std::vector<glm::vec2>& corners, float aspect,
                                       float step = 0.005f) {
  std::vector<glm::vec2> out;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
    const glm::vec2 a = corners[i], b = corners[i + 1];
    const float len = glm::length(glm::vec2((b.x - a.x) * aspect, b.y - a.y));
    const int n = std::max(1, int(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (float(k) / float(n)));
  }
  out.push_back(corners.back());
  return out;
}

// A circle of radius `radius` view heights around normalised centre c, closed.
inline std::vector<glm::vec2> circle(glm::vec2 c, float radius, float aspect, int n = 160) {
  std::vector<glm::vec2> out;
  for (int k = 0; k <= n; ++k) {
    const float a = 6.2831853f * float(k) / float(n);
    out.push_back(c + glm::vec2(radius * std::cos(a) / aspect, radius * std::sin(a)));
  }
  return out;
}

// Applies a placement to a list of shapes the way the editor will: extend or create.
inline Shape& apply_placement(std::vector<Shape>& shapes, const Placement& p,
                              ShapeCategory category = ShapeCategory::generic) {
  if (p.extend_shape_id) {
    for (Shape& s : shapes)
      if (s.id == *p.extend_shape_id) {
        s.parts.push_back(p.part);
        ++s.revision;
        return s;
      }
  }
  Shape s;
  s.id = shapes.empty() ? 1 : shapes.back().id + 1;
  s.category = category;
  s.color = category_info(category).color;
  s.parts.push_back(p.part);
  s.revision = 1;
  shapes.push_back(std::move(s));
  return shapes.back();
}

// Field then mesh, at the service's lattice rule (shape_cell_size) unless `cell` is given.
inline TriMesh mesh_shape(const Shape& shape, float cell = 0.0f, ShapeField* field_out = nullptr) {
  auto sf = build_shape_field(shape, JobControl{});
  if (!sf) return {};
  PolygonizeSettings ps;
  ps.cell_size = cell > 0.0f ? cell : shape_cell_size(sf->field, painting_pixel_size(shape));
  auto m = polygonize(sf->field, ps);
  if (field_out) *field_out = std::move(*sf);
  return m ? *m : TriMesh{};
}

}  // namespace bs::test
