#pragma once
// The Editor applies input to the Document: it routes canvas input to the tools, runs the
// commands of the action vocabulary, keeps undo, and keeps the derived data (fields,
// meshes, fibre fields, fillings) in step. It is GL-free so that a replayed trace can be
// checked in the core alone: feed it the same events at the same simulation steps and it
// reaches the same document, bit for bit.
//
// Input contract:
//  - pointer events are canvas input, already past palm rejection and UI routing. Touch
//    is dropped here (fingers navigate through the gesture recognizer's camera actions).
//    A pen or mouse contact that starts without the primary button (a right or middle
//    drag, a pen barrel-button drag) moves the camera (edit/camera_drag.hpp) with any
//    tool; in play mode every contact does. Other contacts go to the selected tool, the
//    pen's eraser end to the eraser tool unless the selected tool handles it;
//  - action events come from UI controls or a trace. Each is validated and parsed once by
//    the action vocabulary (edit/action_vocabulary.hpp); "tool.<name>" selects a tool, a
//    tool's own actions go to that tool, the rest are the editor's commands (kCommands in
//    editor.cpp). In play mode only the camera, timeline, mode and export actions work;
//  - step() is called once per fixed simulation step (core/sim_clock.hpp), after the
//    events of that step.
//
// Tools are made from a tool table (edit/tool_table.hpp; builtin_tools() by default) and
// reach the editor only through EditContext; the editor holds no tool's state. Shapes:
// what the region brush commits is placed in 3D (edit/shape_placement.hpp) and either
// extends the shape under it or makes a new one; fields and meshes are derived by the
// GeometryService (meshing off this thread), fibre fields by the FibreService, fillings by
// the FillService, all on one JobPool.
#include <cmath>
#include <expected>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "derive/fibre_service.hpp"
#include "edit/camera_drag.hpp"
#include "edit/edit_context.hpp"
#include "edit/region_brush.hpp"
#include "edit/tool.hpp"
#include "edit/tool_table.hpp"
#include "input/actions.hpp"
#include "input/pointer_event.hpp"
#include "io/asset_library.hpp"
#include "model/camera.hpp"
#include "model/document.hpp"
#include "story/story_player.hpp"
#include "story/timeline.hpp"

namespace bs {

class GeometryService;
class FillService;
struct FillGeometry;
class JobPool;

class Editor final : private EditContext {
public:
  // synchronous_geometry: step() waits for meshing to finish, so meshes appear at the
  // same step on every run (headless replay, tests). The live kiosk passes false and
  // picks up meshes when they are ready.
  // worker_threads: the job pool's threads (0: JobPool::default_threads()). Results are the
  // same on any number (the determinism tests run 1 and 4).
  explicit Editor(bool synchronous_geometry = true, const ToolTable& tools = builtin_tools(),
                  unsigned worker_threads = 0);
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  void apply(const PointerEvent& e);
  // Returns false (and logs) for an action that is unknown, unavailable, refused in this
  // mode, or could not be done; the event is otherwise ignored, never fatal.
  bool apply(const ActionEvent& a);
  // `now` is the simulation time of this step; `dt` its length.
  void step(double now, double dt);

  const Document& document() const override { return m_doc; }
  const Camera& camera() const override { return m_camera; }
  void set_view_aspect(float aspect);
  // The view's height in pixels: shapes are re-meshed finer when the camera comes close
  // (derive/geometry_service.hpp, set_view). 0 (the default): never.
  void set_view_height_px(float px) { m_view_height_px = std::isfinite(px) && px > 0.0f ? px : 0.0f; }
  ShapeCategory category() const override { return m_category; }
  const Timeline& timeline() const override { return m_timeline; }
  // The story at the playhead: the elements and their states (state i is element i's).
  const std::vector<anim::SimElement>& story_elements() const override { return m_story.elements(); }
  const StoryState& story_state() const override { return m_story.current(); }
  // The latest hint and the simulation time until which it shows (empty: none).
  const std::string& hint_text() const { return m_hint; }
  double hint_until() const { return m_hint_until; }
  static constexpr double kHintSeconds = 4.0;

  // Tools: the table they were made from, the selected row, and a tool by type (null when
  // the table has no such tool) for tests and tools' own getters.
  const ToolTable& tools() const { return m_table; }
  std::string_view tool_name() const { return m_table.rows()[std::size_t(m_current)].name; }
  template <class T>
  const T* find_tool() const {
    for (const auto& t : m_tools)
      if (auto* p = dynamic_cast<const T*>(t.get())) return p;
    return nullptr;
  }
  // What the selected tool draws over the scene.
  ToolOverlay overlay() const;
  // The vocabulary made from the tool table: what traces and UI specs are checked against.
  const ActionRegistry& actions() const { return m_actions; }

