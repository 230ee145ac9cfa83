#include "core/hash.hpp"

#include <bit>
#include <cstring>

namespace duet {

Hasher& Hasher::bytes(const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h_ ^= p[i];
    h_ *= 0x100000001b3ULL;
  }
  return *this;
}

Hasher& Hasher::f64(double v) {
  if (v == 0.0) v = 0.0;  // -0.0 and 0.0 are the same input
  return u64(std::bit_cast<std::uint64_t>(v));
}

std::uint64_t derive_seed(std::uint64_t seed, std::string_view part) {
  std::uint64_t z = Hasher().str(part).u64(seed).digest();
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::string to_hex(std::uint64_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, v >>= 4) s[static_cast<std::size_t>(i)] = kDigits[v & 0xf];
  return s;
}

}  // namespace duet
