#include "input/pointer_event.hpp"

namespace bs {

// These spellings are also the trace file's "type" and "phase" values (docs/trace-format.md).
const char* to_string(PointerSource s) {
  switch (s) {
    case PointerSource::pen: return "pen";
    case PointerSource::touch: return "touch";
    case PointerSource::mouse: return "mouse";
  }
  return "?";
}

const char* to_string(PointerPhase p) {
  switch (p) {
    case PointerPhase::down: return "down";
    case PointerPhase::move: return "move";
    case PointerPhase::up: return "up";
    case PointerPhase::cancel: return "cancel";
  }
  return "?";
}

}  // namespace bs
