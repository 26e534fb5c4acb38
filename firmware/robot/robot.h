/* A robot's whole firmware state and its control tick: sense, run the
 * current heuristic, apply gap (Alg. 5) and collision (Alg. 4) avoidance,
 * drive (Eq. 3.1, 3.2), measure its reward (Eq. 3.4) and report telemetry,
 * all through the HAL it is bound to. One robot_t per robot; the firmware has
 * no other mutable state (DESIGN.md invariant 3). */
#ifndef SWARMHH_FIRMWARE_ROBOT_ROBOT_H
#define SWARMHH_FIRMWARE_ROBOT_ROBOT_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/collision_avoidance.h"
#include "behaviours/gap_avoidance.h"
#include "behaviours/heuristic.h"
#include "behaviours/heuristic_set.h"
#include "controller/controller.h"
#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/neighbours.h"
#include "robot/reward.h"
#include "perception/sense.h"
#include "swarmhh/hal/hal.h"
#include "swarmhh/proto/frame.h"
#include "util/fw_random.h"

typedef struct robot_config {
    diff_drive_config_t drive;          /* Table 3.1 */
    target_reaching_config_t reach;     /* Eq. 3.3, Table 3.1 */
    collision_avoidance_config_t avoid; /* Table 4.2 */
    gap_avoidance_config_t gap;         /* §4.3, Alg. 5 */
    bhv_config_t bhv;                   /* the heuristics' parameters */
    reward_config_t reward;             /* Eq. 3.4, Table 4.2 */
    robot_controller_t controller;      /* who picks the heuristic (controller/controller.h) */
    bhv_id_t heuristic;                 /* ROBOT_CTRL_FIXED: the heuristic run */
    bhv_set_t set;                      /* ROBOT_CTRL_RANDOM, _MAB: the heuristics chosen among */
    ctrl_mab_config_t mab;              /* ROBOT_CTRL_MAB: Table 4.2, selection, decision */
    ctrl_q_config_t q;                  /* ROBOT_CTRL_Q: Table 5.2, teaming, advising; _Q_ACTIONS: its table and state */
    bool collision_avoidance;           /* Alg. 4 on (tests may turn it off) */
    bool gap_avoidance;                 /* Alg. 5 on (tests may turn it off) */
    uint32_t control_period_ms;         /* one control tick */
    uint32_t beacon_period_ms;          /* beacons while the heuristic asks for them */
    uint32_t neighbour_max_age_ms;      /* a neighbour not heard this long is forgotten */
} robot_config_t;

/* Everything one robot's firmware knows, in one struct. */
typedef struct robot {
    const hal_t *hal;
    fw_rng_t rng;                       /* the HAL's random source, for behaviours */
    robot_config_t cfg;
    bhv_state_t bhv;
    gap_avoidance_t gap;
    reward_t reward;
    neighbours_t neighbours;            /* from beacons on the control channel */
    bhv_inbox_t inbox;                  /* control messages for the running heuristic */
    uint32_t tx_counter;                /* frames framed, on both channels: v1's sequence is its low
                                         * 16 bits, v2's frame counter all 32 (proto frame.h) */
    uint32_t last_beacon_ms;
    bool beacon_sent;                   /* a beacon has gone out since init */
    /* Authenticated radio (docs/security.md): with a swarm key from the HAL
     * (hal_radio_key, read at init) every frame sent is v2 and every frame
     * received must be v2, carry a valid MAC and be fresh in `replay`. */
    bool radio_auth;
    proto_frame_key_t radio_key;
    proto_replay_t replay;              /* per-sender windows (v2 only) */
    uint32_t rx_rejected;               /* frames refused, either channel, any reason */
    uint32_t rx_refused_by[PROTO_FRAME_STATUS_COUNT]; /* ... by proto_frame_status_t */
    uint32_t rx_reported;               /* rx_rejected as last sent in telemetry (radio_rx_t) */
    uint32_t gripper_refused;           /* connects the HAL refused */
    uint32_t ticks;                     /* control ticks run since robot_init */
    bool gap_sensed;                    /* a gap sensor has seen a gap since robot_init ... */
    uint32_t gap_sensed_ms;             /* ... last at this time (ctrl_env_t.gap_age_ms) */
    body_twist_t last_cmd;              /* body twist commanded at the last tick */
    reward_interval_t last_interval;    /* the last finished interval */
    ctrl_t ctrl;                        /* the controller's state (cfg.controller's kind) */
    ctrl_storage_t storage;             /* the platform's memory for the controller (robot_init_with) */
    bool locked_reported;               /* the lock as last reported in telemetry */
    uint8_t action;                     /* the action a controller over actions drives (bhv_ctx_t.action) */
} robot_t;

