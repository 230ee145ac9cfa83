# The exact solver of the whole problem on small cells: branch and bound over partial plans.
add_library(duet_optimal STATIC plan_search.cpp)
target_link_libraries(duet_optimal PUBLIC duet_model duet_timing)
