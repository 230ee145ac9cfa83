# One static library per solver family; each folder owns its CMakeLists.txt.
add_subdirectory(common)
add_subdirectory(timing)
add_subdirectory(seed)
add_subdirectory(bounds)
add_subdirectory(optimal)
add_subdirectory(search)
add_subdirectory(pipeline)
add_subdirectory(layout)
