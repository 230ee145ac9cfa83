# The seed paper's pipeline: synchronized plans and their GA, the partially asynchronous
# heuristic (Chung and Hwang 2020, Eq. 1-11).
add_library(duet_paper STATIC sync_plan.cpp sync_ga.cpp paper_heuristic.cpp)
target_link_libraries(duet_paper PUBLIC duet_model duet_solver_core)
