#pragma once
// The texture tool (paper 4.1): sketches the exemplar of an endless 3D field of fibres.
//
// Selecting it opens a square exemplar frame facing the view, kFrameSide view heights on a
// side, in the plane through the camera's target (re-picking it opens a new one facing the
// current view). Pen strokes that START inside the frame are exemplar strokes (they may run
// past it), drawn in the current colour (texture.color) with a width kStrokeWidth view
// heights at full pressure: each becomes an ExemplarStroke in the frame's plane coordinates
// (world units) of the field being sketched, which the first stroke creates (one undo step
// per stroke). The exemplar shows flat in its frame (the FibreService derives it).
//
// Actions: texture.synthesize grows the field being sketched (the open frame's, else the
// latest unsynthesized one) and starts a dolly zoom (paper 6.2): over kDollySeconds the
// view angle widens to kExploreFov while the camera moves in, keeping the sketch plane's
// size on screen; the frame closes, the next stroke opens a new one. texture.k sets the
// synthesis domain of the latest field. texture.color sets the colour of the next strokes.
#include <cstdint>
#include <map>
#include <optional>
#include <span>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "edit/tool.hpp"
#include "model/shape.hpp"

namespace bs {

// The texture tool's exemplar frame: a square in a plane facing the view.
struct TextureFrame {
  PlaneFrame plane;
  glm::vec2 min{0.0f}, max{0.0f};  // plane coordinates, world units
};

class TextureTool final : public Tool {
public:
  static constexpr float kFrameSide = 0.5f;       // view heights
  static constexpr float kStrokeWidth = 0.006f;   // view heights, full width at pressure 1
  static constexpr float kExploreFov = 1.15f;     // radians: where the dolly zoom ends
  static constexpr double kDollySeconds = 1.2;
  // texture.color, texture.synthesize, texture.k (the tool table lists them).
  static std::span<const ActionInfo> actions();

  void select(EditContext& ctx) override;
  void deselect(EditContext& ctx) override;
  void pointer(EditContext& ctx, const PointerEvent& e) override;
  bool action(EditContext& ctx, std::string_view name, const ActionValue& value) override;
  void step(EditContext& ctx, double now, double dt) override;
  void forget_elements(EditContext& ctx) override { m_open_field = 0; }
  void overlay(const EditContext& ctx, ToolOverlay& out) const override;

  // The frame while it is open.
  const std::optional<TextureFrame>& frame() const { return m_frame; }
  glm::vec4 color() const { return m_color; }

private:
  void open_frame(const EditContext& ctx);
  bool synthesize(EditContext& ctx);
  bool set_color(const ActionValue& value);
  bool set_k(EditContext& ctx, double k);

  bool m_selected = false;
  std::optional<TextureFrame> m_frame;
  std::uint32_t m_open_field = 0;  // the field the frame's strokes go to (0: a new one at the first stroke)
  glm::vec4 m_color{0.018f, 0.016f, 0.014f, 1.0f};
  std::map<std::int32_t, Stroke> m_live;  // contact id -> stroke in progress (view coordinates)
  struct Dolly {
    double start = -1.0;            // simulation time of its first step (< 0: not started)
    float fov0 = 0.0f, fov1 = 0.0f;
    float half_height = 0.0f;       // distance * tan(fov / 2), kept constant
  };
  std::optional<Dolly> m_dolly;
};

}  // namespace bs
