#include "ui/font_lookup.hpp"

#include <filesystem>
#include <mutex>

#include <fontconfig/fontconfig.h>

namespace bs::ui {
namespace {

bool is_file(const std::string& path) {
  std::error_code ec;
  return !path.empty() && std::filesystem::is_regular_file(path, ec);
}

// fontconfig's best match for a family among scalable fonts, or empty. The default
// configuration is loaded once per process (FcInit reads the font cache; it is not free).
std::string fontconfig_match(const std::string& family) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  static const bool initialised = FcInit() == FcTrue;
  if (!initialised) return {};
  FcPattern* pattern = FcPatternCreate();
  if (!pattern) return {};
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(family.c_str()));
  FcPatternAddBool(pattern, FC_SCALABLE, FcTrue);
  FcConfigSubstitute(nullptr, pattern, FcMatchPattern);
  FcDefaultSubstitute(pattern);
  FcResult result = FcResultNoMatch;
  FcPattern* match = FcFontMatch(nullptr, pattern, &result);
  std::string file;
  if (match) {
    FcChar8* path = nullptr;
    if (FcPatternGetString(match, FC_FILE, 0, &path) == FcResultMatch && path)
      file = reinterpret_cast<const char*>(path);
    FcPatternDestroy(match);
  }
  FcPatternDestroy(pattern);
  return file;
}

}  // namespace

std::vector<std::string> FontLookup::default_font_paths() {
  return {
      "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
      "/usr/local/share/fonts/DejaVuSans.ttf",
      "/usr/share/fonts/truetype/liberation2/LiberationSans-Regular.ttf",
      "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
  };
}

std::optional<std::string> find_font_file(const FontLookup& lookup, std::string* looked_at) {
  std::string tried;
  if (lookup.use_fontconfig) {
    const std::string file = fontconfig_match(lookup.family);
    tried += "fontconfig (\"" + lookup.family + "\")" + (file.empty() ? ": no match" : ": " + file);
    if (is_file(file)) return file;
  }
  for (const std::string& p : lookup.fallback_paths) {
    if (!tried.empty()) tried += ", ";
    tried += p;
    if (is_file(p)) return p;
  }
  if (looked_at) *looked_at = tried.empty() ? "nothing (no fontconfig, no paths)" : tried;
  return std::nullopt;
}

}  // namespace bs::ui
