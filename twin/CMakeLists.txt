# twin/: the world — MuJoCo physics of the car and its traffic, scenarios, VESC emulation,
# rendering and the scenario runner. May use planner/ and bridge/; they never use it.
find_package(mujoco REQUIRED)  # its config needs libqhull-dev for the include path
find_package(yaml-cpp REQUIRED)

file(GLOB DDPLAN_TWIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER DDPLAN_TWIN_SOURCES EXCLUDE REGEX "_main\\.cc$")

add_library(ddplan_twin STATIC ${DDPLAN_TWIN_SOURCES})
target_include_directories(ddplan_twin PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_twin
  PUBLIC ddplan_planner mujoco::mujoco yaml-cpp
  PRIVATE ddplan_warnings)
target_link_libraries(ddplan_twin PUBLIC ddplan_bridge)
# fallback for finding models/ when the binary does not sit in <repo>/build/bin
target_compile_definitions(ddplan_twin PRIVATE DDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(twin twin_main.cc)
target_link_libraries(twin PRIVATE ddplan_twin CLI11::CLI11 ddplan_warnings)
if(DDPLAN_WITH_IPOPT)
  target_link_libraries(twin PRIVATE ddplan_qp_ipopt)
endif()

# off-screen rendering, clips and contact sheets (its own library: twin/render/CMakeLists.txt)
add_subdirectory(render)
# clips of episodes (clip_session, overlay_builder, sweep_media) draw through ddplan_render,
# which loads GL only when a clip is asked for
target_link_libraries(ddplan_twin PUBLIC ddplan_render)
