/* The heuristic interface: every behaviour of the repository is a step
 * function over its own state and the sensor snapshot (DESIGN.md invariant
 * 2), with enter and exit hooks. Numbering follows Table 7.1 (the
 * 9-heuristic repository); the hyper-heuristic layer sees only indices. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H

#include <stdbool.h>

#include "behaviours/bridging.h"
#include "behaviours/line.h"
#include "behaviours/circling.h"
#include "behaviours/docking.h"
#include "behaviours/exploring.h"
#include "behaviours/flocking.h"
#include "behaviours/neighbourhood.h"
#include "behaviours/raster_scan.h"
#include "behaviours/sweeping.h"
#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/neighbours.h"
#include "perception/sense.h"
#include "swarmhh/hal/hal.h"

/* Table 7.1 numbering. */
typedef enum bhv_id {
    BHV_BRIDGING_H = 0,   /* H0 */
    BHV_SWEEPING,         /* H1 */
    BHV_EXPLORING,        /* H2 */
    BHV_FLOCKING,         /* H3 */
    BHV_CIRCLING,         /* H4 */
    BHV_RASTER_H,         /* H5 */
    BHV_RASTER_V,         /* H6 */
    BHV_NEIGHBOURHOOD,    /* H7 */
    BHV_BRIDGING_V,       /* H8 */
    BHV_COUNT
} bhv_id_t;

/* The stall watch: a robot whose heuristic keeps it within min_progress of
 * one spot for window_ms is wedged (in a corner, between a pillar and a
 * wall, in a knot of robots) where neither its turns nor Alg. 4 get it
 * out; it backs off and its heuristic is told to choose anew. Near a gap
 * (a gap sensor saw one in the window) or with something straight behind
 * it does not back off: the back gap sensor looks straight behind only,
 * and reversing at a slant carried robots to the edge in simulation; the
 * heuristic just chooses anew.
 * Watches H2–H7. */
typedef struct bhv_progress_config {
    uint32_t window_ms;          /* no progress for this long is a stall */
    float min_progress_m;        /* progress: this far from where the window began */
    uint32_t backoff_ms;         /* reversing this long ... */
    float backoff_v_mps;         /* ... at this speed (Alg. 5 looks behind) ... */
    float backoff_clear_m;       /* ... unless or until something is this near straight behind */
} bhv_progress_config_t;

typedef struct bhv_progress {
    hal_position_t anchor;       /* where the window began */
    uint32_t anchor_ms;
    bool backing;
    uint32_t backing_start_ms;
    bool gap_seen;               /* a gap sensor saw a gap in this window */
    uint32_t stalls;             /* stalls since enter (for tests) */
} bhv_progress_t;

/* Configuration of every heuristic, each from its default-config function. */
typedef struct bhv_config {
    exploring_config_t exploring;
    flocking_config_t flocking;
    circling_config_t circling;
    raster_scan_config_t raster_scan;     /* H5 and H6 */
    neighbourhood_config_t neighbourhood;
    docking_config_t docking;             /* shared by H0, H1, H8 */
    line_config_t line;                   /* H0, H1, H8: assembling a line */
    bridging_config_t bridging;           /* H0 and H8: the organism's motion */
    sweeping_config_t sweeping;           /* H1 */
    bhv_progress_config_t progress;
    /* H2–H7: with the back gap sensor over a gap (and the front one
     * not) and nothing ahead nearer than edge_escape_clear_m, the robot is
     * not let stand or turn on the spot but drives forward at least
     * edge_escape_v_mps, off the edge. Robots in the gaps layout's 1.06 m
     * strips jostle, and one spinning at an edge was pushed in. With
     * something ahead the escape would only push into it (seen: a robot
     * between a pillar and an edge, see-sawing for minutes). */
    float edge_escape_v_mps;
    float edge_escape_clear_m;
} bhv_config_t;

/* The running heuristic's own state; one at a time. */
typedef struct bhv_state {
    bhv_id_t id;
    union {
        exploring_state_t exploring;
        flocking_state_t flocking;
        circling_state_t circling;
        raster_scan_state_t raster_scan; /* H5 and H6 */
        neighbourhood_state_t neighbourhood;
        line_state_t line;           /* H0, H1, H8 (line.h) */
    } u;
    bhv_progress_t progress;             /* the stall watch */
} bhv_state_t;

/* A control message (Table 3.2, proto/radio/control_t.lcm) as the
 * heuristics see it; robot.c encodes and decodes the frames. */
typedef struct bhv_control_msg {
    uint16_t sender_id;      /* hal_robot_id of the sender */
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

/* What a heuristic asks of the robot this tick. */
typedef struct bhv_output {
    body_twist_t cmd;
    bool avoid_collisions;   /* run Alg. 4 over cmd */
    bool avoid_gaps;         /* run Alg. 5 over cmd */
    bool beacon;             /* broadcast our position (teammates need it) */
    int8_t beacon_state;     /* the beacon's behaviour-specific state */
    bool send_control;       /* broadcast `control` on the control channel now */
    bhv_control_msg_t control;
} bhv_output_t;

/* What every heuristic call gets: the HAL (for randomness and the gripper),
 * this tick's snapshot, the neighbours heard recently, the drive limits,
 * the heuristics' configuration, the robot's Eq. 3.3 gains (Table 3.1)
 * for their go-to-point and on-the-spot turns, and the control messages
 * received (the organism heuristics' move and stop signals). */
typedef struct bhv_ctx {
    const hal_t *hal;
    const sense_t *sense;
    const neighbours_t *neighbours;
    const diff_drive_config_t *drive;
    const bhv_config_t *cfg;
    const target_reaching_config_t *reach;
    const bhv_inbox_t *inbox;            /* control messages for this tick */
} bhv_ctx_t;

bhv_config_t bhv_default_config(void);

/* The heuristic's name ("exploring"), or NULL for an id out of range. */
const char *bhv_name(bhv_id_t id);

/* The id named `name`, or BHV_COUNT if none is. */
bhv_id_t bhv_from_name(const char *name);

/* Whether this firmware has the heuristic yet (the repository grows one
 * file per heuristic under behaviours/). */
bool bhv_implemented(bhv_id_t id);

/* Start heuristic `id`; returns false (state untouched) if it is not
 * implemented. */
bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_ctx_t *ctx);

/* One tick of the running heuristic. */
void bhv_step(bhv_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out);

/* Leave the running heuristic, releasing what it holds (e.g. the gripper). */
void bhv_exit(bhv_state_t *st, const bhv_ctx_t *ctx);

/* True while the heuristic must not be switched away from (an organism
 * over a gap, §5.4.2). */
bool bhv_locked(const bhv_state_t *st);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_HEURISTIC_H */
