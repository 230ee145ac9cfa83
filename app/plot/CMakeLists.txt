# Standalone SVG figures of instances, plans, schedules and coordination diagrams (duet plot).
add_library(duet_plot STATIC svg.cpp figures.cpp)
target_include_directories(duet_plot PUBLIC ${DUET_ROOT})
target_link_libraries(duet_plot PUBLIC duet_model)
