// Fuzz target: the relation cache reader (read_relation_cache, model/conflict_cache.hpp)
// against the layout and key of tests/data/tiny.json's relation. A cache file is never trusted
// unless intact: a file the reader accepts must make a relation (from_cached_bits) that
// answers look-ups; every other file must be rejected with a reason (one printable line of sane
// length), without throwing.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "model/conflict.hpp"
#include "model/conflict_cache.hpp"
#include "model/instance.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"

using namespace duet;

namespace {

struct Fixture {
  Instance instance = Instance::load(std::string(DUET_SOURCE_DIR) + "/tests/data/tiny.json");
  ConflictOptions options;
  ConflictRelation::Layout layout = ConflictRelation::layout(instance, options);
  std::uint64_t key = ConflictRelation::cache_key(instance, options);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

int duet::fuzz::check_cache_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::run([&] {
    Fixture& f = fixture();
    fuzz::expect_no_error("reading a cache file", [&] {
      std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
      std::vector<std::uint64_t> bits;
      const std::string problem = read_relation_cache(in, f.layout, f.key, bits);
      if (!problem.empty()) return fuzz::check_message_text(problem);  // a reason, one line
      const auto rel =
          ConflictRelation::from_cached_bits(f.instance, f.options, std::move(bits), 0);
      for (std::uint32_t u = 0; u < static_cast<std::uint32_t>(f.instance.nodes(0).size()); ++u)
        (void)rel->conflict(ArmState{static_cast<int>(u), static_cast<int>(u)}, ArmState{0, 0});
    });
  });
}
