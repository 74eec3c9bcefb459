#pragma once
// The one way the program writes a file (traces, recordings, scene files, glTF exports,
// PNG screenshots and frames): whole or not at all. The bytes go to a temporary file in
// the target's directory (".name.tmp.XXXXXX"), which is fsynced and renamed over the
// target, and the directory is fsynced so that the rename itself survives a crash. The
// target therefore always holds the old file or the whole new one; a failure removes the
// temporary file and leaves the target as it was.
//
// The new file keeps the mode of the file it replaces (0644 when there was none: what we
// write are documents to share, not secrets). A symbolic link at `path` is replaced by
// the file, not followed. Errors name the target and the reason from the system:
//   "cannot write out/scene.json: cannot create a temporary file in out: No such file or directory"
#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

namespace bs {

std::expected<void, std::string> write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace bs
