#pragma once
// Loads a trace for --replay, printing the precise reason when it is refused (the caller
// then exits with status 2).
#include <optional>
#include <string>

#include "io/trace_file.hpp"

namespace bs::app {

std::optional<Trace> load_trace_or_report(const std::string& path);

}  // namespace bs::app
