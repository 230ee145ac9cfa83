# Search on the exact asynchronous makespan: the plan timer and the memetic search.
add_library(duet_search STATIC plan_timer.cpp memetic.cpp)
target_link_libraries(duet_search PUBLIC duet_model duet_solver_core duet_timing)
