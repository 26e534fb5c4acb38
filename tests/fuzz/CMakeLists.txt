# Fuzzers (libFuzzer, clang only), built when SWARMHH_FUZZ is ON. Each has a
# build-time seed corpus and a ctest labelled "fuzz" that runs it for
# SWARMHH_FUZZ_SECONDS (the frame decoder) or its own time.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(STATUS "SWARMHH_FUZZ: libFuzzer needs clang, not ${CMAKE_C_COMPILER_ID}; fuzzers skipped")
  return()
endif()

# libFuzzer steers by coverage of the code under test, so the proto and hh
# libraries get coverage instrumentation in fuzz builds; the link option lets
# every other consumer of them link too (the sanitizer runtime supplies the
# hooks).
foreach(lib swarmhh_proto swarmhh_proto_types swarmhh_hh)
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

# ---- fuzz_policy_load: arbitrary bytes into the Q-policy loader -------------
# Its own, shorter run (SWARMHH_FUZZ_POLICY_SECONDS): an execution is a 49 KB
# blob, and the loader's structure is small.
set(SWARMHH_FUZZ_POLICY_SECONDS 10 CACHE STRING "Wall time [s] the policy-loader fuzz test runs")
add_executable(fuzz_policy_load fuzz_policy_load.c)
target_compile_options(fuzz_policy_load PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_policy_load PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_policy_load PRIVATE swarmhh_hh swarmhh_warnings)

add_executable(fuzz_policy_seeds fuzz_policy_seeds.c)
target_link_libraries(fuzz_policy_seeds PRIVATE swarmhh_hh swarmhh_warnings)

