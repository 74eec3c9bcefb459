#include "app/load_trace_or_report.hpp"

#include <cstdio>

#include "edit/action_vocabulary.hpp"

namespace bs::app {

std::optional<Trace> load_trace_or_report(const std::string& path) {
  auto t = load_trace(path, builtin_actions());
  if (!t) {
    // The message names the file, the place (events[3].x) and the reason.
    std::fprintf(stderr, "biosketch: bad trace: %s\n", t.error().message().c_str());
    return std::nullopt;
  }
  return std::move(*t);
}

}  // namespace bs::app
