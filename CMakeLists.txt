cmake_minimum_required(VERSION 3.22)
project(ddplan VERSION 0.1.0 LANGUAGES CXX)

# Delayed-decision motion planning (planner/), its actuator bridge (bridge/) and the
# MuJoCo twin of the 1/10-scale car (twin/). See README.md.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DDPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DDPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DDPLAN_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(DDPLAN_BUILD_TWIN "Build the MuJoCo twin (needs libmujoco-dev)" ON)
option(DDPLAN_WITH_IPOPT "Build the Ipopt reference QP backend (ddplan_qp_ipopt)" ON)
option(DDPLAN_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang++)" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# warnings are errors for our own code only (targets opt in through ddplan_warnings)
add_library(ddplan_warnings INTERFACE)
target_compile_options(ddplan_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
                       -Wno-error=deprecated-declarations)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports -Wrestrict falsely inside std::string's operator+ (GCC bug 105329)
  target_compile_options(ddplan_warnings INTERFACE -Wno-restrict)
endif()

if(DDPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # with clang and the fuzz targets on, one build serves both (scripts/test.sh): every object
  # also carries libFuzzer's coverage instrumentation (the sanitizer runtime supplies its hooks
  # for the test binaries), so tests/fuzz links the same libraries instead of compiling the
  # planner a second time
  if(DDPLAN_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(DDPLAN_WITH_IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(bridge)
add_subdirectory(planner)
if(DDPLAN_BUILD_TWIN)
  add_subdirectory(twin)
endif()

# planner/ and bridge/ run on the car: their libraries must never link MuJoCo or GL
# (tests/planner/layering_test.cc checks the includes)
foreach(lib ddplan_planner ddplan_bridge)
  get_target_property(deps ${lib} LINK_LIBRARIES)
  foreach(dep IN LISTS deps)
    if(dep MATCHES "mujoco|OpenGL|EGL|OSMesa|osmesa")
      message(FATAL_ERROR "${lib} links ${dep}: planner/ and bridge/ never use MuJoCo or GL")
    endif()
  endforeach()
endforeach()

if(DDPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
