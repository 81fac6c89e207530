# Render tests (twin/render): one GoogleTest binary, plus render_probe, a helper that renders
# one frame with a chosen GL backend so EGL and OSMesa can be compared across processes.
file(GLOB render_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(render_probe render_probe_main.cc)
target_link_libraries(render_probe PRIVATE ddplan_render ddplan_twin ddplan_warnings)

add_executable(render_tests ${render_test_srcs})
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(render_tests PRIVATE ddplan_render ddplan_twin GTest::gtest
                      GTest::gtest_main ddplan_warnings)
target_compile_definitions(render_tests PRIVATE
  DDPLAN_RENDER_PROBE="$<TARGET_FILE:render_probe>")
add_dependencies(render_tests render_probe)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
