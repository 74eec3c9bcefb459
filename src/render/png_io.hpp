#pragma once
// PNG files for screenshots, replay frames and golden images (stb_image / stb_image_write,
// Debian's compiled libstb). RGBA8, rows top-down.
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>
#include <vector>

namespace bs {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // width * height * 4
};

// Writes atomically (core/atomic_file.hpp), so a reader (a CI job, a kiosk watchdog)
// never sees half a file. Errors name the path.
std::expected<void, std::string> write_png(const std::filesystem::path& path, int width, int height,
                                           const std::vector<std::uint8_t>& rgba);
std::expected<RgbaImage, std::string> load_png(const std::filesystem::path& path);

}  // namespace bs
