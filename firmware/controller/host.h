/* The host controller (`host[:SET]`, `host:actions`): the robot runs what an
 * agent outside it chooses, a learner on the host driving a simulated swarm
 * (the Python environment, python/swarmhh) or an operator's console. The
 * choice reaches the firmware through the HAL (hal_host_choice: an index
 * into this controller's choices), never through shared memory, so the
 * robot stays one struct with no globals (DESIGN.md invariants 3, 4).
 *
 *   - `host[:SET]`: the choices are the heuristics of SET (default `8`,
 *     Table 7.2's eight, as for `q`); index i runs set->ids[i].
 *   - `host:actions`: the choices are the Q-action baseline's bins
 *     (behaviours/action.h, Eq. 5.2: ACTION_COUNT of them); index i drives
 *     action i through the action primitive (BHV_ACTION), as q:actions does.
 *
 * Per tick (step): the host's choice is read; when it names another choice
 * than the one running, it is applied at once, before the heuristic runs,
 * unless the running behaviour is locked (an organism over a gap, §5.4.2),
 * in which case it waits. An index out of range, or HAL_HOST_CHOICE_NONE,
 * keeps what runs (at init: choice 0).
 *
 * Per iteration (interval_end, 1 s as for the Q learners, §5.5.1): what a
 * learner observes is reported as an iteration (ctrl_answer_t.iterated, the
 * robot's q_iteration_t telemetry): s, the state the choice ran from; s',
 * Table 5.1's 13 bits now (perception/q_state.h, the q controller's
 * thresholds, ctrl_q_config_t.state); the choice that ran (its index), and
 * r_u, Eq. 5.3's reward: the interval's Eq. 3.4 f credited to what ran, in
 * the percent units of the q controller (ctrl_q_config_t.reward_scale_mps).
 * Nothing is learnt here (epsilon is reported as 0): the host learns from
 * the telemetry, as the simulator knows the firmware's mind only from it
 * (DESIGN.md invariant 8).
 *
 * Readings: every robot beacons (ctrl_ops_t.beacons), so Table 5.1's
 * neighbour bits count the robots within reach as for q; the controller
 * sends nothing on the hyper-heuristic channel and counts frames there as
 * refused. An interval that ended with something else running than the
 * choice (a console's robot_select_heuristic) is reported with the ran
 * index 0xFF (none of the choices). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_HOST_H
#define SWARMHH_FIRMWARE_CONTROLLER_HOST_H

#include <stdbool.h>
#include <stdint.h>

#include "controller/controller_ops.h"

#define CTRL_HOST_RAN_NONE 0xFFu  /* ctrl_iteration_t.heuristic: none of the choices ran */

typedef struct ctrl_host {
    uint16_t state;               /* s: Table 5.1's state when the running choice's iteration began */
    uint8_t running;              /* the choice applied last (an index) */
    bool announced;               /* host:actions: the robot was told `running`'s action */
    uint32_t iterations;          /* iterations reported */
    uint32_t decisions;           /* choices applied after init */
    uint32_t rx_refused;          /* hyper-heuristic frames (none is for this controller) */
} ctrl_host_t;

/* host:actions keeps the same state. */
typedef ctrl_host_t ctrl_host_actions_t;

extern const ctrl_ops_t ctrl_host_ops;
extern const ctrl_ops_t ctrl_host_actions_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_HOST_H */
