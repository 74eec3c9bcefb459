#include "ui/utf8.hpp"

namespace bs::ui {

DecodedText decode_utf8(std::string_view bytes, std::size_t max_code_points, bool* truncated) {
  DecodedText out;
  if (truncated) *truncated = false;
  const auto* s = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t n = bytes.size();
  std::size_t i = 0;
  while (i < n) {
    if (out.code_points.size() >= max_code_points) {
      if (truncated) *truncated = true;
      break;
    }
    out.offsets.push_back(std::uint32_t(i));
    const unsigned char b = s[i];
    if (b < 0x80) {
      out.code_points.push_back(b);
      ++i;
      continue;
    }
    // The lead byte gives the length and the range the second byte must lie in (which
    // rules out overlong forms, surrogates and values past U+10FFFF in one check).
    int length = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    char32_t cp = 0;
    if (b >= 0xC2 && b <= 0xDF) {
      length = 2, cp = b & 0x1F;
    } else if (b >= 0xE0 && b <= 0xEF) {
      length = 3, cp = b & 0x0F;
      if (b == 0xE0) lo = 0xA0;
      if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      length = 4, cp = b & 0x07;
      if (b == 0xF0) lo = 0x90;
      if (b == 0xF4) hi = 0x8F;
    }
    if (length == 0) {  // a continuation byte or an invalid lead byte: one U+FFFD for it
      out.code_points.push_back(kReplacementCharacter);
      ++i;
      continue;
    }
    std::size_t k = 1;
    for (; k < std::size_t(length) && i + k < n; ++k) {
      const unsigned char c = s[i + k];
      if (c < lo || c > hi) break;
      cp = (cp << 6) | (c & 0x3F);
      lo = 0x80, hi = 0xBF;
    }
    // A sequence cut short is one maximal subpart: one U+FFFD, decoding resumes at the
    // byte that broke it.
    out.code_points.push_back(k == std::size_t(length) ? cp : kReplacementCharacter);
    i += k;
  }
  out.offsets.push_back(std::uint32_t(i));
  return out;
}

}  // namespace bs::ui