/* Thesis defaults for every part of the robot; runs H2 Exploring; the set
 * is Table 7.1's nine. */
robot_config_t robot_default_config(void);

/* Bind a robot to its HAL, reset its state and enter its first heuristic
 * (cfg->heuristic, or a random one of cfg->set). Returns false, with the
 * robot unusable, if a heuristic it could run is not implemented. */
bool robot_init(robot_t *robot, const hal_t *hal, const robot_config_t *cfg);

/* robot_init with the platform's memory for the controller: the Q
 * controllers' table (robot_ctrl_storage_values / _counts elements for
 * cfg), which must outlive the robot. robot_init is this with no storage;
 * a controller that needs storage is then refused. */
bool robot_init_with(robot_t *robot, const hal_t *hal, const robot_config_t *cfg, const ctrl_storage_t *storage);

/* The elements of ctrl_storage_t.values and .counts the Q controller needs
 * for a set of k heuristics, or the Q controller over actions for k =
 * ACTION_COUNT (hh/hh_qtable.h). */
size_t robot_q_storage_values(uint8_t k);
size_t robot_q_storage_counts(void);

/* The elements of ctrl_storage_t.values and .counts cfg's controller needs:
 * 0 for a controller that keeps no table. */
size_t robot_ctrl_storage_values(const robot_config_t *cfg);
size_t robot_ctrl_storage_counts(const robot_config_t *cfg);

/* The learning controller's policy (controller/q.h, hh/hh_policy.h), as a
 * board's loader or the simulator's --save-policy / --load-policy use it:
 * its size in bytes (0: the controller keeps none), saved into buf, or
 * loaded from a blob (the table is replaced only if every check passes).
 * HH_POLICY_ERR_ARG for a controller without a policy. Load before the first
 * robot_step: the first heuristic was chosen from the fresh table. */
size_t robot_policy_size(const robot_t *robot);
hh_policy_status_t robot_policy_save(const robot_t *robot, uint8_t *buf, size_t cap, size_t *len_out);
hh_policy_status_t robot_policy_load(robot_t *robot, const uint8_t *blob, size_t len);

/* The DQN controllers (controller/dqn_learner.h): the words of
 * ctrl_storage_t.model cfg's controller needs (0 for any other); the
 * acting model blob (its length, 0 with none or another controller; *blob
 * points into the robot's storage until its next step); a blob loaded as
 * the acting model at once, with the holder's checks (nn_model_offer, then
 * a commit; NN_BLOB_ERR_ARG for another controller; a rejected blob leaves
 * the model as it was and is counted); and the learner's counters and
 * model holder (NULL for another controller). */
size_t robot_ctrl_storage_model_words(const robot_config_t *cfg);
size_t robot_model_blob(const robot_t *robot, const uint8_t **blob);
nn_blob_status_t robot_model_load(robot_t *robot, const uint8_t *blob, size_t len);
const ctrl_dqn_counters_t *robot_dqn_counters(const robot_t *robot, const nn_model_t **model);

/* One control tick. */
void robot_step(robot_t *robot);

/* Switch to heuristic `id` now, through the same path as a decision point
 * (the running one exits, releasing what it holds; the rest of the interval
 * is credited to `id`; nothing happens if `id` runs already), whatever the
 * controller; for a board's console and for tests. Returns false (nothing
 * changed) if `id` is no heuristic (not implemented, or the action
 * primitive, which only its controller drives). A fixed controller keeps
 * running `id` from then on; a learning one switches again at its next
 * decision. */
bool robot_select_heuristic(robot_t *robot, bhv_id_t id);

#endif /* SWARMHH_FIRMWARE_ROBOT_ROBOT_H */
