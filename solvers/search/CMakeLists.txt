# Search on the exact asynchronous makespan: the plan timer, the memetic search, its start plans,
# and its moves (operators/: one move per file, picked up here without listing them).
file(GLOB DUET_SEARCH_OPERATORS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/operators/*.cpp)
add_library(duet_search STATIC plan_timer.cpp memetic.cpp seeding.cpp late_acceptance.cpp
                               ${DUET_SEARCH_OPERATORS})
target_link_libraries(duet_search PUBLIC duet_model duet_solver_common duet_timing duet_bounds)
