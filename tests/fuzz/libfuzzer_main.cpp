// The libFuzzer entry of one fuzz target: DUET_FUZZ_CHECK names its check (fuzz_checks.hpp;
// tests/fuzz/CMakeLists.txt). A finding is printed and aborts, so libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    return duet::fuzz::DUET_FUZZ_CHECK(data, size);
  } catch (const duet::fuzz::Finding& f) {
    std::fprintf(stderr, "duet fuzz finding: %s\n", f.what.c_str());
    std::abort();
  }
}
