# The campaign runner and report tests (pytest, Debian's python3), run
# against the swarmhh-sim of this build tree.
add_test(NAME campaign_pytest
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/campaign
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign_pytest PROPERTIES
  ENVIRONMENT "SWARMHH_SIM=$<TARGET_FILE:swarmhh-sim>;PYTHONDONTWRITEBYTECODE=1"
  LABELS "campaign"
  TIMEOUT 600)
