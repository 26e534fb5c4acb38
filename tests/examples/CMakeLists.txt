# Every scenario file in examples/ parses and runs (tests/examples/run_examples.sh).
add_test(NAME examples_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.sh $<TARGET_FILE:swarmhh-sim> ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(examples_run PROPERTIES LABELS "sim" TIMEOUT 600)
