/* The test build's addition to the repository's list (heuristic.h reads it
 * through BHV_REPOSITORY_TEST_INCLUDE): a heuristic's #include and its one
 * line, exactly what a new heuristic adds to BHV_REPOSITORY. */
#ifndef SWARMHH_TESTS_REPOSITORY_EXTRA_H
#define SWARMHH_TESTS_REPOSITORY_EXTRA_H

#include "standing.h"

#define BHV_REPOSITORY_TEST_EXTRA(X)                                                                   \
    X(STANDING, standing, standing_config_t, standing_default_config, standing_state_t, bhv_standing_ops) \
    X(LATCHING, latching, latching_config_t, latching_default_config, latching_state_t, bhv_latching_ops)

#endif /* SWARMHH_TESTS_REPOSITORY_EXTRA_H */
