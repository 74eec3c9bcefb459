#pragma once
// Shared by the render tests: one EGL surfaceless context per suite (Mesa llvmpipe here),
// capped at OpenGL ES 3.0 with MESA_GLES_VERSION_OVERRIDE (set by CTest, and here for
// direct runs), rendering into an OffscreenTarget; pixel helpers.
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <GLES3/gl3.h>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>

#include "platform/egl_surfaceless.hpp"
#include "render/offscreen_target.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "util/image_compare.hpp"

namespace bs::test_render {

class RenderTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    // Before the first EGL call: ES 3.0 as on the boards, and no shader cache writes.
    ::setenv("MESA_GLES_VERSION_OVERRIDE", "3.0", 0);
    ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 0);
    auto ctx = EglSurfacelessContext::create();
    if (!ctx) {
      s_error = ctx.error();
      return;
    }
    s_ctx.emplace(std::move(*ctx));
  }
  static void TearDownTestSuite() { s_ctx.reset(); }
  void SetUp() override { ASSERT_TRUE(s_ctx.has_value()) << "EGL surfaceless: " << s_error; }

  static RgbaImage render(Renderer& r, const draw::Frame& in) {
    OffscreenTarget target;
    auto ok = target.create(in.size.x, in.size.y);
    EXPECT_TRUE(ok.has_value()) << ok.error();
    target.bind();
    r.draw(in);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return {in.size.x, in.size.y, target.read_rgba()};
  }
  static RgbaImage render_once(const draw::Frame& in) {
    Renderer r;
    auto ok = r.init();
    EXPECT_TRUE(ok.has_value()) << ok.error();
    return render(r, in);
  }

  static inline std::optional<EglSurfacelessContext> s_ctx;
  static inline std::string s_error;
};

inline float luminance(const RgbaImage& img, int x, int y) {
  const std::uint8_t* p = &img.pixels[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 4];
  return (0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]) / 255.0f;
}

inline glm::vec3 rgb(const RgbaImage& img, glm::vec2 px) {
  const std::uint8_t* p = &img.pixels[(std::size_t(px.y) * std::size_t(img.width) + std::size_t(px.x)) * 4];
  return glm::vec3(p[0], p[1], p[2]) / 255.0f;
}

inline std::string artifact(const std::string& name) {
  return (std::filesystem::temp_directory_path() / name).string();
}

}  // namespace bs::test_render
