/* H0 Bridging (horizontal) and H8 Bridging (vertical), §4.3.2 and the
 * dynamic-group form of §5.4.2 (Fig. 5.7).
 *
 * Bridging robots broadcast their heuristic, position and FSM state (the
 * beacon's `state`), find the bridging robots near them, and assemble into
 * a line along the heuristic's axis — x for horizontal bridging (H0), y for
 * vertical bridging (H8) — by comparing coordinates (rules 1–5): the robot
 * with the least coordinate is the head and turns on the spot to face down
 * the axis (rule 4); every other robot docks behind the line's end with the
 * docking primitive (docking.h), facing the head, its gripper holding the
 * robot ahead. Once docked, LED green (rule 6); it connects only to green
 * (rule 7). The last to dock, finding every nearby bridging robot connected
 * (condition 7), sends the move signal (control_t, rule 8) with the
 * direction of rule 9, and the organism drives along its axis. While any
 * member is over a gap it moves non-stop and is locked (condition 8,
 * bhv_locked); an end member that meets an obstacle reverses the organism
 * (conditions 10, 11).
 *
 * The swarm-level form of §4.3.2 / Fig. 4.5 (the whole known group docks;
 * the last to dock, counting the group size, sends the move signal) is this
 * with `expected_group` set: the move waits until that many robots are
 * connected, or until every nearby bridging robot is (a member that fell or
 * left never docks).
 *
 * Line geometry: in this robot a gripper holds only a robot in front of it,
 * so a connected line is a train along its own axis, and an organism moves
 * only along that axis. H0's horizontal line crosses gaps that run along y
 * (the presets' vertical strips); H8's vertical line crosses gaps along x. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_BRIDGING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_BRIDGING_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/docking.h"
#include "behaviours/exploring.h"
#include "robot/neighbours.h"

struct bhv_ctx;
struct bhv_output;

typedef enum bridging_axis {
    BRIDGING_HORIZONTAL = 0,   /* H0: the line lies along x */
    BRIDGING_VERTICAL,         /* H8: the line lies along y */
    BRIDGING_AXIS_COUNT
} bridging_axis_t;

/* The FSM of Fig. 5.7; the values travel in beacon.state and
 * control_t.control_state. */
typedef enum bridging_fsm {
    BRIDGING_SEARCH = 0,   /* alone: straight runs, Alg. 4, Alg. 5 (conditions 1, 2) */
    BRIDGING_HEAD,         /* head: turning to the axis (rule 4) */
    BRIDGING_HEAD_READY,   /* head, oriented: docked, green */
    BRIDGING_DOCKING,      /* conditions 3–5: to the connection point, align, dock */
    BRIDGING_DOCKED,       /* condition 6: green, waiting for the move signal */
    BRIDGING_MOVE_FWD,     /* condition 7: moving along the members' heading */
    BRIDGING_MOVE_BACK,    /* ... or against it */
    BRIDGING_CROSS_FWD,    /* condition 8: a member over a gap, non-stop, locked */
    BRIDGING_CROSS_BACK,
    BRIDGING_BACKOFF,      /* gave up waiting: roams, ignored by the others */
    BRIDGING_SPLIT,        /* H1 only: the line comes apart (LED white), then re-forms */
    BRIDGING_FSM_COUNT
} bridging_fsm_t;

typedef struct bridging_config {
    float group_radius_m;        /* "nearby bridging robots" */
    uint8_t expected_group;      /* 0: dynamic (§5.4.2); n: swarm-level (§4.3.2) */
    float move_v_mps;            /* the organism's fixed speed */
    float reverse_clear_m;       /* an obstacle nearer ahead of the leading end (cond. 10, 11) */
    uint32_t reverse_hold_ms;    /* no second reversal sooner */
    float dirt_behind;           /* rule 9: dirt behind above this → move backwards */
    uint32_t head_timeout_ms;    /* a head nobody docks to gives up */
    uint32_t backoff_ms;         /* after giving up: roam this long */
    uint32_t stand_timeout_ms;   /* standing in a line longer than this: give up */
    uint32_t adopt_after_ms;     /* standing this long, follow members whose beacons say they move */
    uint32_t cross_hold_ms;      /* crossing lasts this long after the last gap seen */
    float free_approach_m;       /* docking: no Alg. 4 this near the approach point */
    float near_v_mps;            /* docking near the approach point: speed cap */
    float near_clear_m;          /* ... and stop for anything this near ahead */
    float roam_v_mps;            /* search and back-off: Alg. 6 at this speed */
    float lookahead_m;           /* moving: steer for a point this far down the track */
} bridging_config_t;

