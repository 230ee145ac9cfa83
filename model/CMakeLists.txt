# The cell model, the abstract timed-event problem and the routing relaxation: data,
# validation and geometry, no search. Every model/*.cpp belongs to this library.
file(GLOB DUET_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(duet_model STATIC ${DUET_MODEL_SOURCES})
target_include_directories(duet_model PUBLIC ${DUET_ROOT})
target_link_libraries(duet_model PUBLIC duet_core Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
