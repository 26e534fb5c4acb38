# ctest driver for a libFuzzer target: a fresh copy of the seed corpus, a
# time-boxed single-process run, and failure on any finding (libFuzzer exits
# non-zero on a crash, sanitizer report, leak or timeout).
#   cmake -DFUZZER=<exe> -DSEEDS=<dir> -DWORK=<dir> -DSECONDS=<n> -DMAX_LEN=<bytes>
#         -P run_fuzzer.cmake
cmake_policy(VERSION 3.25)
foreach(var FUZZER SEEDS WORK SECONDS MAX_LEN)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: ${var} is required")
  endif()
endforeach()

file(GLOB seeds "${SEEDS}/*")
if(NOT seeds)
  message(FATAL_ERROR "no seed corpus in ${SEEDS}: build the seed target first")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/corpus" "${WORK}/artifacts")
file(COPY ${seeds} DESTINATION "${WORK}/corpus")

execute_process(
  COMMAND "${FUZZER}"
    -max_total_time=${SECONDS}
    -max_len=${MAX_LEN}
    -timeout=10
    -rss_limit_mb=2048
    -print_final_stats=1
    -artifact_prefix=${WORK}/artifacts/
    "${WORK}/corpus"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} found a problem (exit ${rc}); reproducer in ${WORK}/artifacts/ "
                      "(re-run: ${FUZZER} <file>)")
endif()
