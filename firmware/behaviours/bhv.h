/* The behaviour interface (DESIGN.md invariant 2): what every heuristic of
 * the repository gets each tick (bhv_ctx_t, read-only), what it may ask of
 * the robot (bhv_output_t: the wheel twist, the LED colour, the gripper,
 * the beacon and a control message — the robot writes all of them to the
 * HAL, in one place), and the ops table each heuristic exports. The
 * registry of heuristics is heuristic.h; this header knows none of them.
 * Behaviours never hold the HAL: randomness comes through ctx->rng, the
 * robot's id through ctx->robot_id. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_BHV_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_BHV_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/neighbours.h"
#include "perception/sense.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

/* A control message (Table 3.2, proto/radio/control_t.lcm) as the
 * heuristics see it; robot.c encodes and decodes the frames. */
typedef struct bhv_control_msg {
    uint16_t sender_id;      /* the sender's robot id */
    bool start;              /* true: move as an organism; false: stop */
    int8_t control_state;    /* the sender's FSM state (the behaviour's values) */
    int8_t direction;        /* BHV_DIRECTION_* */
    uint16_t recipient;      /* a robot id, or BHV_RECIPIENT_BROADCAST */
} bhv_control_msg_t;

#define BHV_DIRECTION_FORWARD 0      /* control_t.DIRECTION_FORWARD */
#define BHV_DIRECTION_BACKWARD 1     /* control_t.DIRECTION_BACKWARD */
#define BHV_RECIPIENT_BROADCAST 0xFFFFu
#define BHV_INBOX_MAX 8u

/* The control messages received since the last tick, oldest first; more
 * than BHV_INBOX_MAX in one tick are dropped and counted. */
typedef struct bhv_inbox {
    bhv_control_msg_t msg[BHV_INBOX_MAX];
    uint8_t count;
    uint32_t dropped;
} bhv_inbox_t;

/* What a behaviour asks of the gripper this tick. */
typedef enum bhv_gripper_cmd {
    BHV_GRIPPER_KEEP = 0,    /* leave it as it is */
    BHV_GRIPPER_CONNECT,     /* latch onto the robot aligned in front (hal.h) */
    BHV_GRIPPER_RELEASE,     /* let go (harmless when open) */
    BHV_GRIPPER_CMD_COUNT
} bhv_gripper_cmd_t;

/* What a heuristic asks of the robot this tick. The robot applies every
 * field after the step: the gripper, then the LED, then the radio, then the
 * wheels (through Alg. 5 and Alg. 4 when asked). */
typedef struct bhv_output {
    body_twist_t cmd;
    bool avoid_collisions;   /* run Alg. 4 over cmd */
    bool avoid_gaps;         /* run Alg. 5 over cmd */
    bool beacon;             /* broadcast our position (teammates need it) */
    int8_t beacon_state;     /* the beacon's behaviour-specific state */
    bool send_control;       /* broadcast `control` on the control channel now */
    bhv_control_msg_t control;
    bool led_set;            /* show `led` (otherwise the LED keeps its colour) */
    hal_led_t led;
    bhv_gripper_cmd_t gripper;
} bhv_output_t;

/* Show `colour` (the last call in a tick wins). */
static inline void bhv_out_led(bhv_output_t *out, hal_led_t colour)
{
    out->led_set = true;
    out->led = colour;
}

/* What every heuristic call gets: this tick's snapshot, the neighbours
 * heard recently, the drive limits and the robot's Eq. 3.3 gains (Table
 * 3.1) for go-to-point and on-the-spot turns, the control messages
 * received (the organism heuristics' move and stop signals), the random
 * source, the robot's id, the running heuristic's id (Table 7.1) and the
 * action a controller over actions last chose (action.h). */
typedef struct bhv_ctx {
    const sense_t *sense;
    const neighbours_t *neighbours;
    const diff_drive_config_t *drive;
    const target_reaching_config_t *reach;
    const bhv_inbox_t *inbox;            /* control messages for this tick */
    const fw_rng_t *rng;
    uint16_t robot_id;
    int8_t heuristic;                    /* the running heuristic's id */
    /* The action the controller drives (action.h's action_id_t, 0: stand
     * still); read only by the action primitive (BHV_FLAG_PRIMITIVE). */
    uint8_t action;
} bhv_ctx_t;

/* Flags of a heuristic (bhv_ops_t.flags). */
#define BHV_FLAG_STALL_WATCH 0x01u      /* the stall watch and edge escape apply (while roaming, if given) */
#define BHV_FLAG_TURNS_ON_SPOT 0x02u    /* its turns are on the spot: no Alg. 4 while v = 0 */
#define BHV_FLAG_BEACON 0x04u           /* broadcast our position every tick (teammates need it) */
#define BHV_FLAG_SELF_ASSEMBLING 0x08u  /* uses the gripper: a line heuristic (line.h) */
/* Acts together with the robots running the same heuristic (flocking's
 * flock, a line's members): the Q-learner's teams form over these (§5.2). */
#define BHV_FLAG_COOPERATIVE 0x10u
/* No heuristic: a primitive a controller drives through bhv_ctx_t (the
 * action primitive, action.h). No heuristic set, fixed:NAME or console
 * switch may name it (heuristic.h: bhv_heuristic). */
#define BHV_FLAG_PRIMITIVE 0x20u

/* One heuristic's operations. `st` is its own state, `cfg` its own
 * configuration (the types its header declares). Only `step` is required;
 * a NULL enter does nothing, a NULL exit releases the gripper if it is
 * connected, a NULL locked is never locked, a NULL roaming is always
 * roaming, a NULL blocked ignores a stall, a NULL organism or engaged is never one. */
typedef struct bhv_ops {
    uint32_t flags;
    void (*enter)(void *st, const void *cfg, const bhv_ctx_t *ctx);
    void (*step)(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);
    /* Leaving: release what it holds (out->gripper, out->led). */
    void (*exit)(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);
    /* Must not be switched away from now (an organism over a gap, §5.4.2). */
    bool (*locked)(const void *st);
    /* The stall watch applies now (a line heuristic: only while it roams
     * alone; docking or standing in a line it stands still for good reasons). */
    bool (*roaming)(const void *st);
    /* The stall watch found it wedged: choose anew. */
    void (*blocked)(void *st, const void *cfg, const bhv_ctx_t *ctx);
    /* Organism mode (Table 5.1's connection bit): physically part of a
     * line now, holding or held. NULL: never. */
    bool (*organism)(const void *st);
    /* Committed to a joint action a learner that chooses often should let
     * finish (a bridging line from assembly to its crossing, line.h's
     * line_engaged). NULL: never. Not a lock: controllers choose whether
     * to honour it (controller/q.h). */
    bool (*engaged)(const void *st);
} bhv_ops_t;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_BHV_H */
