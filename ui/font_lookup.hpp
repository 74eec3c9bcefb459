#pragma once
// Finding the UI's font file: the family through fontconfig first (what the system's
// font configuration says best matches it), then a fixed list of paths where Debian's
// fonts-dejavu-core puts it, for systems where fontconfig has no configuration (a bare
// kiosk image). The first candidate that exists is returned; the text engine
// (ui/text.hpp) then checks that FreeType can open it.
#include <optional>
#include <string>
#include <vector>

namespace bs::ui {

struct FontLookup {
  std::string family = "DejaVu Sans";
  bool use_fontconfig = true;
  std::vector<std::string> fallback_paths = default_font_paths();

  // Debian's paths of DejaVu Sans (fonts-dejavu-core), then of two other common sans fonts.
  static std::vector<std::string> default_font_paths();
};

// The font file to use, or nullopt when neither fontconfig nor any fallback path has one.
// `looked_at` (when given) receives what was tried, for the message a caller logs.
std::optional<std::string> find_font_file(const FontLookup& lookup, std::string* looked_at = nullptr);

}  // namespace bs::ui
