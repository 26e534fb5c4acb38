/* The stall watch and edge escape around the roaming heuristics (those
 * with BHV_FLAG_STALL_WATCH, heuristic.h applies them).
 *
 * Stall watch: a robot whose heuristic keeps it within min_progress of one
 * spot for window_ms is wedged (in a corner, between a pillar and a wall,
 * in a knot of robots) where neither its turns nor Alg. 4 get it out; it
 * backs off and its heuristic is told to choose anew. Near a gap (a gap
 * sensor saw one in the window) or with something straight behind it does
 * not back off: the back gap sensor looks straight behind only, and
 * reversing at a slant carried robots to the edge in simulation; the
 * heuristic just chooses anew.
 *
 * Edge escape: with the back gap sensor over a gap (and the front one not)
 * and nothing ahead nearer than edge_escape_clear_m, the robot is not let
 * stand or turn on the spot but drives forward at least edge_escape_v_mps,
 * off the edge. Robots in the gaps layout's 1.06 m strips jostle, and one
 * spinning at an edge was pushed in. With something ahead the escape would
 * only push into it (seen: a robot between a pillar and an edge,
 * see-sawing for minutes). */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_STALL_WATCH_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_STALL_WATCH_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "perception/sense.h"

typedef struct stall_watch_config {
    uint32_t window_ms;          /* no progress for this long is a stall */
    float min_progress_m;        /* progress: this far from where the window began */
    uint32_t backoff_ms;         /* reversing this long ... */
    float backoff_v_mps;         /* ... at this speed (Alg. 5 looks behind) ... */
    float backoff_clear_m;       /* ... unless or until something is this near straight behind */
    float edge_escape_v_mps;     /* the edge escape's least forward speed */
    float edge_escape_clear_m;   /* ... with nothing ahead nearer than this */
} stall_watch_config_t;

typedef struct stall_watch {
    hal_position_t anchor;       /* where the window began */
    uint32_t anchor_ms;
    bool backing;
    uint32_t backing_start_ms;
    bool gap_seen;               /* a gap sensor saw a gap in this window */
    uint32_t stalls;             /* stalls since the heuristic was entered (for tests) */
} stall_watch_t;

stall_watch_config_t stall_watch_default_config(void);

/* A new window starts here and now (stall count kept). */
void stall_watch_restart(stall_watch_t *w, const sense_t *s);

/* Entering a heuristic: a new window, no stalls yet. */
void stall_watch_reset(stall_watch_t *w, const sense_t *s);

/* One tick. True while the watch owns the motors (*cmd set: backing off).
 * *blocked is set true when the heuristic must choose anew this tick. */
bool stall_watch_step(stall_watch_t *w, const stall_watch_config_t *cfg, const sense_t *s, body_twist_t *cmd,
                      bool *blocked);

/* The edge escape over the heuristic's command. */
void stall_watch_edge_escape(const stall_watch_config_t *cfg, const sense_t *s, body_twist_t *cmd);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_STALL_WATCH_H */
