# swarmhh_add_cmocka_test(<name> SOURCES <src>... [LIBS <target>...])
# One cmocka executable registered with ctest under <name>; its TAP-like
# output names every test case it ran.
function(swarmhh_add_cmocka_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE swarmhh::cmocka swarmhh_warnings ${ARG_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "unit")
endfunction()
