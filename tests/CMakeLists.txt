# One GoogleTest binary per layer; tests/<layer>/ mirrors the source tree, and each concept's
# test file is named after it (planner/cells/basins.cc → tests/planner/cells/basins_test.cc).
find_package(GTest REQUIRED)
include(GoogleTest)

# Where the source tree and the binaries lie, in one object (tests/test_paths.h), so no other
# test object depends on the clone's path and ccache shares them between clones.
add_library(ddplan_test_paths STATIC test_paths.cc)
target_include_directories(ddplan_test_paths PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ddplan_test_paths PRIVATE
  DDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DDPLAN_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
target_link_libraries(ddplan_test_paths PRIVATE ddplan_warnings)

function(ddplan_layer_tests name)
  cmake_parse_arguments(ARG "" "DIR" "LIBS;EXCLUDE" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DIR}/*.cc)
  foreach(pattern IN LISTS ARG_EXCLUDE)
    list(FILTER srcs EXCLUDE REGEX "${pattern}")
  endforeach()
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ddplan_test_paths GTest::gtest
                        GTest::gtest_main GTest::gmock ddplan_warnings)
  # DDPLAN_WITH_IPOPT only on the files that read it, so the car's build (-DDDPLAN_WITH_IPOPT=OFF)
  # shares every other test object with the full build through ccache
  foreach(src IN LISTS srcs)
    file(STRINGS ${src} reads_ipopt REGEX "DDPLAN_WITH_IPOPT" LIMIT_COUNT 1)
    if(reads_ipopt)
      set_property(SOURCE ${src} APPEND PROPERTY COMPILE_DEFINITIONS
                   DDPLAN_WITH_IPOPT=$<BOOL:${DDPLAN_WITH_IPOPT}>)
    endif()
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

if(DDPLAN_WITH_IPOPT)
  ddplan_layer_tests(planner_tests DIR planner LIBS ddplan_planner ddplan_qp_ipopt)
else()
  ddplan_layer_tests(planner_tests DIR planner LIBS ddplan_planner EXCLUDE "/qp/ipopt/")
endif()
ddplan_layer_tests(bridge_tests DIR bridge LIBS ddplan_bridge)
if(TARGET ddplan_twin)
  set(twin_test_libs ddplan_twin)
  if(DDPLAN_WITH_IPOPT)
    list(APPEND twin_test_libs ddplan_qp_ipopt)
  endif()
  ddplan_layer_tests(twin_tests DIR twin LIBS ${twin_test_libs} EXCLUDE "/twin/render/")
endif()

# off-screen rendering (twin/render): its own binaries, tests/twin/render/CMakeLists.txt
if(TARGET ddplan_render)
  add_subdirectory(twin/render)
endif()

if(DDPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# libFuzzer targets: clang only, so off unless asked for (scripts/test.sh builds them apart)
if(DDPLAN_FUZZ)
  add_subdirectory(fuzz)
endif()

# The headless physics regression: every shipped scenario x truth x planner, expectations
# checked (twin sweep exits 1 if one does not hold).
if(TARGET twin)
  file(GLOB DDPLAN_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/models/scenarios/*.yaml)
  if(DDPLAN_SCENARIOS)
    add_test(NAME twin_sweep COMMAND twin sweep ${DDPLAN_SCENARIOS}
             --json ${CMAKE_BINARY_DIR}/twin_sweep.json)
    set_tests_properties(twin_sweep PROPERTIES TIMEOUT 1800)
    # the same expectations against an old VESC release (the sweep above: car.yaml's 6.05)
    add_test(NAME twin_sweep_fw502 COMMAND twin sweep ${DDPLAN_SCENARIOS} --vesc-firmware 5.02)
    set_tests_properties(twin_sweep_fw502 PROPERTIES TIMEOUT 1800)
  endif()
endif()
