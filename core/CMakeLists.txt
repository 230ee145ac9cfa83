# What every library of duet shares, none of it about cells or solvers: the errors and exit
# codes, solve statuses and termination conditions, options tables, units, limits, the RNG,
# hashing, safe printing of input, JSON input helpers and files.
add_library(duet_core STATIC options.cpp printable.cpp hash.cpp files.cpp json_input.cpp)
target_include_directories(duet_core PUBLIC ${DUET_ROOT})
target_link_libraries(duet_core PUBLIC nlohmann_json::nlohmann_json)
