# Each subcommand is one app/cmd_*.cpp that registers itself (see command.hpp); every
# app/*.cpp belongs to the executable.
file(GLOB DUET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(duet ${DUET_APP_SOURCES})
target_include_directories(duet PRIVATE ${DUET_ROOT})
target_link_libraries(duet PRIVATE duet_model duet_viz duet_timing duet_seed duet_bounds duet_search duet_pipeline duet_layout duet_bench CLI11::CLI11)
