# planner/: the autonomy stack that runs on the car. Eigen and Ipopt only, never MuJoCo.
file(GLOB DDPLAN_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER DDPLAN_PLANNER_SOURCES EXCLUDE REGEX "_main\\.cc$")

add_library(ddplan_planner STATIC ${DDPLAN_PLANNER_SOURCES})
target_include_directories(ddplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::IPOPT ddplan_warnings)
# The tree IPM passes the compiler's vector types (tree_ipm_bounds.h) between its own inline
# helpers; GCC notes that their ABI differs across instruction sets, which matters only for
# functions other translation units call (none: the entry points take pointers). AVX-512F
# includes FMA on its 512-bit registers, so without -ffp-contract=off the compiler would
# contract a·b + c in that variant and not in the baseline, and the two would round apart.
set_source_files_properties(tree_ipm_qp_solver.cc PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>")
set_source_files_properties(tree_ipm_bounds.cc PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>;-ffp-contract=off")

add_executable(plan plan_main.cc)
target_link_libraries(plan PRIVATE ddplan_planner CLI11::CLI11 ddplan_warnings)
