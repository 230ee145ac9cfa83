add_library(duet_solver_core INTERFACE)
target_include_directories(duet_solver_core INTERFACE ${DUET_ROOT})
