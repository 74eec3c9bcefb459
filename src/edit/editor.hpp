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
// (edit/shape_placement.hpp) and either extends the shape under it or makes a new one.
// Their fields and meshes are derived by the GeometryService, meshing off this thread.
//
// Distributions (editor_distributions.cpp): the texture tool sketches a fibre exemplar in
// a frame facing the view and texture.synthesize grows it (FibreService, synchronous);
// the fill tool picks a container, paints sub-shapes into it, and fill.run fills it
// (FillService, on its own worker; clones stream in, or land on the step when synchronous).
#include <expected>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "input/pointer_event.hpp"
#include "io/asset_library.hpp"
#include "edit/tools/brush_tool.hpp"
#include "model/camera.hpp"
#include "model/document.hpp"
#include "derive/fibre_service.hpp"
#include "model/shape.hpp"

namespace bs {

class GeometryService;
class FillService;
struct FillGeometry;
class JobPool;

// The exemplar frame of the texture tool: a square in a plane facing the view.
struct TextureFrame {
  PlaneFrame plane;
  glm::vec2 min{0.0f}, max{0.0f};  // plane coordinates, world units
};

enum class Tool { ink, brush, eraser, texture, fill, arrow, flow, gradient, cut, cells, navigate };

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
  // Fibre fields as drawn: synthesized and lifted, or the exemplar being sketched.
  const std::vector<FibreGeometry>& fibre_geometry() const { return m_fibres.fields(); }
  // The texture tool's exemplar frame while it is open.
  const std::optional<TextureFrame>& texture_frame() const { return m_texture_frame; }
  glm::vec4 texture_color() const { return m_texture_color; }
  // Clones of the container fillings, per fill (streamed in while a fill runs).
  const std::vector<FillGeometry>& fill_geometry() const;
  float fill_progress() const;  // [0, 1]; 1 when no fill is running
  bool fill_busy() const;
  // The container selected with the fill tool (0: none), and the see-through window made
  // in it where it was tapped: world centre (xyz) and radius (w), so its inside shows.
  std::uint32_t fill_container() const { return m_fill_container; }
  glm::vec4 fill_window() const { return m_fill_window; }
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
  // Where scene.save writes and scene.load reads without a value, until a path is given.
  static constexpr const char* kDefaultScenePath = "out/biosketch-scene.json";
  // The texture tool's exemplar frame: its side as a fraction of the view height, and the
  // full width of an exemplar stroke at pressure 1 in the same unit.
  static constexpr float kTextureFrameSide = 0.5f;
  static constexpr float kTextureStrokeWidth = 0.006f;
  // The dolly zoom into a synthesized field: the view angle it ends at and how long it takes.
  static constexpr float kExploreFov = 1.15f;
  static constexpr double kDollySeconds = 1.2;
  // The see-through window opened in a container picked for filling, as a fraction of the
  // view height at the tapped point (the paper makes "a small part of the container" fully
  // transparent, so the exemplar can be drawn inside it).
  static constexpr float kFillWindowRadius = 0.16f;

private:
  void begin_edit();  // snapshot for undo before a change
  void select_tool(Tool t);
  void commit_region(const CommittedRegion& region);
  void sync_geometry();
  bool import_asset(const std::string& name);
  void sync_assets();
  bool save_scene(const std::string& path);
  bool load_scene(const std::string& path);
  void apply_texture(const PointerEvent& e);
  void apply_fill(const PointerEvent& e);
  void open_texture_frame();
  bool synthesize_texture();
  bool set_texture_color(const std::string& value);
  bool run_fill();
  void sync_derived();   // fibres and fills after a document change
  void step_dolly(double now);
  // Removes the ink strokes under the eraser; returns how many.
  std::size_t erase_at(glm::vec2 pos, bool snapshot_first);

  Document m_doc;
  BrushTool m_brush;
  // The one pool of worker threads, shared by the services: declared before them, so
  // they cancel and wait for their jobs before its threads are joined.
  std::unique_ptr<JobPool> m_pool;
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

  FibreService m_fibres;
  std::optional<TextureFrame> m_texture_frame;
  std::uint32_t m_open_fibre = 0;  // the field the frame's strokes go to (0: a new one at the first stroke)
  glm::vec4 m_texture_color{0.018f, 0.016f, 0.014f, 1.0f};
  struct Dolly {
    double start = -1.0;            // simulation time of its first step (< 0: not started)
    float fov0 = 0.0f, fov1 = 0.0f;
    float half_height = 0.0f;       // distance * tan(fov / 2), kept constant
  };
  std::optional<Dolly> m_dolly;

  std::unique_ptr<FillService> m_fills;
  std::uint32_t m_fill_container = 0;
  glm::vec4 m_fill_window{0.0f};
  std::string m_scene_path = kDefaultScenePath;  // the current document's file
};

}  // namespace bs
