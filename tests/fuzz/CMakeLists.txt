# libFuzzer targets, one per parser (DUET_FUZZ=ON with clang++; scripts/fuzz.sh builds them in
# build-fuzz/ and runs them). Each is its check fuzz_NAME.cpp (fuzz_checks.hpp) behind the shared
# libFuzzer entry; the unit tests replay the committed corpora through the same checks
# (tests/fuzz_replay/).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] DUET_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT DUET_HAVE_LIBFUZZER)
  message(FATAL_ERROR "DUET_FUZZ: clang++ cannot link -fsanitize=fuzzer (Debian package "
                      "libclang-rt-14-dev; scripts/setup.sh installs it)")
endif()
foreach(name instance plan timed_event multi_chain tsplib cache)
  add_executable(fuzz_${name} libfuzzer_main.cpp fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${DUET_ROOT})
  target_link_libraries(fuzz_${name} PRIVATE duet_model)
  target_compile_definitions(fuzz_${name} PRIVATE DUET_SOURCE_DIR="${DUET_ROOT}"
                                                  DUET_FUZZ_CHECK=check_${name}_input)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The timing targets solve what they parse and cross-check tiny problems by brute force.
target_sources(fuzz_timed_event PRIVATE ${DUET_ROOT}/tests/timing/brute_force.cpp)
target_sources(fuzz_multi_chain PRIVATE ${DUET_ROOT}/tests/timing/multi_chain_brute_force.cpp)
target_link_libraries(fuzz_timed_event PRIVATE duet_timing)
target_link_libraries(fuzz_multi_chain PRIVATE duet_timing)
