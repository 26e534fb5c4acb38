/* What the smoke image's controller brings to the run: its spec, the
 * platform memory it needs, and what it must have done by the end. One
 * implementation per image (CMakeLists.txt): smoke_mab.c for
 * swarmhh_smoke.elf, smoke_q.c for swarmhh_smoke_q.elf; main.c runs
 * either. */
#ifndef SWARMHH_BOARD_MPS2_AN386_SMOKE_CONTROLLER_H
#define SWARMHH_BOARD_MPS2_AN386_SMOKE_CONTROLLER_H

#include <stdint.h>

#include "controller/controller_ops.h"
#include "robot/robot.h"

/* Longest spec a smoke controller may have, NUL included (main's parse
 * error buffer is sized from it). */
#define SMOKE_SPEC_MAX 64u

/* The run main made, for the checks. */
typedef struct smoke_run {
    uint32_t ticks;               /* control ticks run */
    uint32_t control_period_ms;   /* one tick */
    uint32_t interval_ms;         /* the controller's interval (reward.interval_ms) */
} smoke_run_t;

/* The controller, in robot/controller_spec.h's grammar. */
const char *smoke_controller_spec(void);

/* The memory robot_init_with is given (empty when the controller needs none). */
ctrl_storage_t smoke_controller_storage(void);

/* After the run: print the controller's own summary lines and return NULL
 * if it did what the run's length demands, else the reason it did not. */
const char *smoke_controller_finish(const robot_t *robot, const smoke_run_t *run);

#endif /* SWARMHH_BOARD_MPS2_AN386_SMOKE_CONTROLLER_H */
