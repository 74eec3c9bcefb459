#pragma once
// The Editor applies input to the Document: the tool state machine, commands and undo.
// It is GL-free so that a replayed trace can be checked in the core alone: feed it the
// same events at the same simulation steps and it reaches the same document, bit for bit.
//
// Input contract:
//  - pointer events are canvas input, already past palm rejection and UI routing;
//  - action events come from UI controls or a trace (names in input/actions.hpp);
//  - step() is called once per fixed simulation step (core/sim_clock.hpp), after the
//    events of that step.
//
// Shapes: the brush tool paints a region; when it commits, the region is placed in 3D
// (scene/shape_placement.hpp) and either extends the shape under it or makes a new one.
// Their fields and meshes are derived by the GeometryService, meshing off this thread.
#include <expected>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/pointer_event.hpp"
#include "scene/asset_library.hpp"
#include "scene/brush_tool.hpp"
#include "scene/camera.hpp"
#include "scene/document.hpp"
#include "scene/shape.hpp"

namespace bs {

class GeometryService;

enum class Tool { ink, brush, eraser, texture, arrow, flow, gradient, cut, cells, navigate };

const char* tool_name(Tool t);                          // "ink", "brush", ...
std::optional<Tool> tool_from_action(std::string_view action);  // "tool.ink" -> Tool::ink
bool tool_is_implemented(Tool t);

class Editor {
public:
  // synchronous_geometry: step() waits for meshing to finish, so meshes appear at the
  // same step on every run (headless replay, tests). The live kiosk passes false and
  // picks up meshes when they are ready.
  explicit Editor(bool synchronous_geometry = true);
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  void apply(const PointerEvent& e);
  // Returns false (and logs) for an action that is known but does nothing yet, or whose
  // value is unusable; the event is otherwise ignored, never fatal.
  bool apply(const ActionEvent& a);
  // camera.* actions; false for a value that is not usable.
  bool apply_camera(const ActionEvent& a);
  // `now` is the simulation time of this step; `dt` its length.
  void step(double now, double dt);

  const Document& document() const { return m_doc; }
  // Strokes being drawn right now (one per pen/mouse contact), for the renderer.
  std::vector<Stroke> live_strokes() const;

  const BrushTool& brush() const { return m_brush; }
  const GeometryService& geometry() const { return *m_geometry; }
  // Finished meshing jobs are picked up in step(); this blocks until none is pending.
  void wait_for_geometry();
  // The current mesh of a shape, painted or imported (null while none exists yet), and a
  // number that changes whenever that mesh does (for GPU uploads).
  const TriMesh* shape_mesh(std::uint32_t id) const;
  std::uint64_t shape_mesh_revision(std::uint32_t id) const;
  // Waits for meshing, then writes every shape to binary glTF; an error message on failure.
  std::expected<void, std::string> export_gltf(const std::string& path);
  Tool tool() const { return m_tool; }
  const Camera& camera() const { return m_camera; }
  void set_view_aspect(float aspect);
  ShapeCategory category() const { return m_category; }
  bool playing() const { return m_playing; }
  double play_time() const { return m_play_time; }
  std::size_t undo_depth() const { return m_undo.size(); }
  std::size_t redo_depth() const { return m_redo.size(); }

  // The eraser's radius as a fraction of the view height.
  static constexpr float kEraserRadius = 0.02f;
  static constexpr std::size_t kUndoLimit = 200;
  // Fraction of a region's sample rays that must hit a shape of the same category for
  // the region to extend it (see commit_region).
  static constexpr float kMinExtendHitFraction = 0.05f;
  static constexpr const char* kDefaultExportPath = "out/biosketch-scene.glb";

private:
  void begin_edit();  // snapshot for undo before a change
  void select_tool(Tool t);
  void commit_region(const CommittedRegion& region);
  void sync_geometry();
  bool import_asset(const std::string& name);
  void sync_assets();
  // Removes the ink strokes under the eraser; returns how many.
  std::size_t erase_at(glm::vec2 pos, bool snapshot_first);

  Document m_doc;
  BrushTool m_brush;
  std::unique_ptr<GeometryService> m_geometry;
  AssetLibrary m_assets;
  struct AssetMesh {
    std::uint64_t shape_revision = 0;
    std::uint64_t mesh_revision = 0;
    TriMesh mesh;
  };
  std::map<std::uint32_t, AssetMesh> m_asset_meshes;  // imported shapes' meshes, by shape id
  std::uint64_t m_next_asset_revision = 1ull << 48;   // kept apart from the service's counter
  bool m_synchronous_geometry = true;
  Tool m_tool = Tool::ink;
  std::map<std::int32_t, Stroke> m_live;    // contact id -> stroke in progress
  std::map<std::int32_t, bool> m_erasing;   // eraser contact id -> it has already taken its undo snapshot
  std::vector<Document> m_undo, m_redo;     // snapshots of user input (small: no geometry)
  Camera m_camera;
  ShapeCategory m_category = ShapeCategory::vessel;
  bool m_playing = false;
  double m_play_time = 0.0;
};

}  // namespace bs
