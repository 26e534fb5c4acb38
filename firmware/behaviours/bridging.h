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
 * (the presets' vertical strips); H8's vertical line crosses gaps along x.
 *
 * Gaps a line can span (not in the thesis, whose gaps are all 0.67 m,
 * §3.3; issue 11 item 8). A member whose centre is over a gap is held by
 * the organism as long as one member's centre is on a surface (the
 * simulator's fall rule, sim_host/sim/world.cpp). A train of n members
 * d_dock = 0.745 m apart covers (n − 1) · d_dock between its end centres,
 * so it crosses a gap of width w with a member always on a surface if and
 * only if w < (n − 1) · d_dock; a lone robot (n = 1) never, a pair only
 * gaps under 0.745 m (the presets' 0.67 m, §3.3's "two or more robots").
 * The rule, kept by the leading end (the head going forward, the tail going
 * backward): its leading gap sensor measures how far it has gone over the
 * gap it sees (line_gap_depth_m: the line's commanded speed × time since
 * that sensor first saw the gap or, if more, its GPS displacement along
 * the heading since then), a lower bound on the gap's width; once that
 * exceeds the span
 *
 *     S(n) = (n − 1) · d_dock − span_margin_m     (0 for n = 1)
 *          = 0.74, 1.485, 2.23, 2.975 m for n = 2, 3, 4, 5,
 *
 * with n = 1 + the members it hears ahead of and behind it on its own
 * track (line_view_t ahead, behind), it sends the reversal at once (as
 * conditions 10, 11, without the reversal hold) and the organism backs the
 * way it came. Re-checked every tick, so a crossing also turns back when
 * the line loses a member on the way. The measure does not understate the
 * depth (the commanded travel while the drive is no faster than commanded,
 * the GPS's when the line's ends disagree), so a line crosses only gaps
 * narrower than S(n), no wider than its members' spread, and at a refusal
 * the last member's centre is still HAL_GAP_SENSOR_OFFSET_M +
 * span_margin_m = 0.255 m short of the gap (1 s at 0.25 m/s for the signal
 * to take effect): no member is ever left unsupported, whatever the gap's
 * width. Gaps up to S(n) are crossed (a full line of five: 2.975 m),
 * wider ones are probed and refused; a pair on 0.8–1.0 m gaps puts its
 * front member's centre over the edge (held by the other) and turns back.
 * The measure overstates by the drive's lag (~4–6 %), so a line refuses
 * gaps a little narrower than S(n) too: a pair crosses the presets' 0.67 m
 * gaps (read as 0.70–0.73 m), not much wider ones (0.72 m reads ~0.76 m).
 *
 * Limits: a drive faster than commanded understates the commanded depth
 * (the GPS's, σ 1.4 cm, is then the floor); a drive much slower than the
 * simulator's overstates it and a pair may refuse a 0.67 m gap it could
 * cross, as may a line whose ends disagree for long under radio loss (it
 * counts commanded travel it did not make); a gap sensor's false "ground"
 * reading over a gap restarts the measure (the simulator's gap_flip_prob
 * is 0 by default); a lost reversal message leaves the leading end driving
 * back alone against the rest (the radio's loss is 0 by default); another
 * line standing in our train a spacing off our end would be counted as
 * ours; gaps are crossed square (lines move only along their axis, the
 * gaps are axis-aligned strips); a short line between a wall and a gap it
 * cannot span shuttles between them until the controller switches. */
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
    float span_margin_m;         /* a line spans (n − 1) · d_dock less this (above) */
} bridging_config_t;

/* H0 and H8 run the line machinery's state. */
typedef line_state_t bridging_state_t;

bridging_config_t bridging_default_config(void);

/* S(n) above: the widest gap a line of `members` crosses [m]. */
float bridging_span_m(const bridging_config_t *cfg, uint8_t members);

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
