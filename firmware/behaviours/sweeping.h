/* H1 Sweeping (§4.3.1, Fig. 4.3, 4.4) in the dynamic form of §5.4.1.
 *
 * Sweeping robots assemble into a vertical line (§5.4.1) with the line
 * machinery bridging uses (line.h: head by coordinate, docking behind
 * the line's end, LED green once docked, connect only to green); the line
 * then moves as one along its axis and back, and comes apart at obstacles
 * and gaps to re-form the other way one lane over.
 *
 * Motion is coordinated through LED colours only, no radio (§5.4.1): the
 * head leads. It holds no one and sees ahead; each member's gripper camera
 * sees the LED of the robot it holds, the one ahead of it, and copies it:
 *   green  standing, open for connection;
 *   blue   moving, along the members' heading;
 *   white  coming apart: let go, stand, then re-form.
 * The head starts the line (blue) once no sweeping robot nearby is left
 * undocked (or, swarm-level §4.3.1, the known group size is connected) and
 * nothing blocks it ahead (Fig. 4.3 transition 4); with an obstacle or gap
 * ahead (transitions 6, 7) it shows white and lets the line come apart
 * (transition 8). Each robot then turns its way round (transition 5:
 * "moves backwards"), and the new head, the old last member, moves one
 * lane sideways to the dirtier side before the others dock to it again
 * (Fig. 4.4(e)–(g)): a back-and-forth sweep.
 *
 * Beacons still tell robots where the others are and whether they are
 * docked (rules 1–5 need positions), as in bridging; the thesis's robots
 * "observe nearby robot positions" (§4.3.2). */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_SWEEPING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_SWEEPING_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/bhv.h"
#include "behaviours/line.h"

typedef struct sweeping_config {
    line_config_t line;          /* assembling the line (line.h) */
    float v_mps;                 /* the line's speed */
    float clear_m;               /* an obstacle this near ahead of the head: come apart */
    uint32_t split_ms;           /* white shown this long before re-forming */
    float lane_m;                /* the new head moves this far sideways */
    uint32_t shift_timeout_ms;   /* ... or for at most this long */
    float max_turn_rad;          /* a moving line this far off its heading comes apart */
} sweeping_config_t;

/* The line machinery's state and what only a sweeping line needs. */
typedef struct sweeping_state {
    line_state_t line;
    bool shift_pending;          /* as the next head, move over a lane first */
    float shift_x_m, shift_y_m;  /* ... to here */
    uint32_t splits;             /* times the line came apart here */
} sweeping_state_t;

sweeping_config_t sweeping_default_config(void);

/* §5.4.1: a vertical line; first way down (−y), head at the least y. */
void sweeping_enter(sweeping_state_t *st, const bhv_ctx_t *ctx);

/* One tick: the line machinery, a connected member's LED-led motion, the
 * line's coming apart (LINE_SPLIT) and the new head's lane change. */
void sweeping_step(sweeping_state_t *st, const sweeping_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* H1 for the registry (heuristic.h). */
extern const bhv_ops_t bhv_sweeping_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_SWEEPING_H */
