# One static library per solver family; each folder owns its CMakeLists.txt.
add_subdirectory(core)
add_subdirectory(timing)
add_subdirectory(paper)
add_subdirectory(bounds)
add_subdirectory(search)
add_subdirectory(pipeline)
add_subdirectory(layout)
add_subdirectory(sweep)
