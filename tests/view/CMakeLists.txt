# Tests of tools/swarmhh-view (pytest, Debian's python3; the tool runs in .venv):
# the page from a short run is self-contained and carries the run, and it
# renders in headless Chromium (Debian's chromium) with no script error, its
# robots moving and its dirt map changing between two times.
add_test(NAME swarmhh_view_replay
         COMMAND /usr/bin/python3 -m pytest -q -rs -p no:cacheprovider tests/view/test_replay.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(swarmhh_view_replay PROPERTIES
  ENVIRONMENT "SWARMHH_SIM=$<TARGET_FILE:swarmhh-sim>;SWARMHH_LCM_TYPES=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1"
  LABELS "view"
  TIMEOUT 300)
