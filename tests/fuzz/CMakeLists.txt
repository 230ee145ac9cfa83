# libFuzzer targets, one per parser (DUET_FUZZ=ON with clang++; scripts/fuzz.sh builds them in
# build-fuzz/ and runs them). Not part of the unit tests.
foreach(name instance plan timed_event tsplib cache)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${DUET_ROOT})
  target_link_libraries(fuzz_${name} PRIVATE duet_model)
  target_compile_definitions(fuzz_${name} PRIVATE DUET_SOURCE_DIR="${DUET_ROOT}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The timed-event target solves what it parses and cross-checks tiny problems by brute force.
target_sources(fuzz_timed_event PRIVATE ${DUET_ROOT}/tests/timing/brute_force.cpp)
target_link_libraries(fuzz_timed_event PRIVATE duet_timing)
