#include "render/gl_program.hpp"

#include <vector>

#include "render/shader_source.hpp"

namespace bs {
namespace {

std::string info_log(GLuint obj, bool is_program) {
  GLint len = 0;
  if (is_program) glGetProgramiv(obj, GL_INFO_LOG_LENGTH, &len);
  else glGetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
  if (len <= 1) return "(no log)";
  std::vector<char> buf(std::size_t(len) + 1, '\0');
  if (is_program) glGetProgramInfoLog(obj, len, nullptr, buf.data());
  else glGetShaderInfoLog(obj, len, nullptr, buf.data());
  return std::string(buf.data());
}

std::expected<GLuint, std::string> compile(GLenum stage, std::string_view file) {
  auto src = shader_source(file);
  if (!src) return std::unexpected(src.error());
  const GLuint s = glCreateShader(stage);
  if (!s) return std::unexpected("shaders/" + std::string(file) + ": glCreateShader failed (no current GL context?)");
  const char* text = src->c_str();
  const GLint len = GLint(src->size());
  glShaderSource(s, 1, &text, &len);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    std::string log = info_log(s, false);
    glDeleteShader(s);
    return std::unexpected("shaders/" + std::string(file) + " does not compile:\n" + log);
  }
  return s;
}

}  // namespace

GlProgram& GlProgram::operator=(GlProgram&& o) noexcept {
  if (this != &o) {
    if (m_id) glDeleteProgram(m_id);
    m_id = o.m_id;
    o.m_id = 0;
  }
  return *this;
}

GlProgram::~GlProgram() {
  if (m_id) glDeleteProgram(m_id);
}

std::expected<GlProgram, std::string> GlProgram::build(std::string_view vertex_file, std::string_view fragment_file) {
  auto vs = compile(GL_VERTEX_SHADER, vertex_file);
  if (!vs) return std::unexpected(vs.error());
  auto fs = compile(GL_FRAGMENT_SHADER, fragment_file);
  if (!fs) {
    glDeleteShader(*vs);
    return std::unexpected(fs.error());
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, *vs);
  glAttachShader(p, *fs);
  glLinkProgram(p);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::string log = info_log(p, true);
    glDeleteProgram(p);
    return std::unexpected("shaders/" + std::string(vertex_file) + " + shaders/" + std::string(fragment_file) +
                           " do not link:\n" + log);
  }
  return GlProgram(p);
}

}  // namespace bs
