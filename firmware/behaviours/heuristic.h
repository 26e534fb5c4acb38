/* The heuristic interface: every behaviour of the repository is a step
 * function over its own state and the sensor snapshot (DESIGN.md invariant
 * 2), with enter and exit hooks. Numbering follows Table 7.1 (the
 * 9-heuristic repository); the hyper-heuristic layer sees only indices. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H

#include <stdbool.h>

#include "behaviours/exploring.h"
#include "motion/kinematics.h"
#include "robot/sense.h"
#include "swarmhh/hal/hal.h"

/* Table 7.1 numbering. */
typedef enum bhv_id {
    BHV_BRIDGING_H = 0,   /* H0 */
    BHV_SWEEPING,         /* H1 */
    BHV_EXPLORING,        /* H2 */
    BHV_FLOCKING,         /* H3 */
    BHV_CIRCLING,         /* H4 */
    BHV_RASTER_H,         /* H5 */
    BHV_RASTER_V,         /* H6 */
    BHV_NEIGHBOURHOOD,    /* H7 */
    BHV_BRIDGING_V,       /* H8 */
    BHV_COUNT
} bhv_id_t;

/* Configuration of every heuristic, each from its default-config function. */
typedef struct bhv_config {
    exploring_config_t exploring;
} bhv_config_t;

/* The running heuristic's own state; one at a time. */
typedef struct bhv_state {
    bhv_id_t id;
    union {
        exploring_state_t exploring;
    } u;
} bhv_state_t;

/* What a heuristic asks of the robot this tick. */
typedef struct bhv_output {
    body_twist_t cmd;
    bool avoid_collisions;   /* run Alg. 4 over cmd */
    bool avoid_gaps;         /* run Alg. 5 over cmd */
} bhv_output_t;

/* What every heuristic call gets: the HAL (for randomness and the gripper),
 * this tick's snapshot, the drive limits and the heuristics' configuration. */
typedef struct bhv_ctx {
    const hal_t *hal;
    const sense_t *sense;
    const diff_drive_config_t *drive;
    const bhv_config_t *cfg;
} bhv_ctx_t;

bhv_config_t bhv_default_config(void);

/* The heuristic's name ("exploring"), or NULL for an id out of range. */
const char *bhv_name(bhv_id_t id);

/* The id named `name`, or BHV_COUNT if none is. */
bhv_id_t bhv_from_name(const char *name);

/* Whether this firmware has the heuristic yet (the repository grows one
 * file per heuristic under behaviours/). */
bool bhv_implemented(bhv_id_t id);

/* Start heuristic `id`; returns false (state untouched) if it is not
 * implemented. */
bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_ctx_t *ctx);

/* One tick of the running heuristic. */
void bhv_step(bhv_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out);

/* Leave the running heuristic, releasing what it holds (e.g. the gripper). */
void bhv_exit(bhv_state_t *st, const bhv_ctx_t *ctx);

/* True while the heuristic must not be switched away from (an organism
 * over a gap, §5.4.2). */
bool bhv_locked(const bhv_state_t *st);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H */
