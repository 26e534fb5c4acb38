/* A test-only heuristic, registered in a unit-test build to show what
 * adding a heuristic takes (firmware/README.md): this file pair and one
 * line in the repository's list. It stands still showing a colour. */
#ifndef SWARMHH_TESTS_STANDING_H
#define SWARMHH_TESTS_STANDING_H

#include <stdint.h>

#include "behaviours/bhv.h"

typedef struct standing_config {
    hal_led_t colour;            /* shown while standing */
} standing_config_t;

typedef struct standing_state {
    uint32_t ticks;              /* ticks stood since enter */
} standing_state_t;

standing_config_t standing_default_config(void);

extern const bhv_ops_t bhv_standing_ops;

/* A second test-only heuristic: stands, and latches its gripper once the
 * clock reaches connect_at_ms (to test what an exit sees after a connect
 * in the same tick). */
typedef struct latching_config {
    uint32_t connect_at_ms;
} latching_config_t;

typedef struct latching_state {
    uint32_t connects;           /* connect commands given */
} latching_state_t;

latching_config_t latching_default_config(void);

extern const bhv_ops_t bhv_latching_ops;

#endif /* SWARMHH_TESTS_STANDING_H */
