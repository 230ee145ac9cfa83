# mtsp_glpk: an independent re-check of min-max mTSP optimality claims with GLPK (see the
# header of mtsp_glpk.cpp). Optional: without GLPK (Debian: libglpk-dev) the target is
# skipped and configuration goes on. Also builds on its own: cmake -S scripts/recheck.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(mtsp_glpk LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_executable(mtsp_glpk mtsp_glpk.cpp)
  target_compile_features(mtsp_glpk PRIVATE cxx_std_20)
  target_include_directories(mtsp_glpk PRIVATE ${GLPK_INCLUDE_DIR})
  target_link_libraries(mtsp_glpk PRIVATE ${GLPK_LIBRARY})
else()
  message(STATUS "GLPK not found (glpk.h, libglpk; Debian: libglpk-dev): skipping mtsp_glpk")
endif()
