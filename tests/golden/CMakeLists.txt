# The runs' fingerprints (tools/run_fingerprints.sh): a refactoring that
# claims to leave the runs unchanged keeps tests/golden/run_fingerprints.txt.
# Optimised gcc build only: the list is recorded with it.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME runs_match_fingerprints
    COMMAND bash -c "\"$0\" \"$1\" | diff -u \"$2\" -"
            ${PROJECT_SOURCE_DIR}/tools/run_fingerprints.sh $<TARGET_FILE:swarmhh-sim>
            ${CMAKE_CURRENT_SOURCE_DIR}/run_fingerprints.txt)
  set_tests_properties(runs_match_fingerprints PROPERTIES LABELS "sil" TIMEOUT 300)
endif()
