# libFuzzer targets (clang only). Built with -DDDPLAN_FUZZ=ON and clang++; scripts/test.sh runs
# each for a bounded time from its seed corpus in corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DDPLAN_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(DDPLAN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)

# the codec sources are compiled in here, so they carry the fuzzer's coverage instrumentation
add_executable(vesc_decoder_fuzz vesc_decoder_fuzz.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_crc.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_frame.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_decoder.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_commands.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_fw_version.cc
  ${PROJECT_SOURCE_DIR}/bridge/vesc_values.cc)
target_include_directories(vesc_decoder_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(vesc_decoder_fuzz PRIVATE ${DDPLAN_FUZZ_FLAGS})
target_link_options(vesc_decoder_fuzz PRIVATE ${DDPLAN_FUZZ_FLAGS})
target_link_libraries(vesc_decoder_fuzz PRIVATE ddplan_warnings)
