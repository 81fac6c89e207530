# bridge/: the actuator link to the car. POSIX only, never MuJoCo. One folder per stage, an
# include only running down them: core → transport → vesc → link (tests/planner/layering_test.cc).
file(GLOB_RECURSE DDPLAN_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER DDPLAN_BRIDGE_SOURCES EXCLUDE REGEX "_main\\.cc$")

add_library(ddplan_bridge STATIC ${DDPLAN_BRIDGE_SOURCES})
target_include_directories(ddplan_bridge PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ddplan_bridge PRIVATE ddplan_warnings)
