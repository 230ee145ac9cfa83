#pragma once
// A stable 64-bit hash (FNV-1a over bytes) for cache keys and instance fingerprints.
// Doubles are hashed by their bit pattern, so the key changes with any input bit.
#include <cstdint>
#include <string>
#include <string_view>

namespace duet {

class Hasher {
 public:
  Hasher& bytes(const void* data, std::size_t n);
  Hasher& u64(std::uint64_t v) { return bytes(&v, sizeof v); }
  Hasher& f64(double v);
  Hasher& str(std::string_view s) {
    u64(s.size());
    return bytes(s.data(), s.size());
  }
  [[nodiscard]] std::uint64_t digest() const { return h_; }
  [[nodiscard]] std::string hex() const;

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::string to_hex(std::uint64_t v);

}  // namespace duet
