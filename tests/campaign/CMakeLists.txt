# The campaign runner and report tests (pytest, Debian's python3), run
# against the swarmhh-sim of this build tree. The report's figure rules
# (heat-map rows, self-comparisons, power notes) are their own test,
# campaign_report_figures, labelled report too. The Dask tests (test_dask.py)
# start their own scheduler and workers, bound to 127.0.0.1 only.
add_test(NAME campaign_pytest
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/campaign
                 --ignore=tests/campaign/test_report_figures.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign_pytest PROPERTIES
  ENVIRONMENT "SWARMHH_SIM=$<TARGET_FILE:swarmhh-sim>;PYTHONDONTWRITEBYTECODE=1"
  LABELS "campaign"
  TIMEOUT 600)

add_test(NAME campaign_report_figures
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider tests/campaign/test_report_figures.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign_report_figures PROPERTIES
  ENVIRONMENT "SWARMHH_SIM=$<TARGET_FILE:swarmhh-sim>;PYTHONDONTWRITEBYTECODE=1"
  LABELS "campaign;report"
  TIMEOUT 300)
