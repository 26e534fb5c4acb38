# ctest driver for the policy tool: writes the example policy (and a cut
# copy) into a fresh WORK folder with WRITER, then one of
#   MODE=info    swarmhh-policy info prints every header field of the good
#                file (compared with the writer's facts.txt) and names the
#                cut and the missing file
#   MODE=to_c    swarmhh-policy to-c, the output compiled with the host C
#                compiler (-std=c11, the firmware's warnings as errors) with
#                firmware/hh and load_embedded_policy.c, which loads the
#                array through hh_policy and compares it with the file
#   MODE=python  the Python reader of docs/policy_format.md, run on the file
#   cmake -DMODE=.. -DWRITER=<exe> -DTOOL=<exe> -DWORK=<dir> [-DCC=<cc>
#         -DHH_DIR=<dir> -DLOADER=<c file>] [-DPYTHON=<exe> -DCHECKER=<py>
#         -DDOC=<md>] -P run_policy_tool.cmake
cmake_policy(VERSION 3.25)
foreach(var MODE WRITER TOOL WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_policy_tool.cmake: ${var} is required")
  endif()
endforeach()

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${WRITER}" "${WORK}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${WRITER} failed (exit ${rc})")
endif()
set(good "${WORK}/robot_0.qpol")
set(cut "${WORK}/robot_1.qpol")

# facts.txt: "key value" lines into fact_<key>.
file(STRINGS "${WORK}/facts.txt" facts)
foreach(line IN LISTS facts)
  if(line MATCHES "^([a-z_]+) (.*)$")
    set(fact_${CMAKE_MATCH_1} "${CMAKE_MATCH_2}")
  endif()
endforeach()

function(expect_match text regex what)
  if(NOT text MATCHES "${regex}")
    message(FATAL_ERROR "${what}: expected /${regex}/ in:\n${text}")
  endif()
endfunction()

if(MODE STREQUAL "info")
  execute_process(COMMAND "${TOOL}" info "${good}" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "info ${good}: exit ${rc}: ${e}")
  endif()
  string(REPLACE "." "\\." set_re "${fact_set}")
  foreach(re
      "format version  1\n"
      "state encoding  table5\\.1\n"
      "state bits      13\n"
      "value type      f32\n"
      "heuristics      ${fact_k}\n"
      "heuristic set   ${set_re}\n"
      "alpha           0\\.01\n"
      "gamma           0\\.7\n"
      "epsilon decay   0\\.2 multiplicative every 200 iterations, floor 0\n"
      "epsilon         ${fact_epsilon_text}\n"
      "iterations      ${fact_iterations}\n"
      "states visited  ${fact_states_visited} of 8192\n"
      "bytes           ${fact_bytes} \\(header 136\\)\n")
    expect_match("${o}" "${re}" "info ${good}")
  endforeach()
  execute_process(COMMAND "${TOOL}" info "${cut}" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 1 OR NOT o STREQUAL "")
    message(FATAL_ERROR "info of the cut file: exit ${rc} (expected 1), stdout '${o}'")
  endif()
  expect_match("${e}" "^policy [^\n]*robot_1\\.qpol: truncated: [0-9]+ bytes of the ${fact_bytes} its header gives\n$"
               "info ${cut}")
  execute_process(COMMAND "${TOOL}" info "${WORK}/robot_9.qpol" RESULT_VARIABLE rc ERROR_VARIABLE e)
  if(NOT rc EQUAL 1)
    message(FATAL_ERROR "info of a missing file: exit ${rc} (expected 1)")
  endif()
  expect_match("${e}" "robot_9\\.qpol: cannot read: No such file or directory" "info of a missing file")
  execute_process(COMMAND "${TOOL}" info RESULT_VARIABLE rc ERROR_VARIABLE e)
  if(NOT rc EQUAL 2)
    message(FATAL_ERROR "info without FILE: exit ${rc} (expected 2)")
  endif()

elseif(MODE STREQUAL "to_c")
  foreach(var CC HH_DIR LOADER)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "run_policy_tool.cmake: ${var} is required for to_c")
    endif()
  endforeach()
  execute_process(COMMAND "${TOOL}" to-c "${good}" test_policy
                  OUTPUT_FILE "${WORK}/test_policy.c" RESULT_VARIABLE rc ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "to-c ${good}: exit ${rc}: ${e}")
  endif()
  execute_process(
    COMMAND "${CC}" -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion -Werror
            -I "${HH_DIR}" "${WORK}/test_policy.c" "${LOADER}"
            "${HH_DIR}/hh_policy.c" "${HH_DIR}/hh_qtable.c" "${HH_DIR}/hh_random.c" -lm
            -o "${WORK}/load_embedded_policy"
    RESULT_VARIABLE rc ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compiling to-c's output failed (exit ${rc}):\n${e}")
  endif()
  execute_process(COMMAND "${WORK}/load_embedded_policy" "${good}" "${fact_encoding}" "${fact_set}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the compiled-in policy: exit ${rc}: ${e}")
  endif()
  expect_match("${o}" "^identical: ${fact_bytes} bytes, ${fact_k} heuristics, ${fact_iterations} iterations\n$"
               "the compiled-in policy")
  # A rejected file is never converted; a name must be a C identifier.
  execute_process(COMMAND "${TOOL}" to-c "${cut}" test_policy RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 1 OR NOT o STREQUAL "")
    message(FATAL_ERROR "to-c of the cut file: exit ${rc} (expected 1), stdout of ${o}")
  endif()
  expect_match("${e}" "robot_1\\.qpol: truncated" "to-c of the cut file")
  execute_process(COMMAND "${TOOL}" to-c "${good}" "2bad-name" RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 2 OR NOT o STREQUAL "")
    message(FATAL_ERROR "to-c with a bad NAME: exit ${rc} (expected 2)")
  endif()

elseif(MODE STREQUAL "python")
  foreach(var PYTHON CHECKER DOC)
    if(NOT DEFINED ${var})
      message(FATAL_ERROR "run_policy_tool.cmake: ${var} is required for python")
    endif()
  endforeach()
  execute_process(COMMAND "${PYTHON}" "${CHECKER}" "${DOC}" "${good}" "${WORK}/facts.txt" "${cut}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the Python reader: exit ${rc}\n${o}${e}")
  endif()
  message(STATUS "${o}")
else()
  message(FATAL_ERROR "run_policy_tool.cmake: unknown MODE ${MODE}")
endif()
