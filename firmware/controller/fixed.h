/* The fixed controller (DESIGN.md's `fixed:NAME`): one heuristic, the
 * robot's cfg.heuristic, from init to the end of the run; it never switches
 * (a console or a test may still switch the robot, robot_select_heuristic).
 * Its ops are ctrl_fixed_ops (controller/controller.h). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_FIXED_H
#define SWARMHH_FIRMWARE_CONTROLLER_FIXED_H

#include "behaviours/heuristic.h"
#include "controller/controller_ops.h"

typedef struct ctrl_fixed {
    bhv_id_t heuristic;           /* the heuristic it started */
} ctrl_fixed_t;

extern const ctrl_ops_t ctrl_fixed_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_FIXED_H */
