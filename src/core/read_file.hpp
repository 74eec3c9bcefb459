#pragma once
// Reading a whole input file (a trace, a scene) with a size cap, for formats that parse
// text: a huge regular file is refused before reading, and the read itself stops past the
// cap, since st_size lies for pipes and /proc files. Errors are reasons without the file's
// label ("cannot read /x: it is a directory", "the file is 9 bytes, more than the 8 MiB
// limit"): each loader puts them in its own message form.
#include <cstdint>
#include <expected>
#include <filesystem>
#include <string>

namespace bs {

std::expected<std::string, std::string> read_file_capped(const std::filesystem::path& path, std::uintmax_t max_bytes);

}  // namespace bs
