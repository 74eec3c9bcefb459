#include "input/libinput_translate.hpp"

#include <algorithm>
#include <cmath>

#include "core/number_text.hpp"

namespace bs {

namespace {

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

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
  if (raw.kind == RawTabletKind::button) return;
  Tool& tool = tool_for(raw);

  // Position: a bad sample is dropped, except that a tip or proximity change must still
  // happen (else the pen would stay down forever), at the last good position.
  const bool moves_only = raw.kind == RawTabletKind::axis || raw.kind == RawTabletKind::proximity_in;
  if (finite2(raw.x, raw.y)) {
    tool.pos = clamp_pos(raw.x, raw.y);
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

  PointerEvent e;
  e.id = tool.id;
  e.source = PointerSource::pen;
  e.pos = tool.pos;
  e.time = t;
  e.tilt = tool.tilt;
  e.eraser = raw.eraser;
  auto emit = [&](PointerPhase phase, bool down) {
    e.phase = phase;
    e.pressure = raw.has_pressure ? tool.pressure : (down ? 1.0f : 0.0f);
    out.push_back(e);
  };

  switch (raw.kind) {
    case RawTabletKind::proximity_in:
      emit(PointerPhase::move, tool.down);
      return;
    case RawTabletKind::axis:
      emit(PointerPhase::move, tool.down);
      return;
    case RawTabletKind::tip_down:
      if (tool.down) {
        emit(PointerPhase::move, true);
      } else {
        tool.down = true;
        emit(PointerPhase::down, true);
      }
      return;
    case RawTabletKind::tip_up:
      if (tool.down) {
        tool.down = false;
        emit(PointerPhase::up, false);
      }
      return;
    case RawTabletKind::proximity_out:
      // Leaving proximity with the tip still down (a lost tip-up event, a pen lifted
      // very fast) ends the stroke rather than leaving it open.
      if (tool.down) {
        tool.down = false;
        emit(PointerPhase::up, false);
      }
      return;
    case RawTabletKind::button:
      return;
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
