# One Catch2 binary; each area's tests carry its tag, and CTest runs one entry per tag
# so that `ctest -j2` uses both cores.
file(GLOB_RECURSE DUET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
list(FILTER DUET_TEST_SOURCES EXCLUDE REGEX "/tests/fuzz/")  # libFuzzer targets: fuzz/
if(DUET_SANITIZE)
  # The sanitizer build compiles only the files it runs: those with a [fast] test, and the
  # helpers (files without a test case).
  foreach(source ${DUET_TEST_SOURCES})
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})  # tags may change
    file(READ ${source} text)
    if(text MATCHES "TEST_CASE\\(" AND NOT text MATCHES "\\[fast\\]")
      list(REMOVE_ITEM DUET_TEST_SOURCES ${source})
    endif()
  endforeach()
endif()
add_executable(duet_tests main.cpp ${DUET_TEST_SOURCES})
target_include_directories(duet_tests PRIVATE ${DUET_ROOT})
target_link_libraries(duet_tests PRIVATE duet_model duet_plot duet_timing duet_paper duet_bounds duet_search duet_pipeline duet_layout duet_sweep duet_bench_support Catch2::Catch2)
target_compile_definitions(duet_tests PRIVATE
  DUET_SOURCE_DIR="${DUET_ROOT}" DUET_BINARY="$<TARGET_FILE:duet>")
add_dependencies(duet_tests duet)
if(TARGET mtsp_glpk)  # the independent re-check (scripts/recheck), where GLPK is installed
  target_compile_definitions(duet_tests PRIVATE DUET_MTSP_GLPK="$<TARGET_FILE:mtsp_glpk>")
  add_dependencies(duet_tests mtsp_glpk)
endif()

if(DUET_SANITIZE)
  # The sanitizer build (build-asan) runs only the tests tagged [fast]: the parsers, timing on
  # small problems and its cross-checks, the verifier, the CLI's error paths; not the long
  # search and pipeline runs. A sanitizer report aborts (so a CLI test sees a signal, not an
  # exit code it may expect).
  foreach(tag model timing paper bounds search layout sweep app)
    add_test(NAME fast-${tag} COMMAND duet_tests "[fast][${tag}]")
    set_tests_properties(fast-${tag} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1;UBSAN_OPTIONS=abort_on_error=1:print_stacktrace=1")
  endforeach()
else()
  foreach(tag model timing paper bounds search pipeline layout sweep app slurm)
    add_test(NAME ${tag} COMMAND duet_tests "[${tag}]")
  endforeach()
  # The measured tables of README.md and papers/: stamped, in one document, current against the
  # code they measure (scripts/check_docs.py; reads the docs and git, runs nothing long), and the
  # check itself on a fixture repository.
  add_test(NAME docs COMMAND python3 ${DUET_ROOT}/scripts/check_docs.py --root ${DUET_ROOT})
  add_test(NAME docs-fixture COMMAND python3 ${DUET_ROOT}/scripts/test_check_docs.py)
  if(TARGET mtsp_glpk)  # GLPK re-check against a Python enumeration, eil51, bad input
    add_test(NAME recheck COMMAND python3 ${DUET_ROOT}/scripts/recheck/test_mtsp_glpk.py
                                  $<TARGET_FILE:mtsp_glpk> ${DUET_ROOT})
  endif()
endif()

if(DUET_FUZZ)
  add_subdirectory(fuzz)
endif()
