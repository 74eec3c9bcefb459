#include "core/paths.hpp"

#include <cstdlib>
#include <system_error>

#include "biosketch_version.hpp"

namespace bs {

namespace {

bool has_data(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_directory(p / "content", ec) && std::filesystem::is_directory(p / "ui", ec);
}

}  // namespace

std::filesystem::path data_root() {
  if (const char* env = std::getenv("BIOSKETCH_DATA"); env && *env && has_data(env)) return env;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (auto p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (has_data(p)) return p;
  return BIOSKETCH_SOURCE_DIR;
}

}  // namespace bs
