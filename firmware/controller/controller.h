/* The controller seam: who picks the heuristic a robot runs (DESIGN.md's
 * controller table). Each controller is one file (fixed.c, random.c,
 * mab.c) that fills one const ops table; CTRL_LIST below names them once
 * and yields the controller enum, the state union and the dispatch table.
 * The robot calls ctrl_valid / ctrl_init / ctrl_step / ctrl_interval_end
 * and never asks which controller it holds.
 *
 * When the robot calls what, in one control tick (robot/robot.c):
 *   1. ctrl_step, before the heuristic runs: the controller's radio work and
 *      timers; its answer may switch the heuristic at once.
 *   2. the heuristic, avoidance, motors; Eq. 3.4's reward.
 *   3. at an interval's end (T, Table 4.2) ctrl_interval_end with the reward
 *      credited to the heuristic that ran (robot/reward.h: over its own part
 *      of the interval); its answer may switch the heuristic at once.
 * A controller never touches the robot: it reads the HAL's random source,
 * robot id and hyper-heuristic receive queue, and sends through the radio
 * port the robot hands it, so its frames share the robot's sequence
 * numbers. It writes no telemetry: a group decision comes back in its
 * answer and the robot reports it.
 *
 * Adding a controller (say a Q-learner):
 *   1. controller/q.h: its state, ctrl_q_t (and ctrl_q_config_t with a
 *      ctrl_q_default_config() if it has parameters); controller/q.c: its
 *      functions and `const ctrl_ops_t ctrl_q_ops`, listed in
 *      firmware/CMakeLists.txt.
 *   2. One line in CTRL_LIST, X(Q, q), and its #include beside the others:
 *      ROBOT_CTRL_Q, the union member and the table entry follow.
 *   3. tests/unit/firmware/controller/test_q.c (configure fails without it).
 *   4. Only if it has parameters: the field in robot_config_t (and its
 *      default in robot_default_config) and its view in ctrl_env_t, set in
 *      robot.c's make_ctrl_env.
 *   5. Its name in the controller-spec grammar, so runs can ask for it. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_H
#define SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic.h"
#include "behaviours/heuristic_set.h"
#include "controller/fixed.h"
#include "controller/mab.h"
#include "controller/random.h"
#include "swarmhh/hal/hal.h"
#include "swarmhh/proto/frame.h"

/* Every controller, once: X(KIND, name) for ROBOT_CTRL_KIND, the state
 * type ctrl_name_t (controller/name.h) and the ops ctrl_name_ops
 * (controller/name.c). The order is the enum's: FIXED stays 0, the
 * robot's default. */
#define CTRL_LIST(X)                                                                \
    X(FIXED, fixed)   /* fixed:NAME: cfg.heuristic forever */                       \
    X(RANDOM, random) /* random: Simple Random over cfg.set every interval (§4.5.3) */ \
    X(MAB, mab)       /* mab: bandit scores + group decision over cfg.set (§4.2, §4.4) */

/* robot_config_t's `controller` (the name is the robot's: the field and
 * its values predate the seam). */
typedef enum robot_controller {
#define CTRL_ENUM_(kind, name) ROBOT_CTRL_##kind,
    CTRL_LIST(CTRL_ENUM_)
#undef CTRL_ENUM_
    ROBOT_CTRL_COUNT
} robot_controller_t;

/* One controller's state, whichever it is (the firmware has no heap). */
typedef struct ctrl {
    robot_controller_t kind;
    union {
#define CTRL_STATE_(kind, name) ctrl_##name##_t name;
        CTRL_LIST(CTRL_STATE_)
#undef CTRL_STATE_
    };
} ctrl_t;

/* The robot's radio as a controller sends on it: the robot frames the
 * message with its id and its next sequence number and queues it on the
 * hyper-heuristic channel. Returns HAL_OK, or why it was not queued
 * (HAL_ERR_FULL: dropped; HAL_ERR_INVALID: the codec refused it). */
typedef struct ctrl_radio {
    void *owner;
    hal_status_t (*send)(void *owner, proto_type_t type, const proto_msg_t *msg);
} ctrl_radio_t;

