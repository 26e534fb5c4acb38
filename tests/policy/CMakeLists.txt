# Tests of the Q-policy tool (tools/policy, swarmhh-policy) and of the
# format's documentation: each runs write_example_policy into its own
# folder, then run_policy_tool.cmake in one MODE (see there).
add_executable(write_example_policy write_example_policy.cpp)
target_link_libraries(write_example_policy PRIVATE swarmhh_sim_output swarmhh_warnings)

set(policy_driver ${CMAKE_CURRENT_SOURCE_DIR}/run_policy_tool.cmake)
set(policy_common -DWRITER=$<TARGET_FILE:write_example_policy> -DTOOL=$<TARGET_FILE:swarmhh-policy>)

add_test(NAME policy_tool_info_prints_the_header_and_names_rejections
  COMMAND ${CMAKE_COMMAND} -DMODE=info ${policy_common}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/info_run -P ${policy_driver})
add_test(NAME policy_tool_to_c_compiles_in_and_loads_unchanged
  COMMAND ${CMAKE_COMMAND} -DMODE=to_c ${policy_common}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/to_c_run -DCC=${CMAKE_C_COMPILER}
          -DHH_DIR=${PROJECT_SOURCE_DIR}/firmware/hh
          -DLOADER=${CMAKE_CURRENT_SOURCE_DIR}/load_embedded_policy.c -P ${policy_driver})
# Debian's python3, what a researcher has (as the campaign tests use).
add_test(NAME policy_format_doc_python_reader_reads_a_policy
  COMMAND ${CMAKE_COMMAND} -DMODE=python ${policy_common}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/python_run -DPYTHON=/usr/bin/python3
          -DCHECKER=${CMAKE_CURRENT_SOURCE_DIR}/check_python_reader.py
          -DDOC=${PROJECT_SOURCE_DIR}/docs/policy_format.md -P ${policy_driver})
set_tests_properties(
  policy_tool_info_prints_the_header_and_names_rejections
  policy_tool_to_c_compiles_in_and_loads_unchanged
  policy_format_doc_python_reader_reads_a_policy
  PROPERTIES LABELS "unit" TIMEOUT 120 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
