# The seed paper's methods (papers/model.md): synchronized plans and their GA, the partially
# asynchronous heuristic (Eq. 1-11).
add_library(duet_seed STATIC sync_plan.cpp sync_ga.cpp paper_heuristic.cpp)
target_link_libraries(duet_seed PUBLIC duet_model duet_solver_common)
