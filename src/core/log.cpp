#include "core/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace bs::log {

namespace {
std::atomic<int> g_level{int(Level::info)};
std::mutex g_mutex;
const char* name(Level l) {
  switch (l) {
    case Level::debug: return "debug";
    case Level::info: return "info";
    case Level::warn: return "warning";
    case Level::error: return "error";
  }
  return "?";
}
}  // namespace

void set_level(Level level) { g_level = int(level); }

void write(Level level, std::string_view message) {
  if (int(level) < g_level.load()) return;
  std::lock_guard lock(g_mutex);
  std::fprintf(stderr, "biosketch: %s: %.*s\n", name(level), int(message.size()), message.data());
}

}  // namespace bs::log
