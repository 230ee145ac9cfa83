# Bench support: random problems and plans for the benchmark commands (duet bench-*) and the
# tests. Not part of the production libraries; every bench/*.cpp belongs to this library.
file(GLOB DUET_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(duet_bench_support STATIC ${DUET_BENCH_SOURCES})
target_include_directories(duet_bench_support PUBLIC ${DUET_ROOT})
target_link_libraries(duet_bench_support PUBLIC duet_model)