/* What a controller is given on every call: the HAL (random source, robot
 * id, the hyper-heuristic channel's receive queue), the radio port, and
 * its part of robot_config_t (views of the robot's fields of those names). */
typedef struct ctrl_env {
    const hal_t *hal;
    ctrl_radio_t radio;
    bhv_id_t heuristic;           /* FIXED: the heuristic run */
    const bhv_set_t *set;         /* RANDOM, MAB: the heuristics chosen among */
    const ctrl_mab_config_t *mab; /* MAB: Table 4.2, selection, decision */
} ctrl_env_t;

/* A group decision as this robot saw it end, for the robot's telemetry
 * (swarmhh_telemetry_group_decision_t): the agreed heuristic, the method
 * (hh_decide_t), how the robot came to it (ROLE_*), the proposals made and
 * the time from its start to agreement. */
typedef struct ctrl_decision {
    bhv_id_t heuristic;
    uint8_t method;
    uint8_t role;
    uint8_t rounds;
    uint32_t consensus_ms;
} ctrl_decision_t;

/* A controller's answer at a tick or an interval's end. */
typedef struct ctrl_answer {
    bool apply;                 /* run `next` now (a no-op if it runs already) */
    bhv_id_t next;
    bool decided;               /* a group decision ended: report `decision` */
    ctrl_decision_t decision;
} ctrl_answer_t;

/* What a controller has done since init, for a console or a test. */
typedef struct ctrl_counters {
    uint32_t decisions;         /* heuristics chosen at decision points (not the first) */
    uint32_t rx_refused;        /* hyper-heuristic frames not for this set, or malformed */
    uint32_t tx_failed;         /* messages the radio did not queue */
} ctrl_counters_t;

/* One controller. Every member is set; the seam checks nothing per call. */
typedef struct ctrl_ops {
    const char *name;           /* as the controller spec spells it */
    /* Whether env's configuration can run (its heuristics implemented, its
     * set within BHV_SET_MAX and the bandit's arms). No HAL call. */
    bool (*valid)(const ctrl_env_t *env);
    /* Fresh state; returns the first heuristic. May draw random numbers. */
    bhv_id_t (*init)(ctrl_t *c, const ctrl_env_t *env);
    /* One tick, before the heuristic runs; `locked`: the running heuristic
     * must not be switched now (an organism over a gap, §5.4.2). */
    void (*step)(ctrl_t *c, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out);
    /* An interval ended in which `ran` was running at its end and is
     * credited with f [m/s] (Eq. 3.4, robot/reward.h's credit). */
    void (*interval_end)(ctrl_t *c, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                         uint32_t now_ms, ctrl_answer_t *out);
    ctrl_counters_t (*counters)(const ctrl_t *c);
} ctrl_ops_t;

#define CTRL_OPS_DECL_(kind, name) extern const ctrl_ops_t ctrl_##name##_ops;
CTRL_LIST(CTRL_OPS_DECL_)
#undef CTRL_OPS_DECL_

/* The ops of controller `kind`, or NULL for a value outside the list. */
const ctrl_ops_t *ctrl_ops_for(robot_controller_t kind);

/* The controller's name ("fixed", "random", "mab"), or NULL. */
const char *ctrl_name(robot_controller_t kind);

/* Whether controller `kind` exists and can run with env's configuration. */
bool ctrl_valid(robot_controller_t kind, const ctrl_env_t *env);

/* Start controller `kind` in *c. Returns false (the robot cannot run) for a
 * kind outside the list or a configuration it refuses; else *first is the
 * heuristic to enter. */
bool ctrl_init(ctrl_t *c, robot_controller_t kind, const ctrl_env_t *env, bhv_id_t *first);

/* One tick of the controller c was started as (ctrl_ops_t.step). */
void ctrl_step(ctrl_t *c, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out);

/* An interval's end for the controller c was started as (ctrl_ops_t.interval_end). */
void ctrl_interval_end(ctrl_t *c, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                       uint32_t now_ms, ctrl_answer_t *out);

ctrl_counters_t ctrl_counters_of(const ctrl_t *c);

/* For the controllers: a set a learner can choose among (1..BHV_SET_MAX
 * heuristics, no more than the bandit's arms, each implemented). */
bool ctrl_set_valid(const bhv_set_t *set);

#endif /* SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_H */
