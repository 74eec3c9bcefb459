#pragma once
// Everything one frame draws, as generic lists of plain data: the renderer's whole input
// (render/renderer.hpp). The renderer knows these kinds and no feature: a shape, a clone,
// a fibre field, a tool's guide or a cell's kernel reaches it as one of them, put there by
// the frame builder (app/frame.cpp). New content is a new item of an existing kind.
//
// Layers, bottom to top: the paper (size, seed); the 3D scene seen through `camera`
// (meshes, ribbons, points, depth tested together); finished ink (annotation, always over
// the scene); live ink; the region wash; the UI.
//
// Lifetime: every span and pointer must stay valid for the renderer's draw() call only;
// the renderer copies what it keeps (GPU buffers by id and revision, cache keys).
#include <cstdint>
#include <span>

#include <glm/vec2.hpp>

#include "draw/mesh_item.hpp"
#include "draw/overlay_list.hpp"
#include "draw/point_set.hpp"
#include "draw/region_wash.hpp"
#include "draw/ribbon_set.hpp"
#include "model/camera.hpp"
#include "sketch/stroke.hpp"

namespace bs::draw {

struct Frame {
  glm::ivec2 size{0};  // framebuffer size in px
  std::uint32_t paper_seed = 1;

  // The 3D scene. Null camera: no 3D drawn (the items' GPU copies are still kept in step:
  // new revisions uploaded, vanished ids freed). camera->aspect must be size.x / size.y.
  const Camera* camera = nullptr;
  std::span<const MeshItem> meshes;    // any order; ids unique
  std::span<const RibbonSet> ribbons;  // any order; ids unique (their own id space)
  std::span<const PointSet> points;    // any order; ids unique (their own id space)

  // Screen overlays. Ink: strokes in normalised view coordinates (sketch/stroke.hpp).
  std::span<const Stroke> ink;       // finished strokes, in drawing order
  std::span<const Stroke> live_ink;  // strokes being drawn now
  RegionWash region;
  const ui::DrawList* ui = nullptr;  // drawn on top; null: no UI
};

}  // namespace bs::draw
