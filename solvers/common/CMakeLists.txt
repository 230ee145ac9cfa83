# What every solver family shares: CLP and CBC under termination conditions (core/), the plan
# crossover.
add_library(duet_solver_common STATIC crossover.cpp coin_stop.cpp)
target_include_directories(duet_solver_common PUBLIC ${DUET_ROOT})
target_link_libraries(duet_solver_common PUBLIC duet_model PkgConfig::COIN)
