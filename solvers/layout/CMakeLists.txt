# Cell layout design: the layout's variables and region (layout.hpp), the proxy, the global
# stage (NLopt, grid), the fixed-sequence NLP and its two local solvers (Ipopt, NLopt's SLSQP),
# and the driver that verifies the chosen cell.
add_library(duet_layout STATIC layout.cpp proxy.cpp global.cpp nlp.cpp ipopt.cpp slsqp.cpp
                               design.cpp)
target_link_libraries(duet_layout PUBLIC duet_model duet_solver_common duet_bounds duet_pipeline
                                         PkgConfig::NLOPT PkgConfig::IPOPT)
