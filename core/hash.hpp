#pragma once
// A stable 64-bit hash (FNV-1a over bytes) for cache keys, instance fingerprints and seeds.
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

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::string to_hex(std::uint64_t v);

// The seed of one part of a solve (the GA, the relaxation's start tours, the bound, the
// search, ...), derived from the user's seed and the part's name: FNV-1a of the name and
// the seed, then splitmix64's finalizer, so that the parts' random streams are unrelated
// to each other and to neighbouring user seeds (seed + 1 would shift one part onto
// another's stream). papers/formats.md lists the names.
std::uint64_t derive_seed(std::uint64_t seed, std::string_view part);

}  // namespace duet
