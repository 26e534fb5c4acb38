/* H3 Flocking (§4.3.5, Fig. 4.9): go to x' = x̄ + S_x cos Ō + x_R,
 * z' = z̄ + S_z sin Ō + z_R, the teammates' mean position, pushed ahead along
 * their mean orientation and away from the nearest obstacle. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/neighbours.h"
#include "perception/sense.h"
#include "behaviours/bhv.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

typedef struct flocking_config {
    float s_x;               /* S_x, Table 4.2: 0.5 */
    float s_z;               /* S_z, Table 4.2: 0.5 */
    float flock_radius_m;    /* teammates farther than this are not "nearby" */
    float turn_tolerance_rad;  /* the turn away after a stall is done within this */
    uint32_t turn_timeout_ms;  /* a turn away that takes longer is cut short */
    uint32_t run_ms;         /* after the turn away, straight ahead at V_max this long */
} flocking_config_t;

typedef struct flocking_state {
    uint8_t teammates;       /* n at the last step */
    float target_x_m;        /* (x', z') at the last step, world frame */
    float target_y_m;
    bool turning;            /* turning away on the spot after a stall ... */
    bool running;            /* ... then running straight from there */
    float turn_heading_rad;  /* the turn's world heading */
    uint32_t turn_start_ms;  /* when the turn, then the run, began */
} flocking_state_t;

flocking_config_t flocking_default_config(void);
void flocking_enter(flocking_state_t *st);

/* The robot has made no progress (the dispatch's stall watch, after its
 * back-off): turn on the spot to a heading drawn within ±π/2 of straight
 * back, run straight for run_ms, then flock on. Teammates average the new
 * heading into Ō meanwhile. */
void flocking_blocked(flocking_state_t *st, const fw_rng_t *rng, const sense_t *s);

/* One step. `flocking_id` is the heuristic number teammates report in their
 * beacons while flocking; `self_id` is left out of the averages. */
body_twist_t flocking_step(flocking_state_t *st, const flocking_config_t *cfg,
                           const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                           const sense_t *s, const neighbours_t *nbrs, int8_t flocking_id);

/* H3 Flocking for the registry (heuristic.h). */
extern const bhv_ops_t bhv_flocking_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_FLOCKING_H */
