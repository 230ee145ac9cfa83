# Proven lower bounds (round trip, LP with exact GSEC separation via CLP, branch and cut via
# CBC) and heuristic upper bounds for the routing relaxation.
file(GLOB DUET_BOUNDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(duet_bounds STATIC ${DUET_BOUNDS_SOURCES})
target_include_directories(duet_bounds PUBLIC ${DUET_ROOT})
target_link_libraries(duet_bounds PUBLIC duet_model duet_solver_common PkgConfig::COIN)
