#include "input/trace_recorder.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "core/log.hpp"

namespace bs {

namespace {

float clamp_unit(float v) { return std::clamp(v, 0.0f, 1.0f); }

// Header and footer never exceed this; the cap check keeps the whole text under
// kMaxTraceBytes so that parse_trace accepts what was recorded.
constexpr std::size_t kFrameBytes = 256;

}  // namespace

TraceRecorder::TraceRecorder(glm::ivec2 view, std::uint64_t seed, const ActionRegistry& actions)
    : m_validator(actions) {
  m_trace.view = view;
  m_trace.seed = seed;
}

void TraceRecorder::drop(const std::string& why) {
  ++m_dropped;
  // A broken device can send thousands of bad samples; say it early, then now and then.
  if (m_dropped <= 10 || m_dropped % 1000 == 0)
    log::warn("trace recorder: dropped event (" + std::to_string(m_dropped) + " so far): " + why);
}

bool TraceRecorder::record(InputEvent event) {
  if (m_full) {
    ++m_dropped;
    return false;
  }
  bool hover = false;
  if (auto* p = std::get_if<PointerEvent>(&event)) {
    if (!std::isfinite(p->time) || !std::isfinite(p->pos.x) || !std::isfinite(p->pos.y) ||
        !std::isfinite(p->pressure) || !std::isfinite(p->size) || !std::isfinite(p->tilt.x) ||
        !std::isfinite(p->tilt.y)) {
      drop("pointer event with a non-finite number");
      return false;
    }
    p->time = std::max(p->time, m_validator.last_time());
    // Pointers captured outside the window report positions just past the edges.
    p->pos = glm::vec2(clamp_unit(p->pos.x), clamp_unit(p->pos.y));
    p->pressure = clamp_unit(p->pressure);
    p->size = clamp_unit(p->size);
    if (p->source == PointerSource::pen) {
      p->tilt = glm::clamp(p->tilt, glm::vec2(-90.0f), glm::vec2(90.0f));
    } else {
      p->tilt = glm::vec2(0.0f);
      p->eraser = false;
    }
    hover = p->phase == PointerPhase::move && p->source != PointerSource::touch &&
            !m_validator.down_source(p->id);
    // Buttons and modifiers as the core reads them: unknown bits mean nothing to it, nor
    // do a hover's buttons or a finger's (fingers navigate through gestures).
    p->buttons &= kAllButtons;
    p->modifiers &= kAllModifiers;
    if (hover) p->buttons = 0;
    if (p->source == PointerSource::touch) p->buttons = kButtonPrimary;
  } else {
    auto& a = std::get<ActionEvent>(event);
    if (!std::isfinite(a.time)) {
      drop("action " + a.name + " with a non-finite time");
      return false;
    }
    a.time = std::max(a.time, m_validator.last_time());
  }
  if (auto issue = m_validator.accept(event)) {
    drop(issue->field + ": " + issue->reason);
    return false;
  }
  std::string line = serialize_event(event, m_validator.actions(), hover);
  const std::size_t bytes = m_body.size() + 2 + line.size() + kFrameBytes;
  if (m_trace.events.size() >= kMaxTraceEvents || bytes > kMaxTraceBytes) {
    m_full = true;
    ++m_dropped;
    log::warn("trace recorder: the trace is full (" + std::to_string(kMaxTraceEvents) + " events or " +
              std::to_string(kMaxTraceBytes >> 20) + " MiB); recording stopped");
    return false;
  }
  if (!m_body.empty()) m_body += ",\n";
  m_body += line;
  m_trace.events.push_back(std::move(event));
  return true;
}

std::string TraceRecorder::text() const {
  const bool has_events = !m_trace.events.empty();
  std::string text = serialize_trace_header(m_trace);
  if (has_events) text += "\n";
  text += m_body;
  text += serialize_trace_footer(has_events);
  return text;
}

}  // namespace bs
