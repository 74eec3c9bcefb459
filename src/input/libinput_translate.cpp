#include "input/libinput_translate.hpp"

#include <algorithm>
#include <cmath>

#include "core/number_text.hpp"

namespace bs {

namespace {

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

bool good_rect(const ScreenRect& r) {
  return finite2(r.x, r.y) && finite2(r.w, r.h) && r.w > 0.0 && r.h > 0.0;
}

glm::vec2 clamp_pos(double x, double y) {
  return glm::vec2(float(std::clamp(x, 0.0, 1.0)), float(std::clamp(y, 0.0, 1.0)));
}

const char* kind_name(RawTabletKind k) {
  switch (k) {
    case RawTabletKind::proximity_in: return "proximity in";
    case RawTabletKind::proximity_out: return "proximity out";
    case RawTabletKind::tip_down: return "tip down";
    case RawTabletKind::tip_up: return "tip up";
    case RawTabletKind::axis: return "axis";
    case RawTabletKind::button: return "button";
  }
  return "?";
}

const char* kind_name(RawTouchKind k) {
  switch (k) {
    case RawTouchKind::down: return "down";
    case RawTouchKind::motion: return "motion";
    case RawTouchKind::up: return "up";
    case RawTouchKind::cancel: return "cancel";
    case RawTouchKind::frame: return "frame";
  }
  return "?";
}

}  // namespace

std::uint8_t tablet_button_bit(std::uint32_t evdev_code) {
  switch (evdev_code) {
    case kEvdevBtnStylus: return kButtonSecondary;
    case kEvdevBtnStylus2: return kButtonMiddle;
    case kEvdevBtnLeft: return kButtonPrimary;
    case kEvdevBtnRight: return kButtonSecondary;
    case kEvdevBtnMiddle: return kButtonMiddle;
    default: return 0;
  }
}

ScreenRect desktop_tablet_area(std::span<const ScreenRect> displays, const ScreenRect& fallback) {
  bool any = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  for (const ScreenRect& d : displays) {
    if (!good_rect(d)) continue;
    x0 = any ? std::min(x0, d.x) : d.x;
    y0 = any ? std::min(y0, d.y) : d.y;
    x1 = any ? std::max(x1, d.x + d.w) : d.x + d.w;
    y1 = any ? std::max(y1, d.y + d.h) : d.y + d.h;
    any = true;
  }
  return any ? ScreenRect{x0, y0, x1 - x0, y1 - y0} : fallback;
}

glm::dvec2 tablet_to_view(glm::dvec2 output_pos, const TabletPlacement& placement) {
  const ScreenRect& a = placement.tablet_area;
  const ScreenRect& v = placement.view;
  const glm::dvec2 screen(a.x + output_pos.x * a.w, a.y + output_pos.y * a.h);
  return {(screen.x - v.x) / v.w, (screen.y - v.y) / v.h};
}

bool LibinputTranslator::set_placement(const TabletPlacement& p) {
  if (!good_rect(p.tablet_area) || !good_rect(p.view)) {
    // Set every frame: say it once until a good one comes.
    if (m_placement_refused) return false;
    m_placement_refused = true;
    warn("tablet placement refused (tablet area " + format_double(p.tablet_area.w) + " x " +
         format_double(p.tablet_area.h) + ", view " + format_double(p.view.w) + " x " +
         format_double(p.view.h) + " at " + format_double(p.view.x) + ", " + format_double(p.view.y) +
         "): every value must be finite and every size positive; keeping the last placement");
    return false;
  }
  m_placement = p;
  m_placement_refused = false;
  return true;
}

void LibinputTranslator::device_removed(std::uint32_t device, std::vector<PointerEvent>& out) {
  for (auto& [key, tool] : m_tools) {
    if (tool.device != device) continue;
    if (tool.contact) {
      PointerEvent e;
      e.id = tool.id;
      e.source = PointerSource::pen;
      e.phase = PointerPhase::cancel;
      const glm::dvec2 in_view = tablet_to_view(tool.pos, m_placement);
      e.pos = clamp_pos(in_view.x, in_view.y);
      e.time = m_last_time;
      e.pressure = tool.pressure;
      e.tilt = tool.tilt;
      e.eraser = std::get<2>(key);
      e.buttons = tool.held;
      out.push_back(e);
    }
    if (tool.in_proximity) tool.out_usec = tool.last_usec;
    tool.in_proximity = false;
    tool.contact = false;
    tool.held = 0;
  }
}

bool LibinputTranslator::pen_owns_pointer(std::uint64_t now_usec) const {
  auto within = [now_usec](std::uint64_t since, std::uint64_t limit) {
    return now_usec <= since || now_usec - since < limit;  // a clock read just before the event counts
  };
  for (const auto& [key, tool] : m_tools) {
    if (tool.contact) return true;
    if (tool.in_proximity && within(tool.last_usec, kPenQuietUsec)) return true;
    if (!tool.in_proximity && tool.out_usec && within(*tool.out_usec, kProximityTrailUsec)) return true;
  }
  return false;
}

bool LibinputTranslator::pen_in_proximity() const {
  for (const auto& [key, tool] : m_tools)
    if (tool.in_proximity) return true;
  return false;
}

double LibinputTranslator::time_of(std::uint64_t usec) {
  if (!m_have_t0) {
    m_have_t0 = true;
    m_t0 = usec;
  }
  const double t = usec >= m_t0 ? double(usec - m_t0) * 1e-6 : 0.0;
  m_last_time = std::max(m_last_time, t);
  return m_last_time;
}

void LibinputTranslator::warn(std::string message) {
  if (m_warnings.size() < kMaxPendingWarnings) m_warnings.push_back(std::move(message));
}

std::vector<std::string> LibinputTranslator::take_warnings() {
  std::vector<std::string> w;
  w.swap(m_warnings);
  return w;
}

LibinputTranslator::Tool& LibinputTranslator::tool_for(const RawTabletTool& raw) {
  // A serial identifies a physical pen across tablets; without one, the device does.
  const ToolKey key{raw.tool_serial == 0 ? raw.device : 0u, raw.tool_serial, raw.eraser};
  auto it = m_tools.find(key);
  if (it != m_tools.end()) return it->second;
  Tool tool;
  tool.id = m_next_pen_id;
  // Ids are only reused after a million distinct tools; the oldest is long gone.
  m_next_pen_id = m_next_pen_id + 1 < kTouchIdBase ? m_next_pen_id + 1 : kFirstPenId;
  return m_tools.emplace(key, tool).first->second;
}

void LibinputTranslator::translate(const RawTabletTool& raw, std::vector<PointerEvent>& out) {
  const double t = time_of(raw.time_usec);
  Tool& tool = tool_for(raw);
  // Proximity and timing first: even a sample rejected below is the pen near the tablet,
  // moving the compositor's pointer.
  tool.device = raw.device;
  tool.last_usec = raw.time_usec;
  tool.in_proximity = raw.kind != RawTabletKind::proximity_out;
  if (raw.kind == RawTabletKind::proximity_out) tool.out_usec = raw.time_usec;

  std::uint8_t bit = 0;
  if (raw.kind == RawTabletKind::button) {
    bit = tablet_button_bit(raw.button);
    if (bit == 0) return;  // a button with no meaning here
  }

  // Position: a bad sample is dropped, except that a tip, button or proximity change must
  // still happen (else the pen would stay down forever), at the last good position.
  const bool moves_only = raw.kind == RawTabletKind::axis || raw.kind == RawTabletKind::proximity_in;
  if (finite2(raw.x, raw.y)) {
    tool.pos = glm::dvec2(std::clamp(raw.x, 0.0, 1.0), std::clamp(raw.y, 0.0, 1.0));
    tool.has_pos = true;
  } else {
    ++m_rejected;
    warn(std::string("tablet tool ") + kind_name(raw.kind) + ": non-finite position (" +
         format_double(raw.x) + ", " + format_double(raw.y) + ")" +
         (moves_only || !tool.has_pos ? "; sample rejected" : "; using the last position"));
    if (moves_only || !tool.has_pos) return;
  }
  if (raw.has_pressure) {
    if (std::isfinite(raw.pressure))
      tool.pressure = float(std::clamp(raw.pressure, 0.0, 1.0));
    else
      warn("tablet tool: non-finite pressure; keeping the last value");
  }
  if (raw.has_tilt) {
    if (finite2(raw.tilt_x, raw.tilt_y))
      tool.tilt = glm::vec2(float(std::clamp(raw.tilt_x, -90.0, 90.0)),
                            float(std::clamp(raw.tilt_y, -90.0, 90.0)));
    else
      warn("tablet tool: non-finite tilt; keeping the last value");
  }

  const std::uint8_t before = tool.held;
  std::uint8_t held = before;
  switch (raw.kind) {
    case RawTabletKind::tip_down: held |= kButtonPrimary; break;
    case RawTabletKind::tip_up: held &= std::uint8_t(~kButtonPrimary); break;
    case RawTabletKind::button:
      held = raw.button_pressed ? std::uint8_t(held | bit) : std::uint8_t(held & ~bit);
      break;
    case RawTabletKind::proximity_out: held = 0; break;
    default: break;
  }
  tool.held = held;

  const glm::dvec2 in_view = tablet_to_view(tool.pos, m_placement);
  const bool inside = m_placement.view_has_pointer && in_view.x >= 0.0 && in_view.x <= 1.0 &&
                      in_view.y >= 0.0 && in_view.y <= 1.0;
  PointerEvent e;
  e.id = tool.id;
  e.source = PointerSource::pen;
  e.pos = clamp_pos(in_view.x, in_view.y);
  e.time = t;
  e.tilt = tool.tilt;
  e.eraser = raw.eraser;
  auto emit = [&](PointerPhase phase, std::uint8_t buttons) {
    e.phase = phase;
    e.buttons = buttons;
    const bool tip = (held & kButtonPrimary) != 0;
    e.pressure = raw.has_pressure ? tool.pressure : (tip ? 1.0f : 0.0f);
    out.push_back(e);
  };

  if (tool.contact) {
    if (held != 0) {
      emit(PointerPhase::move, held);
    } else {
      tool.contact = false;
      emit(PointerPhase::up, before);
    }
    return;
  }
  const bool pressed = (held & ~before) != 0;
  if (pressed && inside) {
    tool.contact = true;
    emit(PointerPhase::down, held);
  } else if (held == 0 && inside && moves_only) {
    emit(PointerPhase::move, 0);  // hover
  }
}

void LibinputTranslator::translate(const RawTouch& raw, std::vector<PointerEvent>& out) {
  const double t = time_of(raw.time_usec);
  if (raw.kind == RawTouchKind::frame) return;
  if (raw.slot < -1 || raw.slot > kMaxTouchSlot) {
    ++m_rejected;
    warn(std::string("touch ") + kind_name(raw.kind) + ": slot " + std::to_string(raw.slot) +
         " is out of range; sample rejected");
    return;
  }
  PointerEvent e;
  e.id = kTouchIdBase + raw.slot + 1;
  e.source = PointerSource::touch;
  e.pressure = 1.0f;
  e.time = t;
  auto it = m_slots.find(raw.slot);

  if (raw.kind == RawTouchKind::down || raw.kind == RawTouchKind::motion) {
    if (!finite2(raw.x, raw.y)) {
      ++m_rejected;
      warn(std::string("touch ") + kind_name(raw.kind) + " slot " + std::to_string(raw.slot) +
           ": non-finite position; sample rejected");
      return;
    }
    e.pos = clamp_pos(raw.x, raw.y);
    e.size = std::isfinite(raw.size) ? float(std::clamp(raw.size, 0.0, 1.0)) : 0.0f;
    if (raw.kind == RawTouchKind::down) {
      if (it != m_slots.end()) {
        // A slot reused without an up: end the old contact so nothing stays stuck down.
        PointerEvent c = e;
        c.phase = PointerPhase::cancel;
        c.pos = it->second.pos;
        c.size = it->second.size;
        out.push_back(c);
      }
      m_slots[raw.slot] = Slot{e.pos, e.size};
      e.phase = PointerPhase::down;
      out.push_back(e);
      return;
    }
    if (it == m_slots.end()) {
      ++m_rejected;
      warn("touch motion for slot " + std::to_string(raw.slot) + ", which is not down; dropped");
      return;
    }
    it->second = Slot{e.pos, e.size};
    e.phase = PointerPhase::move;
    out.push_back(e);
    return;
  }

  // up / cancel
  if (it == m_slots.end()) {
    ++m_rejected;
    warn(std::string("touch ") + kind_name(raw.kind) + " for slot " + std::to_string(raw.slot) +
         ", which is not down; dropped");
    return;
  }
  e.pos = it->second.pos;
  e.size = it->second.size;
  e.phase = raw.kind == RawTouchKind::up ? PointerPhase::up : PointerPhase::cancel;
  m_slots.erase(it);
  out.push_back(e);
}

std::vector<PointerEvent> LibinputTranslator::translate(const RawTabletTool& raw) {
  std::vector<PointerEvent> out;
  translate(raw, out);
  return out;
}

std::vector<PointerEvent> LibinputTranslator::translate(const RawTouch& raw) {
  std::vector<PointerEvent> out;
  translate(raw, out);
  return out;
}

}  // namespace bs
