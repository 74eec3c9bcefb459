#pragma once
// A linked GLES 3.0 program built from two embedded shader files (render/shader_source.hpp).
// Owns the GL object: create and destroy on the render thread only.
#include <expected>
#include <string>
#include <string_view>

#include <GLES3/gl3.h>

namespace bs {

class GlProgram {
public:
  GlProgram() = default;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  GlProgram(GlProgram&& o) noexcept : m_id(o.m_id) { o.m_id = 0; }
  GlProgram& operator=(GlProgram&& o) noexcept;
  ~GlProgram();

  // Messages name the files and carry the driver's compile/link log.
  static std::expected<GlProgram, std::string> build(std::string_view vertex_file, std::string_view fragment_file);

  GLuint id() const { return m_id; }
  GLint uniform(const char* name) const { return glGetUniformLocation(m_id, name); }

private:
  explicit GlProgram(GLuint id) : m_id(id) {}
  GLuint m_id = 0;
};

}  // namespace bs
