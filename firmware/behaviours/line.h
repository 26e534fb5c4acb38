/* The line machinery of the self-assembling heuristics — H0/H8 Bridging
 * (bridging.h) and H1 Sweeping (sweeping.h) — rules 1–7 of §5.4.2, which
 * §4.3.1's sweeping shares ("the docking process is the same as the
 * sweeping heuristic", §4.3.2).
 *
 * Robots of one heuristic broadcast their position and FSM state (the
 * beacon's `state`) and group with those within group_radius_m. Without a
 * line, the robot nearest the head's end along the axis (least coordinate
 * for dir = −1, rule 1) is the head and turns on the spot to the line's
 * heading (rule 4); every other robot finds its rank by comparing
 * coordinates and docks at x_h + r_i · d_dock behind the line's end (rule
 * 5) with the docking primitive (docking.h), facing the head, its gripper
 * holding the robot ahead. Once docked it shows green (rule 6); it
 * connects only to green (rule 7). Robots arriving at a line dock behind
 * its end, wherever they came from.
 *
 * In this robot a gripper holds only a robot in front of it, so a line is
 * a train along its own axis and moves only along that axis; what a
 * connected line does is the heuristic's own. The heuristics call this
 * library, never the reverse; one tick of a line heuristic is
 *
 *   g = line_begin(...);                      the group as the beacons show it
 *   if (line_fsm_connected(st->fsm)) {
 *       if (line_connected_step(...)) ...     the rules of every line, then
 *                                             the heuristic's own motion
 *   } else if (line_free_step(...) == LINE_FREE_HEAD) {
 *       line_head_turn(...);                  rule 4 (a heuristic may act first)
 *   }
 *   line_end(...);                            the beacon's state
 *
 * The machinery ends every wait: a docking attempt
 * fails after 60 s or 20 s without getting nearer, a head nobody docks to
 * gives up after 90 s, a member standing 110 s gives up, and a head or
 * member that has stood on one spot 90 s across its state changes (not
 * counting docking, which has its own bounds) gives up; who gives up
 * roams for backoff_ms, ignored by the others. A robot whose partner ahead
 * leaves the heuristic, the line or the run lets go. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_LINE_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_LINE_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/bhv.h"
#include "behaviours/docking.h"
#include "behaviours/exploring.h"
#include "perception/neighbours.h"

typedef enum line_axis {
    LINE_ALONG_X = 0,  /* H0: the line lies along x */
    LINE_ALONG_Y,      /* H8, H1: the line lies along y */
    LINE_AXIS_COUNT
} line_axis_t;

/* The FSM of Fig. 5.7 (with H1's split); the values travel in
 * beacon.state (line_beacon_state) and control_t.control_state. */
typedef enum line_fsm {
    LINE_SEARCH = 0,   /* alone: straight runs, Alg. 4, Alg. 5 (conditions 1, 2) */
    LINE_HEAD,         /* head: turning to the axis (rule 4) */
    LINE_HEAD_READY,   /* head, oriented: docked, green */
    LINE_DOCKING,      /* conditions 3–5: to the connection point, align, dock */
    LINE_DOCKED,       /* condition 6: green, waiting for the move signal */
    LINE_MOVE_FWD,     /* condition 7: moving along the members' heading */
    LINE_MOVE_BACK,    /* ... or against it (H0, H8) */
    LINE_CROSS_FWD,    /* condition 8: a member over a gap, non-stop, locked (H0, H8) */
    LINE_CROSS_BACK,
    LINE_BACKOFF,      /* gave up waiting: roams, ignored by the others */
    LINE_SPLIT,        /* H1: the line comes apart (LED white), then re-forms */
    LINE_FSM_COUNT
} line_fsm_t;

typedef struct line_config {
    float group_radius_m;        /* "nearby" robots of the heuristic */
    uint8_t expected_group;      /* 0: dynamic (§5.4); n: swarm-level (§4.3), the known group size */
    uint32_t head_timeout_ms;    /* a head nobody docks to gives up */
    uint32_t backoff_ms;         /* after giving up: roam this long */
    uint32_t stand_timeout_ms;   /* standing in a line longer than this: give up */
    uint32_t stand_spot_ms;      /* a head or docked member on one spot this long since it stopped
                                  * moving, roaming or docking, whatever the states since: give up */
    float stand_moved_m;         /* ... on one spot: not this far from where it stopped */
    float free_approach_m;       /* docking: no Alg. 4 this near the approach point */
    float near_v_mps;            /* ... there, at most this fast */
    float near_clear_m;          /* ... and stopped by anything this near ahead */
    float lookahead_m;           /* moving: steer for a point this far down the track */
    docking_config_t docking;    /* the docking primitive's */
    exploring_config_t roam;     /* search and back-off: Alg. 6's straight runs */
} line_config_t;

