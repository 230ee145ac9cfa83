#include "core/printable.hpp"

#include <cstdint>

namespace duet {
namespace {

// Length of the valid UTF-8 sequence at s[k] (1 to 4), or 0 if the bytes there are not one.
std::size_t utf8_length(std::string_view s, std::size_t k) {
  const auto byte = [&](std::size_t i) { return static_cast<std::uint8_t>(s[i]); };
  const std::uint8_t b = byte(k);
  if (b < 0x80) return 1;
  std::size_t n = 0;
  std::uint8_t lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3;
    if (b == 0xE0) lo = 0xA0;  // no overlong forms
    if (b == 0xED) hi = 0x9F;  // no surrogates
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4;
    if (b == 0xF0) lo = 0x90;
    if (b == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (k + n > s.size()) return 0;
  if (byte(k + 1) < lo || byte(k + 1) > hi) return 0;
  for (std::size_t i = 2; i < n; ++i)
    if (byte(k + i) < 0x80 || byte(k + i) > 0xBF) return 0;
  return n;
}

bool is_control(std::string_view s, std::size_t k, std::size_t len) {
  const auto b = static_cast<std::uint8_t>(s[k]);
  if (len == 1) return b < 0x20 || b == 0x7F;
  // C1 controls U+0080..U+009F (e.g. U+009B, a terminal's CSI) are encoded C2 80..C2 9F.
  return len == 2 && b == 0xC2 && static_cast<std::uint8_t>(s[k + 1]) <= 0x9F;
}

void append_escaped_byte(std::string& out, char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto b = static_cast<std::uint8_t>(c);
  out += "\\x";
  out += kHex[b >> 4];
  out += kHex[b & 0xF];
}

// Appends the printable form of the character at s[k] to `out`; returns its input length.
std::size_t append_unit(std::string& out, std::string_view s, std::size_t k) {
  const std::size_t len = utf8_length(s, k);
  if (len == 0) {
    append_escaped_byte(out, s[k]);
    return 1;
  }
  if (is_control(s, k, len)) {
    for (std::size_t i = 0; i < len; ++i) append_escaped_byte(out, s[k + i]);
  } else {
    out.append(s.substr(k, len));
  }
  return len;
}

}  // namespace

bool is_valid_utf8(std::string_view s) {
  for (std::size_t k = 0; k < s.size();) {
    const std::size_t len = utf8_length(s, k);
    if (len == 0) return false;
    k += len;
  }
  return true;
}

std::string escape_bytes(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t k = 0; k < s.size();) k += append_unit(out, s, k);
  return out;
}

std::string printable(std::string_view s, std::size_t max_bytes) {
  std::string out;
  std::string unit;
  for (std::size_t k = 0; k < s.size();) {
    unit.clear();
    const std::size_t used = append_unit(unit, s, k);
    if (out.size() + unit.size() > max_bytes) {
      out += "... (" + std::to_string(s.size()) + " bytes)";
      return out;
    }
    out += unit;
    k += used;
  }
  return out;
}

}  // namespace duet