typedef struct bridging_state {
    bridging_axis_t axis;
    int8_t heuristic;            /* the heuristic whose robots we group with (Table 7.1) */
    float dir;                   /* −1: the head at the least coordinate, members facing −axis
                                  * (bridging); +1: mirrored (a sweeping line's other way) */
    bool sweep;                  /* H1: the line moves by LED colours (sweeping.c) */
    bool shift_pending;          /* H1: as the next head, move over a lane first */
    float shift_x_m, shift_y_m;  /* ... to here */
    uint32_t splits;             /* H1: times the line came apart here */
    bridging_fsm_t fsm;
    uint32_t since_ms;           /* when fsm was entered */
    uint32_t last_gap_ms;        /* last gap seen (own sensor or a member's state) */
    uint32_t last_reverse_ms;
    uint32_t last_step_ms;
    uint32_t head_ms;            /* time as a head nobody has docked to yet */
    float lateral_m;             /* moving: the track's coordinate across the axis */
    uint8_t rank;                /* docking: places behind the line's end (rule 5) */
    uint16_t partner_id;         /* docking: the line's end we dock to (0: a robot not there yet) */
    bool holding;                /* our gripper holds the robot ahead (we docked) */
    docking_t dock;
    exploring_state_t roam;      /* SEARCH and BACKOFF run Alg. 6's straight runs */
    /* Counters, for tests and telemetry. */
    uint32_t moves_sent;
    uint32_t reversals;
    uint32_t crossings;
    uint32_t gave_up;
} bridging_state_t;

/* What a member sees of its group in one tick (from beacons). */
typedef struct bridging_view {
    uint8_t connected;           /* connected members heard (self excluded) */
    uint8_t undocked;            /* undocked robots of the heuristic heard (self excluded) */
    bool crossing;               /* a connected member reports crossing */
    int8_t moving_fsm;           /* a connected member's moving state, or -1 */
    const neighbour_t *end;      /* connected member farthest from the head */
    const neighbour_t *head;     /* without a line: the undocked robot nearest the head's end */
    bool self_is_head;
    uint8_t rank;                /* our place behind the end (rule 5), 1 = next to it */
    bool behind_me;              /* a connected member one spacing behind us */
    float dir;                   /* a connected member's travel sign (sweeping), 0 none heard */
} bridging_view_t;

bridging_config_t bridging_default_config(void);

void bridging_enter(bridging_state_t *st, bridging_axis_t axis, const struct bhv_ctx *ctx);

/* The line machinery for any heuristic that assembles one (H0, H1, H8). */
void bridging_enter_line(bridging_state_t *st, bridging_axis_t axis, int8_t heuristic, float dir,
                         bool sweep, const struct bhv_ctx *ctx);

/* Change state (records when, and a moving line's track). */
void bridging_set_fsm(bridging_state_t *st, bridging_fsm_t fsm, const sense_t *s);

/* A moving member's twist: v along (or against) its heading, steering for
 * the line's track. */
body_twist_t bridging_track_twist(const bridging_state_t *st, const struct bhv_ctx *ctx, bool backward,
                                  float v_mps);

/* The heading of this line's members [rad] (dir taken into account). */
float bridging_heading_rad(const bridging_state_t *st);

/* One tick: the command, avoidance flags, beacon state and any control
 * message to send go to *out. */
void bridging_step(bridging_state_t *st, const struct bhv_ctx *ctx, struct bhv_output *out);

void bridging_exit(bridging_state_t *st, const struct bhv_ctx *ctx);

/* Condition 8: a member of the organism is over a gap. */
bool bridging_locked(const bridging_state_t *st);

/* Alone on Alg. 6's straight runs (search or back-off): the dispatch's
 * edge escape applies. */
bool bridging_roaming(const bridging_state_t *st);

/* The dispatch's stall watch found the roaming robot wedged (heuristic.h). */
void bridging_blocked(bridging_state_t *st, const struct bhv_ctx *ctx);

/* The robot is part of a line (head ready, docked, moving or crossing). */
bool bridging_fsm_connected(int8_t fsm);

/* The heading of a line member [rad]: facing the head, down the axis. */
float bridging_line_heading_rad(bridging_axis_t axis);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_BRIDGING_H */
