/* The Q controller over actions (DESIGN.md's `q:actions`, §5.1, Alg. 10):
 * the thesis's baseline, tabular Q-learning over the discretised actions of
 * Eq. 5.2 (behaviours/action.h: 14 bins of v, ω and the gripper) instead
 * of heuristics, so that it can be compared with the Q controller over
 * heuristics (controller/q.h) on the same state, iteration and reward:
 *   - state: Table 5.1's 13 bits (perception/q_state.h), the q
 *     controller's thresholds (ctrl_q_config_t.state);
 *   - iteration: one interval of the robot's reward, the run's T (1 s for
 *     every q spec, §5.5.1: "each time interval is 1 second");
 *   - reward: r_u, the interval's Eq. 3.4 f credited to what ran, in the
 *     percent units of the q controller (ctrl_q_config_t.reward_scale_mps);
 *   - learner: hh/hh_qtable.h with the q controller's Table 5.2
 *     configuration (ctrl_q_config_t.table: α 0.01, γ 0.7, ε 0.5 decaying),
 *     k = ACTION_COUNT.
 * Every iteration (Alg. 10 lines 4-12): observe s' and r_u for the action
 * that ran, update Q(s, a) by Eq. 5.5 (the same update as Eq. 5.6), choose
 * the next action ε-greedily in s' and answer it (ctrl_answer_t.act); the
 * robot runs it through the action primitive (BHV_ACTION) until the next
 * iteration's end. The first action is chosen at init from the state then
 * and named at the first step.
 *
 * Readings:
 *  - One learner per robot, alone. §5.2's teams form over cooperative
 *    heuristics and share their reward, and no action is cooperative:
 *    ctrl_q_config_t.teaming is not read. Importance advising (§5.3, Alg.
 *    12) is advising over heuristics and the thesis's baseline has none: a
 *    configuration with advising is not valid (and the spec refuses
 *    q:actions:advise).
 *  - The safety layers stay (behaviours/action.h): Alg. 5 and Alg. 4 act
 *    on every action, as on every heuristic.
 *  - An interval in which the primitive did not run at its end (a console
 *    switched the robot to a heuristic) teaches nothing about actions: no
 *    update; the next action is still chosen.
 *  - A locked behaviour (only a console-chosen heuristic can be one) is
 *    not switched away from; the chosen action waits for the primitive.
 *  - The controller sends nothing; frames on the hyper-heuristic channel
 *    (other controllers' in a mixed run) are read and counted as refused.
 *
 * A second controller, not a mode of q: the two share the learner and the
 * state (hh_qtable, q_state) but nothing of q's own work (teams, shares,
 * advice, the windows waited for them, heuristic sets), and a mode would
 * put a branch on "actions" into each of those paths.
 *
 * Storage: the Q table for ACTION_COUNT actions, HH_QTABLE_BYTES(14) =
 * 464 KiB, is the platform's (ctrl_env_t.storage, robot.h's
 * robot_ctrl_storage_values). Its ops are ctrl_q_actions_ops
 * (controller/controller.h). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_Q_ACTIONS_H
#define SWARMHH_FIRMWARE_CONTROLLER_Q_ACTIONS_H

#include <stdbool.h>
#include <stdint.h>

#include "controller/controller_ops.h"
#include "hh/hh_qtable.h"

typedef struct ctrl_q_actions {
    hh_qtable_t table;            /* over env->storage, k = ACTION_COUNT */
    uint16_t state;               /* s: the state the running action was chosen in */
    uint8_t running;              /* that action (action_id_t) */
    bool announced;               /* the robot was told `running` (the first step tells it) */
    uint32_t iterations;          /* Q updates */
    uint32_t decisions;           /* actions chosen at iterations' ends */
    uint32_t rx_refused;          /* hyper-heuristic frames (none is for this controller) */
} ctrl_q_actions_t;

/* The parts of its iteration the DQN controller over actions
 * (controller/dqn_actions.h) shares: drain the hyper-heuristic channel
 * (every frame counted in *rx_refused); answer `action` through the action
 * primitive (not switched to while locked); the iteration an update over
 * actions reports (alone: r = r_u, never held). */
void ctrl_q_actions_drain(const ctrl_env_t *env, uint32_t *rx_refused);
void ctrl_q_actions_act(uint8_t action, bool locked, ctrl_answer_t *out);
ctrl_iteration_t ctrl_q_actions_iteration(uint32_t iteration, uint16_t s, uint16_t s_next, uint8_t a, uint8_t next,
                                          float r_u, float epsilon);

extern const ctrl_ops_t ctrl_q_actions_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_Q_ACTIONS_H */
