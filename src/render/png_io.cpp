#include "render/png_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <string>

#include "core/atomic_file.hpp"

namespace bs {

namespace {

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
}

}  // namespace

std::expected<void, std::string> write_png(const std::filesystem::path& path, int width, int height,
                                           const std::vector<std::uint8_t>& rgba) {
  const auto fail = [&](const std::string& why) { return std::unexpected("cannot write " + path.string() + ": " + why); };
  if (width < 1 || height < 1) return fail("empty image (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  if (rgba.size() != std::size_t(width) * std::size_t(height) * 4)
    return fail("pixel buffer holds " + std::to_string(rgba.size()) + " bytes, expected " +
                std::to_string(std::size_t(width) * std::size_t(height) * 4));
  // Encoded in memory, then written by the one atomic writer.
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, width, height, 4, rgba.data(), width * 4))
    return fail("the PNG encoder failed");
  return write_file_atomic(path, png);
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
