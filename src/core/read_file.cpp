#include "core/read_file.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace bs {

namespace {

std::string limit_text(std::uintmax_t max_bytes) {
  return (max_bytes >= (1u << 20) ? std::to_string(max_bytes >> 20) + " MiB" : std::to_string(max_bytes) + " byte") +
         " limit";
}

}  // namespace

std::expected<std::string, std::string> read_file_capped(const std::filesystem::path& path, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return std::unexpected("cannot read " + path.string() + ": it is a directory");
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
      return std::unexpected("the file is " + std::to_string(size) + " bytes, more than the " + limit_text(max_bytes));
  }
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return std::unexpected("cannot read " + path.string() + ": " + std::strerror(errno));
  std::string text;
  std::array<char, 1 << 16> buf;
  bool too_big = false;
  int read_errno = 0;
  for (;;) {
    const std::size_t n = std::fread(buf.data(), 1, buf.size(), f);
    text.append(buf.data(), n);
    if (text.size() > max_bytes) {
      too_big = true;
      break;
    }
    if (n < buf.size()) {
      if (std::ferror(f)) read_errno = errno;
      break;
    }
  }
  std::fclose(f);
  if (read_errno) return std::unexpected("cannot read " + path.string() + ": " + std::strerror(read_errno));
  if (too_big) return std::unexpected("the file is larger than the " + limit_text(max_bytes));
  return text;
}

}  // namespace bs
