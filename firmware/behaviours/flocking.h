/* H3 Flocking (§4.3.5, Fig. 4.9): go to x' = x̄ + S_x cos Ō + x_R,
 * z' = z̄ + S_z sin Ō + z_R, the teammates' mean position, pushed ahead along
 * their mean orientation and away from the nearest obstacle. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H

#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "robot/neighbours.h"
#include "robot/sense.h"

typedef struct flocking_config {
    float s_x;               /* S_x, Table 4.2: 0.5 */
    float s_z;               /* S_z, Table 4.2: 0.5 */
    float flock_radius_m;    /* teammates farther than this are not "nearby" */
} flocking_config_t;

typedef struct flocking_state {
    uint8_t teammates;       /* n at the last step */
    float target_x_m;        /* (x', z') at the last step, world frame */
    float target_y_m;
} flocking_state_t;

flocking_config_t flocking_default_config(void);
void flocking_enter(flocking_state_t *st);

/* One step. `flocking_id` is the heuristic number teammates report in their
 * beacons while flocking; `self_id` is left out of the averages. */
body_twist_t flocking_step(flocking_state_t *st, const flocking_config_t *cfg,
                           const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                           const sense_t *s, const neighbours_t *nbrs, int8_t flocking_id);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H */
