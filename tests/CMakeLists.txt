# Every tool a test runs is found here, at configure time: a missing one stops configuration
# (with -DBUILD_TESTING=OFF nothing is checked), so that no test can pass or be skipped for
# want of its tool. scripts/setup.sh installs them all.
function(duet_require_tool var tool package why)
  find_program(${var} NAMES ${tool} PATHS /usr/sbin /sbin)
  if(NOT ${var})
    message(FATAL_ERROR "The tests need `${tool}` (${why}): install the Debian package ${package} "
                        "(bash scripts/setup.sh), or configure with -DBUILD_TESTING=OFF")
  endif()
endfunction()
duet_require_tool(DUET_PYTHON3 python3 python3
                  "scripts/check_mtsplib.py and scripts/recheck/test_mtsp_glpk.py")
duet_require_tool(DUET_PARALLEL parallel parallel "duet sweep local in the [sweep] tests")
duet_require_tool(DUET_TIMEOUT timeout coreutils "the CLI tests' signals and limits")
duet_require_tool(DUET_GIT git git "the docs check: a table's stamp against its code's history")
# The [slurm] test: scripts/slurm_local.sh starts munged, slurmctld and slurmd; the test submits
# with sbatch and watches and stops the job with squeue and scancel.
foreach(tool sbatch squeue scancel sinfo slurmctld slurmd)
  string(TOUPPER "DUET_${tool}" var)
  duet_require_tool(${var} ${tool} slurm-wlm "the [slurm] test, scripts/slurm_local.sh")
endforeach()
duet_require_tool(DUET_MUNGED munged munge "the [slurm] test, scripts/slurm_local.sh")
duet_require_tool(DUET_RUNUSER runuser util-linux "scripts/slurm_local.sh starts munged with it")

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
# The fuzz targets' per-input checks (fuzz/fuzz_NAME.cpp), which fuzz_replay/ runs on the
# committed corpora in both builds.
file(GLOB DUET_FUZZ_CHECKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.cpp)
add_executable(duet_tests main.cpp ${DUET_TEST_SOURCES} ${DUET_FUZZ_CHECKS})
target_include_directories(duet_tests PRIVATE ${DUET_ROOT})
target_link_libraries(duet_tests PRIVATE duet_model duet_viz duet_timing duet_seed duet_bounds duet_search duet_optimal duet_pipeline duet_layout duet_bench Catch2::Catch2)
# The independent re-check (scripts/recheck): required whenever the tests are built.
target_compile_definitions(duet_tests PRIVATE
  DUET_SOURCE_DIR="${DUET_ROOT}" DUET_BINARY="$<TARGET_FILE:duet>"
  DUET_MTSP_GLPK="$<TARGET_FILE:mtsp_glpk>" DUET_PYTHON3="${DUET_PYTHON3}")
add_dependencies(duet_tests duet mtsp_glpk)

# Every entry fails when its filter matches no test (-w NoTests: Catch2 v2 exits 0 otherwise).
if(DUET_SANITIZE)
  # The sanitizer build (build-asan) runs only the tests tagged [fast]: the parsers, timing on
  # small problems and its cross-checks, the verifier, the CLI's error paths, the committed fuzz
  # corpora; not the long search and pipeline runs. A sanitizer report aborts (so a CLI test
  # sees a signal, not an exit code it may expect).
  foreach(tag model timing seed bounds search optimal layout sweep app)
    add_test(NAME fast-${tag} COMMAND duet_tests "[fast][${tag}]" -w NoTests)
    set_tests_properties(fast-${tag} PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=abort_on_error=1:detect_leaks=1;UBSAN_OPTIONS=abort_on_error=1:print_stacktrace=1")
  endforeach()
else()
  foreach(tag model timing seed bounds search optimal pipeline layout sweep app slurm)
    add_test(NAME ${tag} COMMAND duet_tests "[${tag}]" -w NoTests)
  endforeach()
  # The measured tables of README.md and papers/: stamped, in one document, current against the
  # code they measure (scripts/check_docs.py; reads the docs and git, runs nothing long), and the
  # check itself on a fixture repository.
  add_test(NAME docs COMMAND ${DUET_PYTHON3} ${DUET_ROOT}/scripts/check_docs.py --root ${DUET_ROOT})
  # The folders' layering (no upward include, no cycle; README "Layout").
  add_test(NAME layers COMMAND ${DUET_PYTHON3} ${DUET_ROOT}/scripts/check_layers.py --root ${DUET_ROOT})
  add_test(NAME docs-fixture COMMAND ${DUET_PYTHON3} ${DUET_ROOT}/scripts/test_check_docs.py)
  # GLPK re-check against a Python enumeration, eil51, bad input
  add_test(NAME recheck COMMAND ${DUET_PYTHON3} ${DUET_ROOT}/scripts/recheck/test_mtsp_glpk.py
                                $<TARGET_FILE:mtsp_glpk> ${DUET_ROOT})
endif()

if(DUET_FUZZ)
  add_subdirectory(fuzz)
endif()
