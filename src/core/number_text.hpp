#pragma once
// Numbers and strings as text for files and messages: traces, action values, scene files,
// the JSON reader's refusals. Shortest round-trip spelling (std::to_chars), so a value
// written and read back is the same bit pattern, and a strict reader that refuses
// anything but one whole finite decimal number.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace bs {

// Shortest text that reads back as exactly `v` ("0.4", "1e-07", "nan" for NaN).
std::string format_double(double v);
// Shortest text that reads back as exactly `v` when parsed as a double and narrowed to
// float; falls back to the double spelling of `v` in the rare case that the shortest
// float spelling would round twice to a neighbour.
std::string format_float(float v);
// A whole, finite decimal number (no leading/trailing spaces, no "nan"/"inf"), or nothing.
std::optional<double> parse_finite_number(std::string_view text);

// `"text"` for messages, cut to `max_chars` with "..." so a huge string cannot flood a log.
std::string quoted_excerpt(std::string_view text, std::size_t max_chars = 60);
// Whether `text` is well-formed UTF-8 (what a JSON string may hold).
bool is_valid_utf8(std::string_view text);

}  // namespace bs
