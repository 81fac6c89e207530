# planner/: the autonomy stack that runs on the car. Eigen and Ipopt only, never MuJoCo.
file(GLOB DDPLAN_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER DDPLAN_PLANNER_SOURCES EXCLUDE REGEX "_main\\.cc$")

add_library(ddplan_planner STATIC ${DDPLAN_PLANNER_SOURCES})
target_include_directories(ddplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::IPOPT ddplan_warnings)

add_executable(plan plan_main.cc)
target_link_libraries(plan PRIVATE ddplan_planner CLI11::CLI11 ddplan_warnings)
