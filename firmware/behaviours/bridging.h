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

#include "behaviours/bhv.h"
#include "behaviours/line.h"

typedef struct bridging_config {
    line_config_t line;          /* assembling the line (line.h) */
    float move_v_mps;            /* the organism's fixed speed */
    float reverse_clear_m;       /* an obstacle nearer ahead of the leading end (cond. 10, 11) */
    float start_clear_m;         /* the tail sets off backwards only with nothing this near behind */
    uint32_t reverse_hold_ms;    /* no second reversal sooner */
    float dirt_behind;           /* rule 9: dirt behind above this → move backwards */
    uint32_t adopt_after_ms;     /* standing this long, follow members whose beacons say they move */
    uint32_t cross_hold_ms;      /* crossing lasts this long after the last gap seen */
} bridging_config_t;

/* H0 and H8 run the line machinery's state. */
typedef line_state_t bridging_state_t;

bridging_config_t bridging_default_config(void);

/* Start bridging with lines along `axis` (H0: x, H8: y), the head at the
 * least coordinate. */
void bridging_enter(bridging_state_t *st, line_axis_t axis, const bhv_ctx_t *ctx);

/* One tick: the organism's move and stop signals received, the line
 * machinery, and a connected member's motion (conditions 7–11). */
void bridging_step(bridging_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out);

/* H0 (lines along x) and H8 (along y) for the registry (heuristic.h). */
extern const bhv_ops_t bhv_bridging_h_ops;
extern const bhv_ops_t bhv_bridging_v_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_BRIDGING_H */
