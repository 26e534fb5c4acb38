/* H0 Bridging (horizontal) and H8 Bridging (vertical), §4.3.2 and the
 * dynamic-group form of §5.4.2 (Fig. 5.7).
 *
 * Bridging robots assemble with the line machinery (line.h, rules 1–7)
 * into a line along the heuristic's axis — x for horizontal bridging (H0),
 * y for vertical bridging (H8). The last to dock, finding every nearby
 * bridging robot connected (condition 7), sends the move signal (control_t, rule 8) with the
 * direction of rule 9, and the organism drives along its axis. While any
 * member is over a gap it moves non-stop and is locked (condition 8,
 * bhv_locked); an end member that meets an obstacle reverses the organism
 * (conditions 10, 11).
 *
 * The swarm-level form of §4.3.2 / Fig. 4.5 (the whole known group docks;
 * the last to dock, counting the group size, sends the move signal) is this
 * with line_config_t's `expected_group` set: the move waits until that many robots are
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

#include "behaviours/line.h"

struct bhv_ctx;
struct bhv_output;

typedef struct bridging_config {
    float move_v_mps;            /* the organism's fixed speed */
    float reverse_clear_m;       /* an obstacle nearer ahead of the leading end (cond. 10, 11) */
    float start_clear_m;         /* the tail sets off backwards only with nothing this near behind */
    uint32_t reverse_hold_ms;    /* no second reversal sooner */
    float dirt_behind;           /* rule 9: dirt behind above this → move backwards */
    uint32_t adopt_after_ms;     /* standing this long, follow members whose beacons say they move */
    uint32_t cross_hold_ms;      /* crossing lasts this long after the last gap seen */
} bridging_config_t;

bridging_config_t bridging_default_config(void);

/* Start H0 (LINE_ALONG_X) or H8 (LINE_ALONG_Y). */
void bridging_enter(line_state_t *st, line_axis_t axis, const struct bhv_ctx *ctx);

/* Called by the line machinery: the control messages of this tick (rule
 * 10, the organism's stop) ... */
void bridging_receive(line_state_t *st, const struct bhv_ctx *ctx);

/* ... and a connected member's tick. */
void bridging_line_step(line_state_t *st, const struct bhv_ctx *ctx, const line_view_t *g,
                        struct bhv_output *out);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_BRIDGING_H */
