#pragma once
// Logging to stderr with a level threshold. The kiosk runs unattended; systemd's journal
// keeps what is written here.
#include <string_view>

namespace bs::log {

enum class Level { debug = 0, info = 1, warn = 2, error = 3 };

void set_level(Level level);
void write(Level level, std::string_view message);

inline void debug(std::string_view m) { write(Level::debug, m); }
inline void info(std::string_view m) { write(Level::info, m); }
inline void warn(std::string_view m) { write(Level::warn, m); }
inline void error(std::string_view m) { write(Level::error, m); }

}  // namespace bs::log
