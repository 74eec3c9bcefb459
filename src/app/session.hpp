#pragma once
// One running session of the app, with or without a window: it owns the simulation
// clock, routes input (palm rejection, then the UI, then the editor), records what
// reached the core, and feeds a replayed trace on the simulation clock. Both the live
// loop and the headless replay drive a Session, so they behave the same.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/sim_clock.hpp"
#include "input/gestures.hpp"
#include "input/palm_filter.hpp"
#include "input/pointer_event.hpp"
#include "input/trace.hpp"
#include "input/trace_player.hpp"
#include "edit/editor.hpp"
#include "io/trace_file.hpp"
#include "ui/ui.hpp"

namespace bs::app {

class Session {
public:
  // synchronous_geometry: see Editor (true for headless replay, false for the live kiosk).
  // `tools` (which must outlive the session) makes the editor's tools, the vocabulary and
  // the toolbox's tool buttons.
  // worker_threads: see Editor (0: as many as the machine has cores, at least 2).
  Session(glm::ivec2 view_px, bool synchronous_geometry, const ToolTable& tools = builtin_tools(),
          unsigned worker_threads = 0);

  // Live input from a device, stamped with the simulation time at which it is applied.
  // Pointer events go through palm rejection and UI hit testing first.
  //
  // What is recorded: the contacts that passed palm rejection and reached the canvas,
  // and the actions of UI controls and keys. Not recorded: contacts the UI consumed
  // (their action is recorded instead) and the camera actions that touch gestures
  // produce (a replay derives them again from the recorded touches), so nothing is
  // applied twice on replay.
  void feed_live(const InputEvent& e);
  // Trace input: pointer events are canvas input (they skip UI hit testing, so traces
  // keep working when the layout changes); actions drive the controls.
  void feed_trace(const InputEvent& e);

  void start_replay(Trace trace);
  bool replay_active() const { return m_player.has_value(); }
  bool replay_finished() const;  // the trace ran out and the tail has been simulated
  double replay_end_time() const;

  // One fixed simulation step: deliver the trace events that are due, advance the editor.
  void step();
  double now() const { return m_clock.now(); }
  std::int64_t steps() const { return m_clock.steps(); }

  void start_recording(std::string path);
  // Writes the recording (atomically). Returns an error message on failure.
  std::optional<std::string> finish_recording();

  // Exports the scene (all meshes finished first) to binary glTF; logs and returns false
  // on failure.
  bool export_gltf(const std::string& path);

  void resize(glm::ivec2 view_px);
  glm::ivec2 view() const { return m_view; }

  Editor& editor() { return m_editor; }
  const Editor& editor() const { return m_editor; }
  ui::Ui& ui() { return m_ui; }
  // Refreshes the UI's view of the editor state (active tool, timeline) before drawing.
  void sync_ui();

  // Simulated seconds after the last trace event before a replay counts as ended, so
  // that what the last events started (a pen lift that commits a region) has happened.
  static constexpr double kReplayTail = 1.0;  // > RegionBrush::kCommitDelay

private:
  void route_pointer(const PointerEvent& p, bool through_ui);
  // Records the event (when recording) and applies it to the editor.
  void apply_to_core(const InputEvent& e);

  glm::ivec2 m_view;
  SimClock m_clock;
  Editor m_editor;
  ui::Ui m_ui;  // after the editor: it reads the editor's vocabulary
  PalmFilter m_palm;
  GestureRecognizer m_gestures;
  std::optional<TracePlayer> m_player;
  std::optional<TraceFileRecorder> m_recorder;
  std::string m_record_path;
};

}  // namespace bs::app
