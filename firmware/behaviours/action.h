/* The action primitive: the discretised actions of Eq. 5.2 that the
 * baseline learner over actions (q:actions, Alg. 10, §5.1) chooses among,
 * and the behaviour that executes the one chosen. It is no heuristic: it
 * has no control program of its own (§5.2: a heuristic "selects an action
 * given a state"; here the learner does), so no heuristic set, fixed:NAME
 * or console may name it (BHV_FLAG_PRIMITIVE, heuristic.h's
 * bhv_heuristic). The controller names the action in its answer
 * (controller_ops.h: ctrl_answer_t.act), the robot keeps it and hands it to
 * this behaviour every tick in bhv_ctx_t.action; the behaviour turns it
 * into the bhv_output_t every behaviour produces, and the robot writes that
 * to the HAL (DESIGN.md invariant 2).
 *
 * The bins. Eq. 5.2: a = (v, ω, m, g), v ∈ [v_min, v_max], ω ∈ [ω_min,
 * ω_max], m a message, g ∈ G = {0, 1, 2} the gripper; §5.1: "all
 * dimensions are divided into bins according to the lower and upper
 * limits". The thesis gives no bin counts. Here:
 *
 *  - v ∈ {0, V_max/2, V_max, −V_max/2} (V_max = 0.5 m/s, Table 3.1): the
 *    range [−V_max/2, V_max] in steps of V_max/2. V_max is the roaming
 *    heuristics' speed (exploring's v_exp) and cleans fastest (Eq. 3.4's f
 *    is distance times dirt); V_max/2 is the lines' and the stall watch's
 *    speed (line.c, bridging.c, stall_watch.c), and with a turn it gives the
 *    tightest moving arc (radius 0.38 m, against 1.3 m at V_max, below); 0
 *    turns on the spot or stands (connecting needs it, below). Reversing is kept
 *    (the robot has a back gap sensor and back camera, and backing off is
 *    the only way to leave something straight ahead without turning first),
 *    at V_max/2, the speed the stall watch backs off at: cleaning does not
 *    need it faster, and Alg. 5 sees a gap behind only at the back sensor.
 *  - ω ∈ {0, +Ω_max, −Ω_max} (Ω_max = 0.66 rad/s, Table 3.1): straight, or
 *    the hardest turn either way, as the heuristics turn (target reaching
 *    saturates at Ω_max). A half-rate turn each way would make 4 × 5 = 20
 *    motion bins, over the table's 16 (below).
 *    At (V_max, ±Ω_max) the outer wheel would need 3.78 rad/s, over the
 *    motors' 2.99 (robot_facts.h: HAL_WHEEL_MAX_RADPS); the HAL clamps each
 *    wheel, so that bin drives a wide arc of 0.43 m/s and 0.33 rad/s
 *    (radius 1.3 m), as exploring's curls at V_max do, distinct from
 *    (V_max/2, ±Ω_max).
 *  - g: the three values of G read as keep (0), connect (1) and release
 *    (2), bhv_gripper_cmd_t's order. The twelve motion bins keep the
 *    gripper as it is (a connection outlives a change of action); connect
 *    and release are two more actions, each standing still: the gripper
 *    holds a robot only with its centre 0.55-0.75 m ahead and within 0.2
 *    rad of the heading (robot_facts.h), which a moving or turning robot
 *    keeps only by chance. The full product 4 × 3 × 3 = 36 would exceed the
 *    table's 16 and spend two thirds of it on combinations that do nothing
 *    (a connect while nothing is aligned is refused; a release while open
 *    does nothing).
 *  - m: no messages are learnt. The messages of Table 3.2 are parts of the
 *    heuristics' protocols (votes, scores, a line's move and stop, the
 *    beacons flocking and lines read); a robot that runs no protocol gives
 *    a received message no meaning, so a learnt send would change neither
 *    state nor reward and only dilute exploration. The primitive sends no
 *    beacon either (Table 5.1's neighbour bits count robots heard, so among
 *    robots learning actions they read 0, as a constant reading of "> 2"
 *    with beacons would carry no more).
 *
 * 4 × 3 + 2 = 14 actions (ACTION_COUNT), the Q table's k: at most 16, the
 * Q-score row (hh_qtable.h's HH_QTABLE_HEURISTICS_MAX, which q_actions.c
 * asserts). Action 0 is "stand still, gripper as it is", what the
 * primitive does before its controller's first choice and for a value out
 * of range.
 *
 * How a bin is executed, every tick while it is the chosen one:
 *  - the twist goes through the robot's safety layers as every heuristic's
 *    does: Alg. 5 gap avoidance, then Alg. 4 collision avoidance, except
 *    that Alg. 4 is off while v = 0 (BHV_FLAG_TURNS_ON_SPOT, as for the
 *    heuristics that turn on the spot): a robot standing or turning in
 *    place cannot run into anything, and Alg. 4's ω_multi (K_ω = 10 /s,
 *    Table 4.2) would replace the learnt turn and turn a robot away from
 *    the partner it is standing to connect to. The thesis's heuristics "all
 *    include the same collision avoidance (Algorithm 4) and gap avoidance
 *    (Algorithm 5)" (§5.4) and its robots for both methods have the same
 *    hardware (§4.3); the Q-action robots are read as keeping them too (the
 *    thesis says the action learner "fails to learn to cross onto other
 *    surfaces" in the gaps environment, not that it falls in). The
 *    simulator counts falls either way, and --no-gap-avoidance and
 *    --no-collision-avoidance turn them off for every robot.
 *  - the stall watch and edge escape (stall_watch.h) do not apply: they are
 *    the roaming heuristics' own recovery, domain knowledge the learner
 *    has to find for itself.
 *  - connect asks the gripper to latch whenever it is open (so a robot that
 *    comes into line during the second is caught); release lets go when it
 *    is connected. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_ACTION_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_ACTION_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/bhv.h"
#include "motion/kinematics.h"

/* The linear-speed bins (values: action_config_t.v_mps). */
typedef enum action_v_bin {
    ACTION_V_STOP = 0,        /* 0 */
    ACTION_V_HALF,            /* V_max / 2 */
    ACTION_V_FULL,            /* V_max */
    ACTION_V_BACK,            /* −V_max / 2 */
    ACTION_V_BIN_COUNT
} action_v_bin_t;

