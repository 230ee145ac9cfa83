# Exact timing of fixed sequences (model.md 4a): the coordination-diagram solver and the CBC
# MILP (the brute-force references are in tests/timing/).
file(GLOB DUET_TIMING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(duet_timing STATIC ${DUET_TIMING_SOURCES})
target_include_directories(duet_timing PUBLIC ${DUET_ROOT})
target_link_libraries(duet_timing PUBLIC duet_model duet_solver_common PkgConfig::COIN)
