#Standalone SVG figures of instances, plans, schedules and coordination diagrams(duet plot,
#duet sweep report).
add_library(duet_viz STATIC svg.cpp figures.cpp)
    target_include_directories(duet_viz PUBLIC ${DUET_ROOT})
        target_link_libraries(duet_viz PUBLIC duet_model)
