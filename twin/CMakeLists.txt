# twin/: the world — MuJoCo physics of the car and its traffic, scenarios, VESC emulation,
# rendering and the scenario runner. May use planner/ and bridge/; they never use it.
# One folder per stage (README "Layout"); an include only runs down the stages
# (tests/planner/layering_test.cc). render/ is its own library; cli/ holds the `twin` binary.
find_package(mujoco REQUIRED)  # its config needs libqhull-dev for the include path
find_package(yaml-cpp REQUIRED)

set(DDPLAN_TWIN_STAGES io world scenario car calibrate sense episode clip record sweep report)
set(DDPLAN_TWIN_SOURCES)
foreach(stage IN LISTS DDPLAN_TWIN_STAGES)
  file(GLOB stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*.cc)
  list(APPEND DDPLAN_TWIN_SOURCES ${stage_sources})
endforeach()

add_library(ddplan_twin STATIC ${DDPLAN_TWIN_SOURCES})
target_include_directories(ddplan_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_twin
  PUBLIC ddplan_planner mujoco::mujoco yaml-cpp
  PRIVATE ddplan_warnings)
target_link_libraries(ddplan_twin PUBLIC ddplan_bridge)
# fallback for finding models/ when the binary does not sit in <repo>/build/bin
# (on the one file that reads it, so the other objects do not depend on where the clone lies)
set_source_files_properties(io/model_paths.cc PROPERTIES
  COMPILE_DEFINITIONS DDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB DDPLAN_TWIN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(twin ${DDPLAN_TWIN_CLI_SOURCES})
target_link_libraries(twin PRIVATE ddplan_twin CLI11::CLI11 ddplan_warnings)
if(DDPLAN_WITH_IPOPT)
  target_link_libraries(twin PRIVATE ddplan_qp_ipopt)
endif()

# off-screen rendering, clips and contact sheets (its own library: twin/render/CMakeLists.txt)
add_subdirectory(render)
# clips of episodes (clip_session, overlay_builder, sweep_media) draw through ddplan_render,
# which loads GL only when a clip is asked for
target_link_libraries(ddplan_twin PUBLIC ddplan_render)