  const RegionBrush& region() const override { return m_region; }
  const GeometryService& geometry() const override { return *m_geometry; }
  // Finished meshing jobs are picked up in step(); this blocks until none is pending.
  void wait_for_geometry();
  // The current mesh of a shape, painted or imported (null while none exists yet), and a
  // number that changes whenever that mesh does (for GPU uploads).
  const TriMesh* shape_mesh(std::uint32_t id) const override;
  std::uint64_t shape_mesh_revision(std::uint32_t id) const;
  // Waits for meshing and fillings, then writes every shape, fibre field and clone to binary
  // glTF, the story as its animation (io/scene_export.hpp); an error message on failure.
  std::expected<void, std::string> export_gltf(const std::string& path);
  // Fibre fields as drawn: synthesized and lifted, or the exemplar being sketched.
  const std::vector<FibreGeometry>& fibre_geometry() const { return m_fibres.fields(); }
  // Clones of the container fillings, per fill (streamed in while a fill runs).
  const std::vector<FillGeometry>& fill_geometry() const override;
  float fill_progress() const;  // [0, 1]; 1 when no fill is running
  bool fill_busy() const;
  std::size_t undo_depth() const { return m_undo.size(); }
  std::size_t redo_depth() const { return m_redo.size(); }

  static constexpr std::size_t kUndoLimit = 200;
  // Fraction of a region's sample rays that must hit a shape of the same category for
  // the region to extend it (see commit_region).
  static constexpr float kMinExtendHitFraction = 0.05f;
  static constexpr const char* kDefaultExportPath = "out/biosketch-scene.glb";
  // Where scene.save writes and scene.load reads without a value, until a path is given.
  static constexpr const char* kDefaultScenePath = "out/biosketch-scene.json";

private:
  struct Command;  // an entry of the editor's own command table (editor.cpp)

  // EditContext.
  bool change(const std::function<void(Document&)>& edit, UndoStep undo = UndoStep::new_step) override;
  Camera& edit_camera() override { return m_camera; }
  RegionBrush& edit_region() override { return m_region; }
  static std::span<const Command> commands();

  void select_tool(int row);
  Tool* current() const { return m_tools[std::size_t(m_current)].get(); }
  void push_undo(Document before);
  // Replaces the whole document (undo, redo, load) and syncs everything derived from it.
  void replace_document(Document doc);
  void commit_region(const CommittedRegion& region);
  void sync_derived();
  // Hands the story player the current elements (after any change of the document or of
  // the derived geometry) and brings the state to the playhead.
  void sync_story();
  void hint(std::string text) override;
  // A shape just made of a category that wanders (bacteria) gets its random motion.
  static void add_default_motion(Document& d, const Shape& shape);

  // Commands (kCommands): the value is already validated and parsed.
  bool set_category(const ActionValue& v);
  bool commit_shape(const ActionValue& v);
  bool import_asset(const ActionValue& v);
  bool export_scene(const ActionValue& v);
  bool save_scene(const ActionValue& v);
  bool load_scene(const ActionValue& v);
  bool undo(const ActionValue& v);
  bool redo(const ActionValue& v);
  bool clear(const ActionValue& v);
  bool timeline_play(const ActionValue& v);
  bool timeline_pause(const ActionValue& v);
  bool timeline_toggle(const ActionValue& v);
  bool timeline_seek(const ActionValue& v);
  bool add_event(const ActionValue& v);
  bool remove_event(const ActionValue& v);
  bool move_event(const ActionValue& v);
  bool goto_event(const ActionValue& v);
  bool mode_create(const ActionValue& v);
  bool mode_play(const ActionValue& v);
  bool camera_reset(const ActionValue& v);
  bool camera_preset(const ActionValue& v);
  bool camera_orbit(const ActionValue& v);
  bool camera_zoom(const ActionValue& v);
  bool camera_pan(const ActionValue& v);

  ToolTable m_table;
  ActionRegistry m_actions;
  std::vector<std::unique_ptr<Tool>> m_tools;  // by table row; null for unavailable tools
  int m_current = 0;

  Document m_doc;
  std::uint64_t m_revisions = 0;              // the last revision handed out (model/document.hpp)
  std::vector<Document> m_undo, m_redo;       // snapshots of user input (small: no geometry)
  Camera m_camera;
  ShapeCategory m_category = ShapeCategory::vessel;
  Timeline m_timeline;
  StoryPlayer m_story{kSimStep};
  std::string m_hint;
  double m_hint_until = -1.0;
  double m_now = 0.0;  // simulation time of the last step
  float m_view_height_px = 0.0f;
  RegionBrush m_region;
  CameraDrag m_camera_drag;                   // right / middle drags, and every drag in play mode
  std::string m_scene_path = kDefaultScenePath;  // the current document's file
  bool m_synchronous_geometry = true;

  // Derived data. The pool is declared first so that it is destroyed last: the services
  // cancel and wait for their jobs before its threads are joined.
  std::unique_ptr<JobPool> m_pool;
  std::unique_ptr<GeometryService> m_geometry;
  FibreService m_fibres;
  std::unique_ptr<FillService> m_fills;
  AssetLibrary m_assets;
  ImportedMeshes m_imported;
};

}  // namespace bs
