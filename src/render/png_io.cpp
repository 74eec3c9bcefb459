#include "render/png_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>
#include <unistd.h>

namespace bs {

std::expected<void, std::string> write_png(const std::filesystem::path& path, int width, int height,
                                           const std::vector<std::uint8_t>& rgba) {
  if (width < 1 || height < 1) return std::unexpected("empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  if (rgba.size() != std::size_t(width) * std::size_t(height) * 4)
    return std::unexpected("pixel buffer holds " + std::to_string(rgba.size()) + " bytes, expected " +
                           std::to_string(std::size_t(width) * std::size_t(height) * 4));
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid());
  if (!stbi_write_png(tmp.c_str(), width, height, 4, rgba.data(), width * 4)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return std::unexpected(path.string() + ": cannot write (missing folder or no permission?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    return std::unexpected(path.string() + ": cannot rename the temporary file: " + ec.message());
  }
  return {};
}

std::expected<RgbaImage, std::string> load_png(const std::filesystem::path& path) {
  int w = 0, h = 0, n = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) {
    const char* why = stbi_failure_reason();
    return std::unexpected(path.string() + ": " + (why ? why : "cannot read"));
  }
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.pixels.assign(data, data + std::size_t(w) * std::size_t(h) * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace bs