set(policy_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_policy_load_seeds)
add_custom_command(
  OUTPUT ${policy_seeds}.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${policy_seeds}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${policy_seeds}
  COMMAND fuzz_policy_seeds ${policy_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${policy_seeds}.stamp
  DEPENDS fuzz_policy_seeds
  COMMENT "Writing the fuzz_policy_load seed corpus"
  VERBATIM)
add_custom_target(fuzz_policy_load_seeds ALL DEPENDS ${policy_seeds}.stamp)

# The fuzzer's 1-heuristic blob (texts of 8 + 9 bytes: H = 68) and room to be
# oversized.
math(EXPR fuzz_policy_max_len "68 + 8192 * 4 + 8192 * 2 + 4 + 64")
math(EXPR fuzz_policy_timeout "${SWARMHH_FUZZ_POLICY_SECONDS} + 60")
add_test(NAME fuzz_policy_load
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_policy_load>
    -DSEEDS=${policy_seeds}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_policy_load_run
    -DSECONDS=${SWARMHH_FUZZ_POLICY_SECONDS}
    -DMAX_LEN=${fuzz_policy_max_len}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz_policy_load PROPERTIES LABELS "fuzz" TIMEOUT ${fuzz_policy_timeout})

# ---- fuzz_nn_blob: arbitrary bytes offered to the DQN model holder ---------
# A model holder acting on a valid model gets each input as a new blob
# (fuzz_nn_blob.c says what is a finding). Its own run, like the policy
# loader's (SWARMHH_FUZZ_NN_SECONDS).
set(SWARMHH_FUZZ_NN_SECONDS 10 CACHE STRING "Wall time [s] the model-blob fuzz test runs")
target_compile_options(swarmhh_nn PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(swarmhh_nn INTERFACE -fsanitize=fuzzer-no-link)
set(nn_test_blob_dir ${PROJECT_SOURCE_DIR}/tests/unit/firmware/nn)
add_executable(fuzz_nn_blob fuzz_nn_blob.c)
target_compile_options(fuzz_nn_blob PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_nn_blob PRIVATE -fsanitize=fuzzer,address,undefined)
target_include_directories(fuzz_nn_blob PRIVATE ${nn_test_blob_dir})
target_link_libraries(fuzz_nn_blob PRIVATE swarmhh_nn swarmhh_warnings)

add_executable(fuzz_nn_seeds fuzz_nn_seeds.c)
target_include_directories(fuzz_nn_seeds PRIVATE ${nn_test_blob_dir})
target_link_libraries(fuzz_nn_seeds PRIVATE swarmhh_nn swarmhh_warnings)

set(nn_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_nn_blob_seeds)
add_custom_command(
  OUTPUT ${nn_seeds}.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${nn_seeds}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${nn_seeds}
  COMMAND fuzz_nn_seeds ${nn_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${nn_seeds}.stamp
  DEPENDS fuzz_nn_seeds
  COMMENT "Writing the fuzz_nn_blob seed corpus"
  VERBATIM)
add_custom_target(fuzz_nn_blob_seeds ALL DEPENDS ${nn_seeds}.stamp)

# Fig. 6.1's blob (16 300 B) and room to be oversized, short of a model
# buffer (FUZZ_NN_BUF_BYTES): NO_SPACE is reached by the length check alone.
math(EXPR fuzz_nn_max_len "16300 + 256")
math(EXPR fuzz_nn_timeout "${SWARMHH_FUZZ_NN_SECONDS} + 60")
add_test(NAME fuzz_nn_blob
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_nn_blob>
    -DSEEDS=${nn_seeds}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_nn_blob_run
    -DSECONDS=${SWARMHH_FUZZ_NN_SECONDS}
    -DMAX_LEN=${fuzz_nn_max_len}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz_nn_blob PROPERTIES LABELS "fuzz" TIMEOUT ${fuzz_nn_timeout})

# ---- fuzz_model_channel: arbitrary messages on the DQN robot's model channel
# The DQN controllers' receiver (decode, chunk reassembly, offer) of a robot
# acting on a valid model (fuzz_model_channel.c says what is a finding).
set(SWARMHH_FUZZ_MODEL_SECONDS 10 CACHE STRING "Wall time [s] the model-channel fuzz test runs")
foreach(lib swarmhh_firmware swarmhh_hal_fake)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${lib} INTERFACE -fsanitize=fuzzer-no-link)
endforeach()
set(dqn_test_model_dir ${PROJECT_SOURCE_DIR}/tests/unit/firmware/controller)
add_executable(fuzz_model_channel fuzz_model_channel.c)
target_compile_options(fuzz_model_channel PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_model_channel PRIVATE -fsanitize=fuzzer,address,undefined)
target_include_directories(fuzz_model_channel PRIVATE ${dqn_test_model_dir})
target_link_libraries(fuzz_model_channel PRIVATE swarmhh_firmware swarmhh_hal_fake swarmhh_warnings)

add_executable(fuzz_model_channel_seeds fuzz_model_channel_seeds.c)
target_include_directories(fuzz_model_channel_seeds PRIVATE ${dqn_test_model_dir})
target_link_libraries(fuzz_model_channel_seeds PRIVATE swarmhh_firmware swarmhh_hal_fake swarmhh_warnings)

set(model_seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_model_channel_corpus)
add_custom_command(
  OUTPUT ${model_seeds}.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${model_seeds}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${model_seeds}
  COMMAND fuzz_model_channel_seeds ${model_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${model_seeds}.stamp
  DEPENDS fuzz_model_channel_seeds
  COMMENT "Writing the fuzz_model_channel seed corpus"
  VERBATIM)
add_custom_target(fuzz_model_channel_seeds_corpus ALL DEPENDS ${model_seeds}.stamp)

# The seeds' one-layer blob is about 700 B, 9 records; room for longer streams.
math(EXPR fuzz_model_timeout "${SWARMHH_FUZZ_MODEL_SECONDS} + 60")
add_test(NAME fuzz_model_channel
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:fuzz_model_channel>
    -DSEEDS=${model_seeds}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_model_channel_run
    -DSECONDS=${SWARMHH_FUZZ_MODEL_SECONDS}
    -DMAX_LEN=4096
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
set_tests_properties(fuzz_model_channel PROPERTIES LABELS "fuzz" TIMEOUT ${fuzz_model_timeout})