typedef struct line_state {
    line_axis_t axis;
    int8_t heuristic;            /* the heuristic whose robots we group with (Table 7.1) */
    float dir;                   /* −1: the head at the least coordinate, members facing −axis
                                  * (bridging); +1: mirrored (a sweeping line's other way) */
    line_fsm_t fsm;
    uint32_t since_ms;           /* when fsm was entered */
    uint32_t last_gap_ms;        /* last gap seen (own sensor or a member's state) */
    uint32_t last_reverse_ms;
    uint32_t last_step_ms;
    uint32_t head_ms;            /* time as a head nobody has docked to yet */
    hal_position_t stand_at;     /* where the robot stopped moving (line_begin) */
    uint32_t stand_since_ms;     /* ... and when */
    float lateral_m;             /* moving: the track's coordinate across the axis */
    uint8_t rank;                /* docking: places behind the line's end (rule 5) */
    uint16_t partner_id;         /* docking: the line's end we dock to (0: a robot not there yet) */
    bool holding;                /* our gripper holds the robot ahead (we docked) */
    docking_t dock;
    exploring_state_t roam;      /* SEARCH and BACKOFF run Alg. 6's straight runs */
    /* How far each gap sensor (front, back) has travelled over the gap it
     * sees now [m], 0 on ground (line_gap_depth_m). */
    float gap_depth_m[HAL_GAP_COUNT];
    float gap_base_m[HAL_GAP_COUNT];        /* its depth when first seen */
    hal_position_t gap_onset[HAL_GAP_COUNT]; /* where we were then (GPS) */
    bool gap_prev[HAL_GAP_COUNT];   /* last tick's readings */
    bool gap_tracked;               /* last tick in a line: last_v_mps is how it moved */
    float last_v_mps;               /* the speed commanded last tick */
    /* Counters, for tests and telemetry. */
    uint32_t moves_sent;
    uint32_t reversals;
    uint32_t crossings;
    uint32_t gave_up;
    uint32_t gaps_refused;       /* H0/H8: a gap too wide for the line turned it back */
} line_state_t;

/* What a member sees of its group in one tick (from beacons). */
typedef struct line_view {
    uint8_t connected;           /* connected members heard (self excluded) */
    uint8_t undocked;            /* undocked robots of the heuristic heard (self excluded) */
    bool crossing;               /* a connected member reports crossing */
    bool gap_seen;               /* a connected member's gap sensor sees a gap now (beacon bit 7) */
    int8_t moving_fsm;           /* a connected member's moving state, or -1 */
    const neighbour_t *end;      /* connected member farthest from the head */
    const neighbour_t *head;     /* without a line: the undocked robot nearest the head's end */
    bool self_is_head;
    uint8_t rank;                /* our place behind the end (rule 5), 1 = next to it */
    bool behind_me;              /* a connected member one spacing behind us */
    uint8_t ahead;               /* our own line's members ahead of us (towards the head) ... */
    uint8_t behind;              /* ... and behind: connected members on our track, each one
                                  * spacing (d_dock ± half) from the next, outwards from us */
    float dir;                   /* a connected member's travel sign (sweeping), 0 none heard */
} line_view_t;

/* The beacon's state byte: the FSM state in the low six bits, a sweeping
 * line's way (dir > 0) in bit 6, and bit 7 while the sender's own gap
 * sensor sees a gap (never its crossing state: members quoting each
 * other's CROSS kept a line locked for good). */
#define LINE_BEACON_FSM_MASK 0x3Fu
#define LINE_BEACON_DIR_BIT 0x40u
#define LINE_BEACON_GAP_BIT 0x80u

/* Encode (beacon.state is an int8_t on the radio: the byte's two's
 * complement reading, converted without implementation-defined casts). */
int8_t line_beacon_state(line_fsm_t fsm, bool dir_positive, bool gap_now);
static inline uint8_t line_beacon_byte(int8_t state) { return (uint8_t)state; /* modular: defined */ }
static inline int8_t line_beacon_fsm(int8_t state) { return (int8_t)(line_beacon_byte(state) & LINE_BEACON_FSM_MASK); }
static inline bool line_beacon_dir_positive(int8_t state) { return (line_beacon_byte(state) & LINE_BEACON_DIR_BIT) != 0u; }
static inline bool line_beacon_gap(int8_t state) { return (line_beacon_byte(state) & LINE_BEACON_GAP_BIT) != 0u; }

line_config_t line_default_config(void);

/* Start the machinery for the running heuristic (ctx->heuristic) with lines
 * along `axis`, the head's end at dir. */
void line_enter(line_state_t *st, line_axis_t axis, float dir, const bhv_ctx_t *ctx);

