#include "util/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

namespace bs::test {

ImageCompareResult compare_images(const RgbaImage& actual, const RgbaImage& expected, const ImageCompareSettings& s) {
  ImageCompareResult r;
  const std::size_t n = std::size_t(std::max(actual.width, 0)) * std::size_t(std::max(actual.height, 0));
  if (actual.width != expected.width || actual.height != expected.height) {
    r.message = "sizes differ: " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " vs " +
                std::to_string(expected.width) + "x" + std::to_string(expected.height);
    return r;
  }
  if (actual.pixels.size() != n * 4 || expected.pixels.size() != n * 4) {
    r.message = "pixel buffers do not match their sizes";
    return r;
  }
  std::vector<std::uint8_t> diff(n * 4);
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(actual.pixels[i * 4 + c]) - int(expected.pixels[i * 4 + c]));
      sum += std::uint64_t(d);
      worst = std::max(worst, d);
    }
    r.max_channel_difference = std::max(r.max_channel_difference, worst);
    std::uint8_t* o = &diff[i * 4];
    if (worst > s.channel_threshold) {
      ++r.differing_pixels;
      o[0] = std::uint8_t(std::min(255, 128 + worst));
      o[1] = o[2] = 0;
    } else {
      const std::uint8_t* e = &expected.pixels[i * 4];
      const auto grey = std::uint8_t((int(e[0]) + int(e[1]) + int(e[2])) / 3);
      o[0] = o[1] = o[2] = std::uint8_t(192 + grey / 4);
    }
    o[3] = 255;
  }
  r.differing_fraction = n ? double(r.differing_pixels) / double(n) : 0.0;
  r.mean_abs_error = n ? double(sum) / double(n * 4) : 0.0;
  r.passed = r.differing_fraction <= s.max_differing_fraction && r.mean_abs_error <= s.max_mean_abs_error;
  if (!r.passed) {
    r.message = std::to_string(r.differing_pixels) + " pixels (" + std::to_string(100.0 * r.differing_fraction) +
                "%) differ by more than " + std::to_string(s.channel_threshold) + ", mean abs error " +
                std::to_string(r.mean_abs_error) + ", max channel difference " +
                std::to_string(r.max_channel_difference);
    if (!s.diff_path.empty()) {
      if (auto w = write_png(s.diff_path, actual.width, actual.height, diff); w)
        r.message += "; diff image: " + s.diff_path.string();
      else
        r.message += "; could not write the diff image: " + w.error();
    }
  }
  return r;
}

}  // namespace bs::test
