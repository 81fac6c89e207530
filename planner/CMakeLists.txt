# planner/: the autonomy stack that runs on the car, one folder per stage of the paper:
# core → geometry → predict → cells → qp → decide → control → io → stack (includes only run
# down that list; tests/planner/layering_test.cc checks it). Eigen only, never MuJoCo; Ipopt
# only in its own backend library, ddplan_qp_ipopt.
file(GLOB_RECURSE DDPLAN_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER DDPLAN_PLANNER_SOURCES EXCLUDE REGEX "_main\\.cc$")
list(FILTER DDPLAN_PLANNER_SOURCES EXCLUDE REGEX "/qp/ipopt/")

add_library(ddplan_planner STATIC ${DDPLAN_PLANNER_SOURCES})
target_include_directories(ddplan_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_planner
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ddplan_bridge
  PRIVATE ddplan_warnings)
# tree_ipm registers itself from a file nothing calls into: keep it in every binary
target_link_options(ddplan_planner INTERFACE "LINKER:--undefined=ddplan_qp_tree_ipm_registered")
# The tree IPM passes the compiler's vector types (tree_ipm_bounds.h) between its own inline
# helpers; GCC and clang note that their ABI differs across instruction sets, which matters only for
# functions other translation units call (none: the entry points take pointers). AVX-512F
# includes FMA on its 512-bit registers, so without -ffp-contract=off the compiler would
# contract a·b + c in that variant and not in the baseline, and the two would round apart.
set_source_files_properties(qp/tree_ipm/tree_ipm_qp_solver.cc PROPERTIES COMPILE_OPTIONS
  "-Wno-psabi")
set_source_files_properties(qp/tree_ipm/tree_ipm_bounds.cc PROPERTIES COMPILE_OPTIONS
  "-Wno-psabi;-ffp-contract=off")

# The reference backend (Ipopt + MUMPS): its own library, so a car build can leave it out
# (-DDDPLAN_WITH_IPOPT=OFF). Linking it registers "ipopt" as a QP solver name.
if(DDPLAN_WITH_IPOPT)
  add_library(ddplan_qp_ipopt STATIC qp/ipopt/ipopt_qp_solver.cc qp/ipopt/ipopt_registration.cc)
  target_link_libraries(ddplan_qp_ipopt PUBLIC ddplan_planner PRIVATE PkgConfig::IPOPT
                        ddplan_warnings)
  target_link_options(ddplan_qp_ipopt INTERFACE "LINKER:--undefined=ddplan_qp_ipopt_registered")
endif()

add_executable(plan io/plan_main.cc)
target_link_libraries(plan PRIVATE ddplan_planner CLI11::CLI11 ddplan_warnings)
if(DDPLAN_WITH_IPOPT)
  target_link_libraries(plan PRIVATE ddplan_qp_ipopt)
endif()
