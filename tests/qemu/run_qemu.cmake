# Run a board image under QEMU's mps2-an386 and judge the run: the exit
# status the image hands back over semihosting, and what it printed.
#
#   cmake -DQEMU=<qemu-system-arm> -DELF=<image> [options] -P run_qemu.cmake
#
#   TIMEOUT=<s>          wall-clock limit; a run that does not exit fails (30)
#   ICOUNT_SHIFT=<n>     run on QEMU's instruction counter, 2^n ns of virtual
#                        time per instruction (-icount shift=<n>; the tick
#                        benchmark's mode)
#   EXPECT_EXIT=<n>      required exit status (0)
#   EXPECT_TICKS=<n>     require "tick <i> wheels L=<int> R=<int> mrad/s" for
#                        every i in 1..n and the final
#                        "swarmhh smoke: <n> ticks OK" line (0: no such check)
#   EXPECT_REGEX=<re>    the output must also match this regular expression
#   REPEAT_IDENTICAL=ON  run the image a second time and require the same
#                        status and byte-identical output (DESIGN.md
#                        invariant 4: same inputs and binary, same run)
#   EXPECT_REJECTED=<re> self-test: the run must be REJECTED by the checks
#                        above, with a reason matching <re>
#
# Semihosting output may arrive on QEMU's stdout or stderr; both are read.
# stdin is /dev/null and there is no monitor and no network device.
cmake_minimum_required(VERSION 3.25) # script mode: set policies (IN_LIST)
foreach(var QEMU ELF)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_qemu.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT QEMU OR NOT EXISTS "${QEMU}")
  message(FATAL_ERROR "run_qemu.cmake: qemu-system-arm not found (QEMU='${QEMU}'); "
                      "install qemu-system-arm to run the board tests")
endif()
if(NOT EXISTS "${ELF}")
  message(FATAL_ERROR "run_qemu.cmake: image ${ELF} does not exist")
endif()
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 30)
endif()
if(NOT DEFINED EXPECT_EXIT)
  set(EXPECT_EXIT 0)
endif()
if(NOT DEFINED EXPECT_TICKS)
  set(EXPECT_TICKS 0)
endif()

set(command ${QEMU}
  -M mps2-an386
  -nographic
  -monitor none
  -nic none
  -semihosting-config enable=on,target=native)
if(DEFINED ICOUNT_SHIFT)
  list(APPEND command -icount shift=${ICOUNT_SHIFT})
endif()
list(APPEND command -kernel ${ELF})
list(JOIN command " " command_text)
message("qemu-run: ${command_text}")

# run_image(<status var> <output var>): one QEMU run, stdout and stderr merged.
function(run_image status_var output_var)
  execute_process(COMMAND ${command}
    TIMEOUT ${TIMEOUT}
    INPUT_FILE /dev/null
    RESULT_VARIABLE status
    OUTPUT_VARIABLE output
    ERROR_VARIABLE output)
  string(REPLACE "\r\n" "\n" output "${output}")
  set(${status_var} "${status}" PARENT_SCOPE)
  set(${output_var} "${output}" PARENT_SCOPE)
endfunction()

run_image(status output)
message("---- image output ----\n${output}---- end of output (status: ${status}) ----")

set(problems "")
if(REPEAT_IDENTICAL)
  run_image(status_again output_again)
  if(NOT status_again STREQUAL status)
    list(APPEND problems "a second run ended with status ${status_again}, the first with ${status}")
  endif()
  if(NOT output_again STREQUAL output)
    # Name the first line that differs.
    string(REPLACE "\n" ";" lines "${output}")
    string(REPLACE "\n" ";" lines_again "${output_again}")
    list(LENGTH lines n)
    list(LENGTH lines_again n_again)
    set(where "length: ${n} vs ${n_again} lines")
    set(i 0)
    foreach(line IN LISTS lines)
      if(i GREATER_EQUAL n_again)
        break()
      endif()
      list(GET lines_again ${i} line_again)
      if(NOT line STREQUAL line_again)
        math(EXPR line_no "${i} + 1")
        set(where "line ${line_no}: '${line}' vs '${line_again}'")
        break()
      endif()
      math(EXPR i "${i} + 1")
    endforeach()
    list(APPEND problems "a second run printed different output (${where})")
  else()
    message("qemu-run: a second run printed identical output")
  endif()
endif()
if(status MATCHES "timeout")
  list(APPEND problems "timed out after ${TIMEOUT} s (the image never exited)")
elseif(NOT status STREQUAL "${EXPECT_EXIT}")
  list(APPEND problems "exit status ${status}, expected ${EXPECT_EXIT}")
endif()

if(EXPECT_TICKS GREATER 0)
  set(missing "")
  foreach(i RANGE 1 ${EXPECT_TICKS})
    if(NOT output MATCHES "(^|\n)tick ${i} wheels L=-?[0-9]+ R=-?[0-9]+ mrad/s")
      list(APPEND missing ${i})
    endif()
  endforeach()
  if(missing)
    list(LENGTH missing missing_count)
    list(SUBLIST missing 0 10 shown)
    list(JOIN shown " " missing_text)
    if(missing_count GREATER 10)
      string(APPEND missing_text " ...")
    endif()
    list(APPEND problems "no well-formed 'tick <i> wheels L=<int> R=<int> mrad/s' line for ${missing_count} of ${EXPECT_TICKS} ticks: ${missing_text}")
  endif()
  if(NOT output MATCHES "(^|\n)swarmhh smoke: ${EXPECT_TICKS} ticks OK\n")
    list(APPEND problems "no final 'swarmhh smoke: ${EXPECT_TICKS} ticks OK' line")
  endif()
  if(output MATCHES "(^|\n)((swarmhh smoke: FAIL|FAULT:)[^\n]*)")
    list(APPEND problems "the image reported a failure: '${CMAKE_MATCH_2}'")
  endif()
endif()

if(DEFINED EXPECT_REGEX AND NOT output MATCHES "${EXPECT_REGEX}")
  list(APPEND problems "output does not match '${EXPECT_REGEX}'")
endif()

list(JOIN problems "\n  " problems_text)
if(DEFINED EXPECT_REJECTED)
  if(NOT problems)
    message(FATAL_ERROR "qemu-run: FAIL: expected the checks to reject this run "
                        "('${EXPECT_REJECTED}'), but it passed them")
  endif()
  if(NOT problems_text MATCHES "${EXPECT_REJECTED}")
    message(FATAL_ERROR "qemu-run: FAIL: the run was rejected, but not for "
                        "'${EXPECT_REJECTED}':\n  ${problems_text}")
  endif()
  message("qemu-run: OK, the checks rejected the run as expected:\n  ${problems_text}")
  return()
endif()

if(problems)
  message(FATAL_ERROR "qemu-run: FAIL:\n  ${problems_text}")
endif()
message("qemu-run: OK (exit status ${status})")
