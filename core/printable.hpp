#pragma once
// Input text made safe to show: every message duet prints is one terminal line of valid
// UTF-8, whatever bytes the input held. Control bytes (below 0x20, 0x7f, and the C1 controls
// U+0080..U+009F) and bytes that are not valid UTF-8 are written as \xNN; valid UTF-8 is kept.
#include <cstddef>
#include <string>
#include <string_view>

namespace duet {

// The longest message main() prints (bytes, before the "... (N bytes)" suffix).
inline constexpr std::size_t kMaxMessageBytes = 300;
// The longest piece of input quoted inside a message (a key, a line, a token).
inline constexpr std::size_t kMaxQuotedBytes = 80;

[[nodiscard]] bool is_valid_utf8(std::string_view s);

// `s` with control bytes and invalid UTF-8 escaped as \xNN.
[[nodiscard]] std::string escape_bytes(std::string_view s);

// Escaped, then cut at a character boundary to at most `max_bytes`, with "... (N bytes)"
// appended when cut (N: the length of `s`), so the start of a huge input stays readable.
[[nodiscard]] std::string printable(std::string_view s, std::size_t max_bytes = kMaxQuotedBytes);

// A message for stderr: printable(s, kMaxMessageBytes), so always exactly one line.
[[nodiscard]] inline std::string message_line(std::string_view s) {
  return printable(s, kMaxMessageBytes);
}

}  // namespace duet
