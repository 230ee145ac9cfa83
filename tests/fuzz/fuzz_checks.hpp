#pragma once
// The per-input check of every fuzz target, one in each tests/fuzz/fuzz_TARGET.cpp: parse one
// input and check what an accepted one gives (README, "Fuzzing"). Each returns 0 or throws
// fuzz::Finding (fuzz_common.hpp); a crash or a sanitizer report aborts. libFuzzer calls one
// through libfuzzer_main.cpp; the replay test (tests/fuzz_replay/test_fuzz_replay.cpp) runs
// every check on every file of its committed corpus tests/fuzz/corpus/TARGET/.
#include <cstddef>
#include <cstdint>

namespace duet::fuzz {

int check_instance_input(const std::uint8_t* data, std::size_t size);
int check_plan_input(const std::uint8_t* data, std::size_t size);
int check_timed_event_input(const std::uint8_t* data, std::size_t size);
int check_multi_chain_input(const std::uint8_t* data, std::size_t size);
int check_tsplib_input(const std::uint8_t* data, std::size_t size);
int check_cache_input(const std::uint8_t* data, std::size_t size);

}  // namespace duet::fuzz
