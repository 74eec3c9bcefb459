#pragma once
// Image comparison for render tests: two RGBA8 images (rows top-down) match when at most
// `max_differing_fraction` of the pixels have a channel differing by more than
// `channel_threshold`, and the mean absolute channel error is at most
// `max_mean_abs_error`. On failure a diff image is written (when diff_path is set):
// differing pixels red (brighter = larger difference), others a faded grey of `expected`.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/png_io.hpp"

namespace bs::test {

struct ImageCompareSettings {
  int channel_threshold = 8;              // 0..255
  double max_differing_fraction = 0.001;  // of all pixels
  double max_mean_abs_error = 1.0;        // per channel, 0..255
  std::filesystem::path diff_path;        // empty: no diff image
};

struct ImageCompareResult {
  bool passed = false;
  std::size_t differing_pixels = 0;
  double differing_fraction = 0.0;
  double mean_abs_error = 0.0;
  int max_channel_difference = 0;
  std::string message;  // what failed, for the test log
};

ImageCompareResult compare_images(const RgbaImage& actual, const RgbaImage& expected, const ImageCompareSettings& s);

}  // namespace bs::test