/* The angular-speed bins (values: action_config_t.omega_radps), CCW positive. */
typedef enum action_omega_bin {
    ACTION_OMEGA_STRAIGHT = 0, /* 0 */
    ACTION_OMEGA_LEFT,         /* +Ω_max */
    ACTION_OMEGA_RIGHT,        /* −Ω_max */
    ACTION_OMEGA_BIN_COUNT
} action_omega_bin_t;

/* Every action once: X(ID, name, v bin, ω bin, gripper). The position is
 * the action's index, what the learner and its telemetry see. */
#define ACTION_LIST(X)                                                                      \
    X(STOP, stop, ACTION_V_STOP, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_KEEP)                   \
    X(SPIN_LEFT, spin_left, ACTION_V_STOP, ACTION_OMEGA_LEFT, BHV_GRIPPER_KEEP)             \
    X(SPIN_RIGHT, spin_right, ACTION_V_STOP, ACTION_OMEGA_RIGHT, BHV_GRIPPER_KEEP)          \
    X(HALF, half, ACTION_V_HALF, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_KEEP)                   \
    X(HALF_LEFT, half_left, ACTION_V_HALF, ACTION_OMEGA_LEFT, BHV_GRIPPER_KEEP)             \
    X(HALF_RIGHT, half_right, ACTION_V_HALF, ACTION_OMEGA_RIGHT, BHV_GRIPPER_KEEP)          \
    X(FULL, full, ACTION_V_FULL, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_KEEP)                   \
    X(FULL_LEFT, full_left, ACTION_V_FULL, ACTION_OMEGA_LEFT, BHV_GRIPPER_KEEP)             \
    X(FULL_RIGHT, full_right, ACTION_V_FULL, ACTION_OMEGA_RIGHT, BHV_GRIPPER_KEEP)          \
    X(BACK, back, ACTION_V_BACK, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_KEEP)                   \
    X(BACK_LEFT, back_left, ACTION_V_BACK, ACTION_OMEGA_LEFT, BHV_GRIPPER_KEEP)             \
    X(BACK_RIGHT, back_right, ACTION_V_BACK, ACTION_OMEGA_RIGHT, BHV_GRIPPER_KEEP)          \
    X(CONNECT, connect, ACTION_V_STOP, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_CONNECT)          \
    X(RELEASE, release, ACTION_V_STOP, ACTION_OMEGA_STRAIGHT, BHV_GRIPPER_RELEASE)

typedef enum action_id {
#define ACTION_ENUM_(ID, name, v, w, g) ACTION_##ID,
    ACTION_LIST(ACTION_ENUM_)
#undef ACTION_ENUM_
    ACTION_COUNT
} action_id_t;

/* The bins' values. */
typedef struct action_config {
    float v_mps[ACTION_V_BIN_COUNT];           /* by action_v_bin_t */
    float omega_radps[ACTION_OMEGA_BIN_COUNT]; /* by action_omega_bin_t */
} action_config_t;

/* One action as the robot executes it. */
typedef struct action_cmd {
    body_twist_t twist;
    bhv_gripper_cmd_t gripper;
} action_cmd_t;

/* The primitive's state: the action its last step ran. */
typedef struct action_state {
    uint8_t action;
} action_state_t;

/* The bins above, from the robot's facts (robot_facts.h). */
action_config_t action_default_config(void);

/* Action `action`'s twist and gripper command under cfg. false (and *out
 * the stop action's) for an index ≥ ACTION_COUNT. */
bool action_decode(const action_config_t *cfg, uint8_t action, action_cmd_t *out);

/* Its name ("full_left"), or NULL for an index ≥ ACTION_COUNT. */
const char *action_name(uint8_t action);

/* The primitive for the registry (heuristic.h): runs ctx->action. */
extern const bhv_ops_t bhv_action_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_ACTION_H */
