#pragma once
// Where bundled data lives (content/: traces, scenarios, exemplars; ui/: layouts).
// Looked up in order: $BIOSKETCH_DATA, the folder above the executable's (an install or
// a build tree inside the checkout), then the source tree the binary was built from.
#include <filesystem>

namespace bs {

// The folder holding content/ and ui/ (the repository root in a checkout).
std::filesystem::path data_root();
inline std::filesystem::path content_path(const std::filesystem::path& rel) { return data_root() / "content" / rel; }
inline std::filesystem::path ui_path(const std::filesystem::path& rel) { return data_root() / "ui" / rel; }

}  // namespace bs
