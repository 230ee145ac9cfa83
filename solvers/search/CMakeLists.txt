# Search on the exact asynchronous makespan: the plan timer, the memetic search, its start plans.
add_library(duet_search STATIC plan_timer.cpp memetic.cpp seeding.cpp)
target_link_libraries(duet_search PUBLIC duet_model duet_solver_core duet_timing duet_bounds)
