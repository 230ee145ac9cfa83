# Placeholder until the paper pipeline lands.
add_library(duet_paper INTERFACE)
target_link_libraries(duet_paper INTERFACE duet_model duet_solver_core)
