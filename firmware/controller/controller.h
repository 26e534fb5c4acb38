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
 * A controller never touches the robot: it reads the HAL's random source
 * and robot id, and sends and receives through the radio port the robot
 * hands it, so its frames share the robot's frame counter and every frame
 * it hears has passed the robot's checks. It writes no telemetry: a group decision comes back in its
 * answer and the robot reports it.
 *
 * Adding a controller (say a Q-learner):
 *   1. controller/q.h (including controller/controller_ops.h): its state
 *      ctrl_q_t, `extern const ctrl_ops_t ctrl_q_ops` (and ctrl_q_config_t
 *      with a ctrl_q_default_config() if it has parameters);
 *      controller/q.c: the ops, listed in firmware/CMakeLists.txt. It does
 *      not include controller.h (the include-cycle check would refuse it).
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

#include "controller/controller_ops.h"
#include "controller/dqn.h"
#include "controller/dqn_actions.h"
#include "controller/fixed.h"
#include "controller/host.h"
#include "controller/mab.h"
#include "controller/q.h"
#include "controller/q_actions.h"
#include "controller/random.h"

/* Every controller, once: X(KIND, name) for ROBOT_CTRL_KIND, the state
 * type ctrl_name_t and the ops ctrl_name_ops (both declared in
 * controller/name.h, the ops defined in controller/name.c). The order is the enum's: FIXED stays 0, the
 * robot's default. */
#define CTRL_LIST(X)                                                                \
    X(FIXED, fixed)         /* fixed:NAME: cfg.heuristic forever */                          \
    X(RANDOM, random)       /* random: Simple Random over cfg.set every interval (§4.5.3) */ \
    X(MAB, mab)             /* mab: bandit scores + group decision over cfg.set (§4.2, §4.4) */ \
    X(Q, q)                 /* q: tabular Q over cfg.set, teaming, advising (§5.2, §5.3) */  \
    X(Q_ACTIONS, q_actions) /* q:actions: tabular Q over Eq. 5.2's action bins (§5.1) */          \
    X(DQN, dqn)             /* dqn: int8 network over cfg.set, Q's teams and holds (§6.1, Alg. 14) */ \
    X(DQN_ACTIONS, dqn_actions) /* dqn:actions: int8 network over the action bins (Alg. 13) */      \
    X(HOST, host)           /* host[:SET]: the heuristic a host agent chooses (through the HAL) */ \
    X(HOST_ACTIONS, host_actions) /* host:actions: the action bin a host agent chooses */

/* robot_config_t's `controller` (the name is the robot's: the field and
 * its values predate the seam). */
typedef enum robot_controller {
#define CTRL_ENUM_(kind, name) ROBOT_CTRL_##kind,
    CTRL_LIST(CTRL_ENUM_)
#undef CTRL_ENUM_
    ROBOT_CTRL_COUNT
} robot_controller_t;

/* One controller's state, whichever it is (the firmware has no heap). */
typedef union ctrl_state {
#define CTRL_STATE_(kind, name) ctrl_##name##_t name;
    CTRL_LIST(CTRL_STATE_)
#undef CTRL_STATE_
} ctrl_state_t;

typedef struct ctrl {
    robot_controller_t kind;
    ctrl_state_t state;         /* the member of `kind` is live */
} ctrl_t;

/* The ops of controller `kind`, or NULL for a value outside the list. */
const ctrl_ops_t *ctrl_ops_for(robot_controller_t kind);

/* The controller's name as the spec spells it ("fixed", "random", "mab",
 * "q", "q:actions", "dqn", "dqn:actions"), or NULL. */
const char *ctrl_name(robot_controller_t kind);

/* Controller `kind`'s own iteration [ms] (ctrl_ops_t.iteration_ms), 0 for
 * the robot's default interval or a kind outside the list. */
uint32_t ctrl_iteration_ms(robot_controller_t kind);

/* Whether robots running controller `kind` always beacon (ctrl_ops_t.beacons). */
bool ctrl_beacons(robot_controller_t kind);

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

#endif /* SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_H */
