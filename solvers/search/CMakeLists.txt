# Placeholder until the search solvers land: an empty library so that everything links.
add_library(duet_search INTERFACE)
target_link_libraries(duet_search INTERFACE duet_model duet_solver_core)
