#pragma once
// Shader sources: the GLSL files of shaders/ are built into the binary
// (embedded_shader, generated at build time) and `#include "path"` lines are expanded
// here, so stages share code (shaders/include/*.glsl) without a data directory.
//
// expand_includes: an include line is `#include "relative/path"` alone on its line;
// paths are relative to shaders/. Each file is included at most once per stage (a
// second include of it expands to nothing, so include guards are not needed), and a
// `#line` directive after each expansion keeps compiler messages pointing at the
// right line of the including file. Unknown files and nesting deeper than 16 are errors.
#include <expected>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace bs {

// The bytes of shaders/<name>, or nullopt.
std::optional<std::string_view> embedded_shader(std::string_view name);

using ShaderLookup = std::function<std::optional<std::string_view>(std::string_view name)>;

std::expected<std::string, std::string> expand_includes(std::string_view name, const ShaderLookup& lookup);
// With the embedded shaders.
std::expected<std::string, std::string> shader_source(std::string_view name);

}  // namespace bs
