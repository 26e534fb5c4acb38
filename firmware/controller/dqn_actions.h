/* The DQN controller over actions (DESIGN.md's `dqn:actions`, §6.1, Alg.
 * 13): the baseline of §6.2.1, the Q controller over actions' iteration
 * (controller/q_actions.h: Table 5.1's state, the action bins of Eq. 5.2,
 * 1 s iterations, r_u, alone, no hold, no advice) with the int8 network of
 * controller/dqn_learner.h in place of the Q table. Every iteration in which
 * the action primitive ran is answered as a transition (s, a, r_u, s',
 * stretch 1) for the trainer; the next action is ε-greedy on the network
 * (uniformly random before the first model). Its blobs name the target
 * CTRL_DQN_ACTIONS_TARGET, kind actions, 13 inputs and ACTION_COUNT
 * outputs. Its ops are ctrl_dqn_actions_ops. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_DQN_ACTIONS_H
#define SWARMHH_FIRMWARE_CONTROLLER_DQN_ACTIONS_H

#include <stdbool.h>
#include <stdint.h>

#include "controller/controller_ops.h"
#include "controller/dqn_learner.h"

/* The action bins' name in a blob: Eq. 5.2's bins, 14 of them (behaviours/action.h). */
#define CTRL_DQN_ACTIONS_TARGET "eq5.2_actions_14"

typedef struct ctrl_dqn_actions {
    ctrl_dqn_learner_t learner;
    uint16_t state;               /* s: the state the running action was chosen in */
    uint8_t running;              /* that action (action_id_t) */
    bool announced;               /* the robot was told `running` */
    uint32_t iterations;          /* transitions reported */
    uint32_t decisions;
    uint32_t rx_refused;          /* hyper-heuristic frames (none is for this controller) */
} ctrl_dqn_actions_t;

extern const ctrl_ops_t ctrl_dqn_actions_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_DQN_ACTIONS_H */
