# One Catch2 binary; each area's tests carry its tag, and CTest runs one entry per tag
# so that `ctest -j2` uses both cores.
file(GLOB_RECURSE DUET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_executable(duet_tests main.cpp ${DUET_TEST_SOURCES})
target_include_directories(duet_tests PRIVATE ${DUET_ROOT})
target_link_libraries(duet_tests PRIVATE duet_model duet_plot duet_timing duet_paper duet_bounds duet_search duet_pipeline duet_bench_support Catch2::Catch2)
target_compile_definitions(duet_tests PRIVATE
  DUET_SOURCE_DIR="${DUET_ROOT}" DUET_BINARY="$<TARGET_FILE:duet>")
add_dependencies(duet_tests duet)

foreach(tag model timing paper bounds search pipeline app)
  add_test(NAME ${tag} COMMAND duet_tests "[${tag}]")
endforeach()
