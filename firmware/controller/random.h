/* The random controller (DESIGN.md's `random[:SET]`): Simple Random
 * (§4.5.3), a heuristic of cfg.set drawn uniformly from the HAL's random
 * source at init and at every interval's end, except while the running one
 * is locked (an organism over a gap keeps its heuristic, §5.4.2). It learns
 * nothing from the reward. Its ops are ctrl_random_ops
 * (controller/controller.h). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_RANDOM_H
#define SWARMHH_FIRMWARE_CONTROLLER_RANDOM_H

#include <stdint.h>

#include "controller/controller_ops.h"

typedef struct ctrl_random {
    uint32_t draws;               /* heuristics drawn at interval ends */
} ctrl_random_t;

extern const ctrl_ops_t ctrl_random_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_RANDOM_H */
