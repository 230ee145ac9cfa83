# Solving as a library call: solve() and reproduce() compose every solver family.
add_library(duet_pipeline STATIC methods.cpp solve.cpp stages.cpp reproduce.cpp)
target_link_libraries(duet_pipeline PUBLIC duet_model duet_solver_common duet_timing duet_seed duet_bounds duet_search
                                           duet_optimal)
