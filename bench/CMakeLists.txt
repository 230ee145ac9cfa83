# The benchmark driver (duet sweep, duet bench-*): the sweep spec and its jobs, one job's run and
# record, the report over all records, the runners (GNU parallel, Slurm), the bench-* harnesses,
# and the random problems and plans they and the tests time. Every bench/*.cpp belongs to it.
file(GLOB DUET_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(duet_bench STATIC ${DUET_BENCH_SOURCES})
target_include_directories(duet_bench PUBLIC ${DUET_ROOT})
target_link_libraries(duet_bench PUBLIC duet_model duet_pipeline duet_bounds duet_layout duet_viz
                                        CLI11::CLI11)
# The record names the build: version and the commit at configure time (re-read when HEAD moves).
find_package(Git QUIET)
set(DUET_GIT_COMMIT "unknown")
if(GIT_FOUND AND EXISTS ${DUET_ROOT}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD WORKING_DIRECTORY ${DUET_ROOT}
                  OUTPUT_VARIABLE DUET_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  # The documents do not change the build: edits to them (a table just regenerated) leave it
  # clean, as scripts/regenerate_docs.sh allows them.
  execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no -- .
                          ":(exclude)*.md" ":(exclude)papers/tables.json"
                  WORKING_DIRECTORY ${DUET_ROOT} OUTPUT_VARIABLE dirty ERROR_QUIET)
  if(dirty)
    string(APPEND DUET_GIT_COMMIT "-dirty")
  endif()
  if(IS_DIRECTORY ${DUET_ROOT}/.git)  # a worktree's .git is a file: no re-read there
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DUET_ROOT}/.git/HEAD)
    file(READ ${DUET_ROOT}/.git/HEAD head)
    if(head MATCHES "^ref: ([^\n]+)" AND EXISTS ${DUET_ROOT}/.git/${CMAKE_MATCH_1})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                   ${DUET_ROOT}/.git/${CMAKE_MATCH_1})
    endif()
  endif()
endif()
set_source_files_properties(record.cpp PROPERTIES COMPILE_DEFINITIONS
  "DUET_GIT_COMMIT=\"${DUET_GIT_COMMIT}\";DUET_VERSION=\"${PROJECT_VERSION}\"")
