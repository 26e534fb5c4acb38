# Fuzzers (libFuzzer, clang only), built when SWARMHH_FUZZ is ON. Each has a
# build-time seed corpus and a ctest labelled "fuzz" that runs it for
# SWARMHH_FUZZ_SECONDS.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(STATUS "SWARMHH_FUZZ: libFuzzer needs clang, not ${CMAKE_C_COMPILER_ID}; fuzzers skipped")
  return()
endif()

# libFuzzer steers by coverage of the code under test, so the proto libraries
# get coverage instrumentation in fuzz builds; the link option lets every
# other consumer of them link too (the sanitizer runtime supplies the hooks).
foreach(lib swarmhh_proto swarmhh_proto_types)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${lib} INTERFACE -fsanitize=fuzzer-no-link)
endforeach()

# ---- fuzz_frame_decode: arbitrary bytes into the radio frame decoder ---------
add_executable(fuzz_frame_decode fuzz_frame_decode.c)
target_compile_options(fuzz_frame_decode PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_frame_decode PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_frame_decode PRIVATE swarmhh_proto swarmhh_warnings)

add_executable(fuzz_frame_seeds fuzz_frame_seeds.c)
target_link_libraries(fuzz_frame_seeds PRIVATE swarmhh_proto_test_samples swarmhh_warnings)

set(frame_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_frame_decode_seeds)
add_custom_command(
  OUTPUT ${frame_seeds}.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${frame_seeds}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${frame_seeds}
  COMMAND fuzz_frame_seeds ${frame_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${frame_seeds}.stamp
  DEPENDS fuzz_frame_seeds
  COMMENT "Writing the fuzz_frame_decode seed corpus"
  VERBATIM)
add_custom_target(fuzz_frame_decode_seeds ALL DEPENDS ${frame_seeds}.stamp)

math(EXPR fuzz_frame_max_len "128 + 32") # PROTO_FRAME_MAX and room to be oversized
math(EXPR fuzz_timeout "${SWARMHH_FUZZ_SECONDS} + 60")
add_test(NAME fuzz_frame_decode
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_frame_decode>
    -DSEEDS=${frame_seeds}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_frame_decode_run
    -DSECONDS=${SWARMHH_FUZZ_SECONDS}
    -DMAX_LEN=${fuzz_frame_max_len}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz_frame_decode PROPERTIES LABELS "fuzz" TIMEOUT ${fuzz_timeout})
