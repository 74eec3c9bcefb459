#pragma once
// UTF-8 to code points for text layout (ui/text.hpp). Never fails: every ill-formed
// sequence - a stray continuation byte, a truncated sequence, an overlong form, a
// surrogate, a value above U+10FFFF - becomes one U+FFFD per maximal ill-formed
// subpart (the Unicode Standard's recommended practice, chapter 3 "U+FFFD Substitution
// of Maximal Subparts"), so a bad byte costs one replacement mark and the text after it
// decodes as usual.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace bs::ui {

inline constexpr char32_t kReplacementCharacter = U'\uFFFD';

struct DecodedText {
  std::vector<char32_t> code_points;
  // Byte offset in the input of each code point, plus one past the end: offsets[i] ..
  // offsets[i + 1] are the bytes code point i came from (size() == code_points.size() + 1).
  std::vector<std::uint32_t> offsets;
};

// Decodes at most `max_code_points` code points (the rest of the input is dropped;
// `truncated` says so).
DecodedText decode_utf8(std::string_view bytes, std::size_t max_code_points, bool* truncated = nullptr);

}  // namespace bs::ui
