#pragma once
// Golden images of the render tests (tests/render/golden/NAME.png), compared with the
// tolerance below; BIOSKETCH_UPDATE_GOLDEN=1 rewrites them instead (look at the new PNG
// before committing it). The rendered image is also written to the temp folder
// (bs_NAME.png), and a diff image on failure. Needs BIOSKETCH_RENDER_GOLDEN_DIR.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "render/png_io.hpp"
#include "render_fixture.hpp"
#include "util/image_compare.hpp"

namespace bs::test_render {

inline std::filesystem::path golden_path(const std::string& name) {
  return std::filesystem::path(BIOSKETCH_RENDER_GOLDEN_DIR) / (name + ".png");
}

inline void check_golden(const std::string& name, const RgbaImage& img) {
  ASSERT_TRUE(write_png(artifact("bs_" + name + ".png"), img.width, img.height, img.pixels).has_value());
  const std::filesystem::path golden = golden_path(name);
  if (const char* u = std::getenv("BIOSKETCH_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    ASSERT_TRUE(write_png(golden, img.width, img.height, img.pixels).has_value());
    GTEST_SKIP() << "golden updated: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << "no golden " << golden << " (run with BIOSKETCH_UPDATE_GOLDEN=1)";
  auto expected = load_png(golden);
  ASSERT_TRUE(expected.has_value()) << expected.error();
  test::ImageCompareSettings s;
  // Same Mesa, same pixels; the tolerance absorbs rasteriser rounding across Mesa versions.
  s.channel_threshold = 10;
  s.max_differing_fraction = 0.002;
  s.max_mean_abs_error = 0.5;
  s.diff_path = artifact("bs_" + name + ".diff.png");
  const auto res = test::compare_images(img, *expected, s);
  EXPECT_TRUE(res.passed) << name << ": " << res.message << " (diff image: " << s.diff_path << ")";
}

}  // namespace bs::test_render
