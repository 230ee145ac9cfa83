# Each subcommand is one app/cmd_*.cpp that registers itself (see command.hpp).
file(GLOB DUET_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(duet main.cpp common.cpp ${DUET_COMMANDS})
target_include_directories(duet PRIVATE ${DUET_ROOT})
target_link_libraries(duet PRIVATE duet_model duet_timing duet_paper duet_bounds duet_search CLI11::CLI11)
