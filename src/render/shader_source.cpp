#include "render/shader_source.hpp"

#include <set>

namespace bs {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The quoted path of an include line, or nullopt when the line is not an include.
std::optional<std::string_view> include_target(std::string_view line, bool& malformed) {
  malformed = false;
  line = trim(line);
  if (!line.starts_with("#include")) return std::nullopt;
  std::string_view rest = trim(line.substr(8));
  if (rest.size() < 2 || rest.front() != '"' || rest.back() != '"') {
    malformed = true;
    return std::nullopt;
  }
  return rest.substr(1, rest.size() - 2);
}

std::expected<void, std::string> expand(std::string_view name, const ShaderLookup& lookup, int depth,
                                        std::set<std::string, std::less<>>& seen, std::string& out) {
  if (depth > 16) return std::unexpected("shaders/" + std::string(name) + ": includes nested deeper than 16");
  const auto text = lookup(name);
  if (!text) return std::unexpected("shaders/" + std::string(name) + ": no such shader file");
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text->size()) {
    std::size_t end = text->find('\n', pos);
    if (end == std::string_view::npos) end = text->size();
    const std::string_view line = text->substr(pos, end - pos);
    ++line_no;
    bool malformed = false;
    if (auto target = include_target(line, malformed)) {
      if (!seen.contains(*target)) {
        seen.emplace(*target);
        if (auto r = expand(*target, lookup, depth + 1, seen, out); !r)
          return std::unexpected(r.error() + "\n  included from shaders/" + std::string(name) + ":" +
                                 std::to_string(line_no));
      }
      out += "#line " + std::to_string(line_no + 1) + "\n";
    } else if (malformed) {
      return std::unexpected("shaders/" + std::string(name) + ":" + std::to_string(line_no) +
                             ": malformed #include (expected #include \"path\")");
    } else {
      out.append(line);
      out += '\n';
    }
    pos = end + 1;
  }
  return {};
}

}  // namespace

std::expected<std::string, std::string> expand_includes(std::string_view name, const ShaderLookup& lookup) {
  std::string out;
  std::set<std::string, std::less<>> seen{std::string(name)};
  if (auto r = expand(name, lookup, 0, seen, out); !r) return std::unexpected(r.error());
  return out;
}

std::expected<std::string, std::string> shader_source(std::string_view name) {
  return expand_includes(name, [](std::string_view n) { return embedded_shader(n); });
}

}  // namespace bs
