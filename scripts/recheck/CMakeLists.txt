# mtsp_glpk: an independent re-check of min-max mTSP optimality claims with GLPK (see the
# header of mtsp_glpk.cpp). Required when the tests are built (they run it: CTest `recheck`,
# the [sweep] test of check_mtsplib.py --glpk); with -DBUILD_TESTING=OFF it is optional and
# skipped without GLPK (Debian: libglpk-dev). Also builds on its own: cmake -S scripts/recheck
# (then GLPK is required).
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.20)
  project(mtsp_glpk LANGUAGES CXX)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(MTSP_GLPK_REQUIRED ON)
else()
  set(MTSP_GLPK_REQUIRED ${BUILD_TESTING})
endif()

find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY glpk)
if(GLPK_INCLUDE_DIR AND GLPK_LIBRARY)
  add_executable(mtsp_glpk mtsp_glpk.cpp)
  target_compile_features(mtsp_glpk PRIVATE cxx_std_20)
  target_include_directories(mtsp_glpk PRIVATE ${GLPK_INCLUDE_DIR})
  target_link_libraries(mtsp_glpk PRIVATE ${GLPK_LIBRARY})
elseif(MTSP_GLPK_REQUIRED)
  message(FATAL_ERROR "GLPK not found (glpk.h, libglpk): the tests run mtsp_glpk, the GLPK "
                      "re-check; install the Debian package libglpk-dev (bash scripts/setup.sh), "
                      "or configure with -DBUILD_TESTING=OFF")
else()
  message(STATUS "GLPK not found (glpk.h, libglpk; Debian: libglpk-dev): skipping mtsp_glpk "
                 "(BUILD_TESTING is OFF)")
endif()
