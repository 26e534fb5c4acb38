/* A robot's whole firmware state and its control tick: sense, decide,
 * act, all through the HAL it is bound to. One robot_t per robot; the
 * firmware has no other mutable state (DESIGN.md invariant 3). */
#ifndef SWARMHH_FIRMWARE_ROBOT_ROBOT_H
#define SWARMHH_FIRMWARE_ROBOT_ROBOT_H

#include <stdint.h>

#include "behaviours/collision_avoidance.h"
#include "behaviours/gap_avoidance.h"
#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "swarmhh/hal/hal.h"

typedef struct robot_config {
    diff_drive_config_t drive;          /* Table 3.1 */
    target_reaching_config_t reach;     /* Eq. 3.3, Table 3.1 */
    collision_avoidance_config_t avoid; /* Table 4.2 */
    gap_avoidance_config_t gap;         /* §4.3, Alg. 5 */
    float cruise_speed_mps;             /* forward speed when nothing else commands one */
    uint32_t control_period_ms;         /* one control tick */
} robot_config_t;

/* Everything one robot's firmware knows, in one struct. */
typedef struct robot {
    const hal_t *hal;
    robot_config_t cfg;
    gap_avoidance_t gap;
    uint32_t ticks;                     /* control ticks run since robot_init */
    body_twist_t last_cmd;              /* body twist commanded at the last tick */
} robot_t;

/* Thesis defaults for every part of the robot. */
robot_config_t robot_default_config(void);

/* Bind a robot to its HAL and reset its state. */
void robot_init(robot_t *robot, const hal_t *hal, const robot_config_t *cfg);

/* One control tick: read the sensors, run gap avoidance (Alg. 5) and
 * collision avoidance (Alg. 4) over the cruise command, convert to wheel
 * speeds (Eq. 3.1, 3.2) and command the motors. */
void robot_step(robot_t *robot);

#endif /* SWARMHH_FIRMWARE_ROBOT_ROBOT_H */
