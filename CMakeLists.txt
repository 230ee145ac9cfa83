cmake_minimum_required(VERSION 3.20)
project(duet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DUET_WERROR "Treat warnings as errors (on in CI)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(DUET_WERROR)
  add_compile_options(-Werror)
endif()

# The test command's second build (build-asan): AddressSanitizer and UBSan (with the double to
# integer overflow check, which g++'s "undefined" leaves out), every report fatal. UBSan's
# null, alignment, object-size and vptr checks are left out: they double g++'s compile time,
# and ASan reports null and out-of-bounds accesses itself. -O1, after the build type's -O3,
# keeps the instrumented tests fast; -g1 gives the reports line numbers.
option(DUET_SANITIZE "Build with -fsanitize=address,undefined (the sanitizer test build)" OFF)
if(DUET_SANITIZE)
  set(DUET_SANITIZERS -fsanitize=address,undefined,float-cast-overflow
                      -fno-sanitize=null,alignment,object-size,vptr)
  add_compile_options(${DUET_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(${DUET_SANITIZERS})
  # g++ warns falsely of uninitialized values in instrumented library code (std::regex in
  # Catch2's main); the normal build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# libFuzzer targets in tests/fuzz (clang++ only; scripts/fuzz.sh): every library gets coverage
# instrumentation and the sanitizers, the targets link libFuzzer's main.
option(DUET_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang++)" OFF)
if(DUET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DUET_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(COIN REQUIRED IMPORTED_TARGET cbc osi-clp cgl)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)  # layout: global and SLSQP stages
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)  # layout: the fixed-sequence NLP

# Every library and the tests include from the repository root: "model/instance.hpp".
set(DUET_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(solvers)
add_subdirectory(viz)
add_subdirectory(bench)
add_subdirectory(app)
include(CTest)  # BUILD_TESTING (default ON): the tests and every tool they run are required
add_subdirectory(scripts/recheck)  # mtsp_glpk: the independent GLPK re-check of B&C optima
if(BUILD_TESTING)
  find_package(Catch2 2 REQUIRED)
  add_subdirectory(tests)
endif()
