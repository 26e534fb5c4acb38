# Tests of tools/swarmhh-log (pytest, Debian's python3; the tool itself runs
# in the project's .venv, made by tools/install_deps.sh): a short simulator
# run read back against what the C side wrote, every bad input, the output
# formatting. lcmlog_cdump is the C side of the round trip: the log read
# with LCM's C reader and decoded with the firmware's codec.
add_executable(lcmlog_cdump lcmlog_cdump.cpp)
target_link_libraries(lcmlog_cdump PRIVATE swarmhh_sim_output swarmhh_warnings)

set(log_tests
  swarmhh_log_round_trip test_round_trip.py
  swarmhh_log_bad_input test_bad_input.py
  swarmhh_log_output test_output.py)
while(log_tests)
  list(POP_FRONT log_tests name file)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/log/${file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "SWARMHH_SIM=$<TARGET_FILE:swarmhh-sim>;SWARMHH_LCMLOG_CDUMP=$<TARGET_FILE:lcmlog_cdump>;SWARMHH_LCM_TYPES=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
    LABELS "log"
    TIMEOUT 300)
endwhile()
