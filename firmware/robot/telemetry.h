/* Telemetry the firmware emits through the HAL: LCM-encoded proto/telemetry
 * messages about what the robot is doing (DESIGN.md invariant 8). */
#ifndef SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H
#define SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic.h"
#include "controller/controller_ops.h"
#include "robot/reward.h"
#include "swarmhh/hal/hal.h"
#include "swarmhh/proto/status.h"

/* The heuristic in use and its lock (swarmhh_telemetry_robot_heuristic_t). */
void telemetry_heuristic(const hal_t *hal, uint32_t now_ms, bhv_id_t id, bool locked);

/* A finished reward interval (swarmhh_telemetry_interval_reward_t). */
void telemetry_interval_reward(const hal_t *hal, const reward_interval_t *done);

/* A group decision as this robot saw it end
 * (swarmhh_telemetry_group_decision_t): the agreed heuristic, the decision
 * method (hh_decide_t), how the robot came to it (ROLE_*), the proposals
 * made, the time from its start to agreement and whose decision it was. */
void telemetry_group_decision(const hal_t *hal, uint32_t now_ms, const ctrl_decision_t *d);

/* This robot began or stopped leading a group decision
 * (swarmhh_telemetry_group_lead_t). */
void telemetry_group_lead(const hal_t *hal, uint32_t now_ms, uint8_t method, bool leading);

/* A learning controller's iteration (swarmhh_telemetry_q_iteration_t), its
 * heuristics as repository ids through `set`, or its actions as action ids
 * (behaviours/action.h) with `actions` set. */
void telemetry_q_iteration(const hal_t *hal, uint32_t now_ms, const bhv_set_t *set, const ctrl_iteration_t *it);

/* A sharing MAB's bandit update (swarmhh_telemetry_mab_update_t), its
 * heuristic as a repository id through `set`. */
void telemetry_mab_update(const hal_t *hal, uint32_t now_ms, const bhv_set_t *set, const ctrl_update_t *u);

/* A DQN controller's transition (swarmhh_telemetry_dqn_transition_t) from
 * the iteration it learnt from: s, the set index or action that ran, r,
 * s', the stretch, and the sequence of the model it acted with. */
void telemetry_dqn_transition(const hal_t *hal, uint32_t now_ms, const ctrl_iteration_t *it, uint32_t model_sequence);

/* The frames the robot refused so far (swarmhh_telemetry_radio_rx_t):
 * `rejected` in all, by_status[s] with proto_frame_status_t s. */
void telemetry_radio_rx(const hal_t *hal, uint32_t now_ms, uint32_t rejected,
                        const uint32_t by_status[PROTO_FRAME_STATUS_COUNT]);

#endif /* SWARMHH_FIRMWARE_ROBOT_TELEMETRY_H */
