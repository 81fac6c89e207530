# libFuzzer targets (clang only). Built with -DDDPLAN_FUZZ=ON and clang++; scripts/test.sh runs
# each for a bounded time from its seed corpus in corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DDPLAN_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# -O1 and line tables only (after the build type's -O2 -g, so they win): the planner is compiled
# a second time here, and this keeps that part of the test command ~20 % shorter while stack
# traces still name file and line
set(DDPLAN_FUZZ_OPT -O1 -gline-tables-only)
set(DDPLAN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# One fuzz target: its sources, linked with libFuzzer and the sanitizers, against LIBS.
function(ddplan_add_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LIBS")
  add_executable(${name} ${arg_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${DDPLAN_FUZZ_FLAGS} ${DDPLAN_FUZZ_OPT})
  target_link_options(${name} PRIVATE ${DDPLAN_FUZZ_FLAGS})
  target_link_libraries(${name} PRIVATE ${arg_LIBS} ddplan_warnings)
endfunction()

# the codec sources are compiled in here, so they carry the fuzzer's coverage instrumentation
ddplan_add_fuzz_target(vesc_decoder_fuzz SOURCES vesc_decoder_fuzz.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_crc.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_frame.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_decoder.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_commands.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_fw_version.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc/vesc_values.cc)

# The planner with the fuzzer's instrumentation (coverage, ASan, UBSan), for the problem and
# scenario targets: in a sanitizer build (-DDDPLAN_SANITIZE=ON, scripts/test.sh) the build's own
# library already is; otherwise it is compiled again here, with tree_ipm's per-file options as in
# planner/CMakeLists.txt.
if(DDPLAN_SANITIZE)
  add_library(ddplan_planner_fuzz INTERFACE)
  target_link_libraries(ddplan_planner_fuzz INTERFACE ddplan_planner)
else()
  file(GLOB_RECURSE ddplan_fuzz_planner_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/planner/*.cc)
  list(FILTER ddplan_fuzz_planner_sources EXCLUDE REGEX "_main\\.cc$")
  list(FILTER ddplan_fuzz_planner_sources EXCLUDE REGEX "/qp/ipopt/")
  add_library(ddplan_planner_fuzz STATIC ${ddplan_fuzz_planner_sources})
  target_include_directories(ddplan_planner_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(ddplan_planner_fuzz PRIVATE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer ${DDPLAN_FUZZ_OPT})
  target_link_libraries(ddplan_planner_fuzz
    PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json ddplan_bridge PRIVATE ddplan_warnings)
  target_link_options(ddplan_planner_fuzz INTERFACE "LINKER:--undefined=ddplan_qp_tree_ipm_registered")
  # (clang, like GCC, notes the vector types' ABI across instruction sets: see there why it is moot)
  set_source_files_properties(${PROJECT_SOURCE_DIR}/planner/qp/tree_ipm/tree_ipm_qp_solver.cc
    PROPERTIES COMPILE_OPTIONS "-Wno-psabi")
  set_source_files_properties(${PROJECT_SOURCE_DIR}/planner/qp/tree_ipm/tree_ipm_bounds.cc
    PROPERTIES COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off")
endif()

# bytes → ParseProblem → SpeedPlanner (tree_ipm) → the test-side plan checker
ddplan_add_fuzz_target(problem_planner_fuzz
  SOURCES problem_planner_fuzz.cc ${PROJECT_SOURCE_DIR}/tests/planner/plan_checker.cc
  LIBS ddplan_planner_fuzz)

# bytes → twin::ParseScenario, with only the parser's part of the twin (no MuJoCo): the scenario
# stage and the io stage it stands on (both globbed: a new helper of the parser's cannot be
# left out of this list, as number_format, safe_name and prediction_settings once were) and the
# agents' body kinds
find_package(yaml-cpp REQUIRED)
file(GLOB ddplan_fuzz_twin_io_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/twin/io/*.cc
  ${PROJECT_SOURCE_DIR}/twin/scenario/*.cc)
ddplan_add_fuzz_target(scenario_parser_fuzz SOURCES scenario_parser_fuzz.cc
  ${ddplan_fuzz_twin_io_sources}
  ${PROJECT_SOURCE_DIR}/twin/world/agent_body.cc
  LIBS ddplan_planner_fuzz yaml-cpp)
target_compile_definitions(scenario_parser_fuzz PRIVATE DDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bytes → twin::ParseRecord (a `twin run --record` file): the record's format and reader, on
# the planner's types (no MuJoCo)
ddplan_add_fuzz_target(record_reader_fuzz SOURCES record_reader_fuzz.cc
  ${PROJECT_SOURCE_DIR}/twin/record/record_format.cc
  ${PROJECT_SOURCE_DIR}/twin/record/record_reader.cc
  LIBS ddplan_planner_fuzz)

# bytes (a scenario, then a car file) → twin::ParseScenario → twin::RunEpisode: the whole `twin
# run` path, MuJoCo and the planner included. Only in the sanitizer build (scripts/test.sh's),
# whose twin library already carries the fuzzer's coverage; compiling the twin a second time
# here would double the fuzz build.
if(DDPLAN_SANITIZE AND TARGET ddplan_twin)
  ddplan_add_fuzz_target(twin_run_fuzz SOURCES twin_run_fuzz.cc LIBS ddplan_twin)
  target_compile_definitions(twin_run_fuzz PRIVATE DDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# bytes → the datagrams of localisation and traffic from outside (--localisation, --agents
# udp:): the parser and the checks that count and drop, without sockets or MuJoCo (the real
# car's path). Compiled here with the fuzzer's instrumentation; of the planner only its headers
# (TickInput and the types in it), so no planner library is built for it
ddplan_add_fuzz_target(external_message_fuzz SOURCES external_message_fuzz.cc
  ${PROJECT_SOURCE_DIR}/twin/sense/external_message.cc
  ${PROJECT_SOURCE_DIR}/twin/sense/external_inputs.cc
  ${PROJECT_SOURCE_DIR}/twin/sense/input_counters.cc
  ${PROJECT_SOURCE_DIR}/twin/io/number_format.cc
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json)
