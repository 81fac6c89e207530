# Google Benchmark executables: built by CI, timed only on request (README, "Numbers").
find_package(benchmark REQUIRED)
file(GLOB planner_bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planner_*_bench.cc)
if(planner_bench_srcs)
  add_executable(planner_bench ${planner_bench_srcs})
  target_link_libraries(planner_bench PRIVATE ddplan_planner benchmark::benchmark_main ddplan_warnings)
endif()
if(TARGET ddplan_twin)
  add_executable(twin_bench twin_loop_bench.cc)
  target_link_libraries(twin_bench PRIVATE ddplan_twin benchmark::benchmark_main ddplan_warnings)
endif()
if(TARGET ddplan_render)
  add_executable(twin_render_bench twin_render_bench.cc)
  target_include_directories(twin_render_bench PRIVATE ${PROJECT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/tests/render)
  target_link_libraries(twin_render_bench PRIVATE ddplan_render ddplan_twin
                        benchmark::benchmark_main ddplan_warnings)
endif()