/* A tick begins: the beacon goes out (§5.4.2: heuristic and location,
 * continuously), the group is read from the beacons, a head's waiting time
 * is counted. */
line_view_t line_begin(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* What line_free_step leaves to its caller. */
typedef enum line_free_result {
    LINE_FREE_DONE = 0,    /* the tick is decided (search, back-off, giving up) */
    LINE_FREE_HEAD,        /* we are the head, turning to the line's heading: call line_head_turn */
    LINE_FREE_DOCKING,     /* we dock (or just docked, or gave up docking) behind the line */
    LINE_FREE_RESULT_COUNT
} line_free_result_t;

/* One tick of an unconnected robot (search, head, docking, back-off). */
line_free_result_t line_free_step(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                                  const line_view_t *g, bhv_output_t *out);

/* Rule 4: the head turns on the spot to the line's heading; once there it
 * is ready, green. */
void line_head_turn(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* One tick of a connected robot: what every line does (let go of a partner
 * that left, end waits that last too long). True if the robot is still in
 * the line and its heuristic's own motion follows; out->cmd is zero and
 * Alg. 4 and 5 are off until it sets them. */
bool line_connected_step(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                         const line_view_t *g, bhv_output_t *out);

/* A tick ends: the beacon's state; the speed commanded (out->cmd) is kept
 * for the gap sensors' travel (line_gap_depth_m). */
void line_end(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out);

/* How far the gap sensor leading the way (the back one when `backward`)
 * has gone over the gap it sees now [m], 0 if it sees ground: a lower
 * bound on that gap's width. In a line, the larger of the travel commanded
 * towards that side since the sensor first saw the gap (a line slower than
 * commanded overstates it, the safe way) and the GPS displacement along
 * the heading since then (what it moved, pushed by the others or not); a
 * sensor that already saw a gap when the robot joined a line starts at
 * HAL_GAP_SENSOR_OFFSET_M, the most it can be with the robot's centre on a
 * surface. */
float line_gap_depth_m(const line_state_t *st, bool backward);

/* Let go and turn the LED off (every line heuristic's exit). */
void line_exit(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out);

/* Condition 8: a member of the organism is over a gap (H0, H8). */
bool line_locked(const line_state_t *st);

/* Committed to a crossing (H0, H8; what a controller choosing every
 * second should let finish, controller/q.h): out of the search, from the
 * first approach or dock until the line has made its first crossing since
 * the heuristic was entered, or gives up (back-off); and while locked. */
bool line_engaged(const line_state_t *st);

/* Organism mode (Table 5.1's connection bit): docked to the robot ahead,
 * or in a line that moves (its head included, which holds nobody). */
bool line_organism(const line_state_t *st);

/* Alone on Alg. 6's straight runs (search or back-off): the stall watch
 * and edge escape apply. */
bool line_roaming(const line_state_t *st);

/* The stall watch found the roaming robot wedged (stall_watch.h). */
void line_blocked(line_state_t *st, const bhv_ctx_t *ctx);

/* Change state (records when, and a moving line's track). */
void line_set_fsm(line_state_t *st, line_fsm_t fsm, const sense_t *s);

/* Change between the moving states (MOVE / CROSS, forward / back) of an
 * organism already on the move: the same move goes on, so the time it
 * started and its track are kept (line_set_fsm would restart both). */
void line_set_motion(line_state_t *st, line_fsm_t moving);

/* A groupmate heard with this id (our heuristic, near, not backing off),
 * or NULL. */
const neighbour_t *line_mate(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                             uint16_t id);

/* A moving member's twist: v along (or against) its heading, steering for
 * the line's track. */
body_twist_t line_track_twist(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                              bool backward, float v_mps);

/* The heading of this line's members [rad] (dir taken into account). */
float line_heading_rad(const line_state_t *st);

/* The heading of a bridging line's members [rad]: facing the head, −axis. */
float line_axis_heading_rad(line_axis_t axis);

/* The group is complete: nobody undocked is near, or (swarm-level, §4.3.2)
 * the known group size is reached. */
bool line_group_complete(const line_config_t *cfg, const line_view_t *g);

/* The robot is part of a line (head ready, docked, moving or crossing). */
bool line_fsm_connected(int8_t fsm);

static inline bool line_fsm_moving(int8_t fsm)
{
    return fsm == LINE_MOVE_FWD || fsm == LINE_MOVE_BACK || fsm == LINE_CROSS_FWD || fsm == LINE_CROSS_BACK;
}

static inline bool line_fsm_crossing(int8_t fsm) { return fsm == LINE_CROSS_FWD || fsm == LINE_CROSS_BACK; }

static inline bool line_fsm_backward(int8_t fsm) { return fsm == LINE_MOVE_BACK || fsm == LINE_CROSS_BACK; }

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_LINE_H */
