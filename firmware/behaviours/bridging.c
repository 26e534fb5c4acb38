/* H0 and H8 Bridging (bridging.h): the organism's motion — the move signal
 * as a control message, crossing gaps locked, reversing at obstacles —
 * over the line machinery (line.c). */
#include "behaviours/bridging.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"
#include "perception/ir.h"
#include "util/fw_math.h"
#include "util/fw_random.h"

bridging_config_t bridging_default_config(void)
{
    bridging_config_t cfg = {
        .line = line_default_config(),
        /* "a pre-defined fixed speed" (§5.4.2), not given: half V_max. */
        .move_v_mps = 0.5f * HAL_V_MAX_MPS,
        /* Ahead of the leading end: stopping from 0.25 m/s takes one tick
         * (1.25 cm) and the move signal one radio hop; 0.2 m leaves the rest
         * for the members to follow. */
        .reverse_clear_m = 0.2f,
        .start_clear_m = 0.4f,    /* not in the thesis: a body's radius and more behind the tail */
        .reverse_hold_ms = 2000u,
        /* Rule 9: "dirt behind". Never-cleaned surface reads 1.0; one pass
         * leaves 0.851 (§3.2.1): above 0.9 the surface behind is mostly dirty. */
        .dirt_behind = 0.9f,
        /* Beacons every 250 ms (robot.c): four of them say "no gap" before a
         * member leaves the crossing. */
        .cross_hold_ms = 1000u,
        /* Four beacon periods (robot.c: 250 ms) after a stop, members still
         * reporting a move missed it... or we missed the move. */
        .adopt_after_ms = 1000u,
        /* Not in the thesis (bridging.h, "Gaps a line can span"). The depth
         * measure does not understate (line_gap_depth_m), so the margin
         * covers only a weld closed short of d_dock: within a few mm of full
         * reach (docking.c). It overstates by the drive's lag (~4–6 %: 0.240
         * m/s for 0.25, SIL) and up to a tick at the edge (1.25 cm): a
         * pair's leading sensor read the presets' 0.67 m gaps as 0.70–0.73 m
         * (SIL, gaps preset), under its 0.74 m span (§3.3: "two or more
         * robots connected" cross them). */
        .span_margin_m = 0.005f,
    };
    return cfg;
}

static void send(bhv_output_t *out, const bhv_ctx_t *ctx, bool start, line_fsm_t state)
{
    out->send_control = true;
    out->control = (bhv_control_msg_t){ .sender_id = ctx->robot_id,
                                        .start = start,
                                        .control_state = (int8_t)state,
                                        .direction = line_fsm_backward((int8_t)state) ? BHV_DIRECTION_BACKWARD
                                                                                 : BHV_DIRECTION_FORWARD,
                                        .recipient = BHV_RECIPIENT_BROADCAST };
}

/* The move signal of a member to the organism: our state becomes `state`. */
static void signal_move(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out, line_fsm_t state)
{
    send(out, ctx, true, state);
    line_set_fsm(st, state, ctx->sense);
    st->moves_sent++;
}

/* Something within `clear_m` of this robot in the way of travel (forward,
 * or backward when `back`), within two sensor spacings (±60°) of it. */
static bool obstacle_in_way(const bhv_ctx_t *ctx, bool back, float clear_m)
{
    const obstacle_t ob = collision_avoidance_nearest(ctx->sense->ir, !back);
    return ob.seen && ob.distance_m < clear_m &&
           fw_absf(fw_wrap_angle(ob.bearing_rad - (back ? FW_PI : 0.0f))) <= 2.0f * HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD;
}

/* Condition 7 (rule 8), checked by the line's last member: every nearby
 * bridging robot connected — or, swarm-level (§4.3.2), the known group
 * size reached. Rule 9 picks the direction. */
static void maybe_start(line_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx, const line_view_t *g,
                        bhv_output_t *out)
{
    const bool tail = st->holding && !g->behind_me;
    if (!tail || !line_group_complete(&cfg->line, g)) {
        return;
    }
    /* Rule 9: dirt behind → backwards; otherwise a random direction. */
    bool backward;
    if (ctx->sense->dirt[HAL_DIRT_BACK] > cfg->dirt_behind) {
        backward = true;
    } else {
        backward = (fw_random_u32(ctx->rng) & 1u) != 0u;
    }
    /* Never set off backwards into something right behind the tail (it
     * leads that way): a line started backwards into a robot standing at a
     * gap's edge pushed it in before the reversal hold let the line turn
     * back (seen, gaps preset, seed 2). */
    if (backward && obstacle_in_way(ctx, true, cfg->start_clear_m)) {
        backward = false;
    }
    signal_move(st, ctx, out, backward ? LINE_MOVE_BACK : LINE_MOVE_FWD);
}

/* Rule 10 and the organism's stop: control messages from groupmates. */
static void receive(line_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx)
{
    const uint16_t me = ctx->robot_id;
    for (uint8_t i = 0; ctx->inbox != NULL && i < ctx->inbox->count; ++i) {
        const bhv_control_msg_t *m = &ctx->inbox->msg[i];
        if ((m->recipient != BHV_RECIPIENT_BROADCAST && m->recipient != me) ||
            line_mate(st, &cfg->line, ctx, m->sender_id) == NULL || !line_fsm_connected((int8_t)st->fsm)) {
            continue;
        }
        const bool back = m->direction == BHV_DIRECTION_BACKWARD;
        if (!m->start) {
            /* Stop to absorb a newcomer; never over a gap (condition 8). */
            if (line_fsm_moving((int8_t)st->fsm) && !line_fsm_crossing((int8_t)st->fsm)) {
                line_set_fsm(st, st->holding ? LINE_DOCKED : LINE_HEAD_READY, ctx->sense);
            }
        } else if (line_fsm_crossing((int8_t)st->fsm)) {
            line_set_motion(st, back ? LINE_CROSS_BACK : LINE_CROSS_FWD); /* the crossing goes on */
        } else {
            line_set_fsm(st, back ? LINE_MOVE_BACK : LINE_MOVE_FWD, ctx->sense); /* rule 10 */
        }
    }
}

/* The leading end in the direction of travel sees an obstacle (cond. 10, 11). */
static bool blocked_ahead(const line_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx,
                          const line_view_t *g)
{
    const bool back = line_fsm_backward((int8_t)st->fsm);
    const bool leading = back ? !g->behind_me : ctx->sense->gripper == HAL_GRIPPER_OPEN;
    if (!leading) {
        return false;
    }
    /* Two sensor spacings either side of the way ahead (±60°): a robot
     * touching the leading end at 40–50° off the line's axis, standing at a
     * gap's edge, was pushed into the gap by a line that looked only ±30°
     * (seen, gaps preset, seed 2). The line's own members lie at 0° and
     * 180°, never ahead of the leading end. */
    return obstacle_in_way(ctx, back, cfg->reverse_clear_m);
}

float bridging_span_m(const bridging_config_t *cfg, uint8_t members)
{
    if (members < 2u) {
        return 0.0f; /* one robot spans nothing */
    }
    return (float)(members - 1u) * cfg->line.docking.d_dock_m - cfg->span_margin_m;
}

/* The leading end's gap sensor has gone farther over a gap than the line
 * spans (bridging.h, "Gaps a line can span"): the gap is too wide for it,
 * or may be, and the line must turn back before its last member's centre
 * leaves the surface. */
static bool gap_too_wide(const line_state_t *st, const bridging_config_t *cfg, const line_view_t *g, bool back)
{
    const bool leading = back ? !g->behind_me : !st->holding;
    if (!leading) {
        return false;
    }
    const uint8_t members = (uint8_t)(1u + g->ahead + g->behind);
    return line_gap_depth_m(st, back) > bridging_span_m(cfg, members);
}

/* A connected H0/H8 member (the line machinery has done its part): the
 * move signal (conditions 7, rule 8–10), crossing (8, 9), reversing (10,
 * 11) and stopping for a newcomer. */
static void line_motion(line_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx, const line_view_t *g,
                        bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    docking_signal(out, true);
    if (st->fsm == LINE_HEAD_READY || st->fsm == LINE_DOCKED) {
        if (g->moving_fsm >= 0 && (uint32_t)(s->now_ms - st->since_ms) >= cfg->adopt_after_ms) {
            /* A lost move signal: the members' beacons say they move. Not
             * sooner: a stop leaves beacons saying "moving" for a beacon
             * period, and following them undid the stop (seen). */
            line_set_fsm(st, line_fsm_backward(g->moving_fsm) ? LINE_MOVE_BACK : LINE_MOVE_FWD, s);
        } else if (st->holding || g->behind_me) {
            maybe_start(st, cfg, ctx, g, out);
        }
        if (!line_fsm_moving((int8_t)st->fsm)) {
            return;
        }
    }

    /* Moving (conditions 7–11). */
    /* Conditions 8, 9: a gap under this robot or under a member (their gap
     * sensors' readings, beacon bit 7), held cross_hold_ms past the last. */
    const bool over_gap = s->gap[HAL_GAP_FRONT] || s->gap[HAL_GAP_BACK] || g->gap_seen;
    if (over_gap) {
        st->last_gap_ms = s->now_ms;
    }
    const bool back = line_fsm_backward((int8_t)st->fsm);
    const bool crossing_now = over_gap ||
                              (line_fsm_crossing((int8_t)st->fsm) &&
                               (uint32_t)(s->now_ms - st->last_gap_ms) < cfg->cross_hold_ms);
    if (crossing_now && !line_fsm_crossing((int8_t)st->fsm)) {
        st->crossings++; /* condition 8 */
    }
    line_set_motion(st, crossing_now ? (back ? LINE_CROSS_BACK : LINE_CROSS_FWD)
                                     : (back ? LINE_MOVE_BACK : LINE_MOVE_FWD)); /* 8, 9 */
    /* A newcomer to absorb: the tail stops the organism (not over a gap). */
    if (!crossing_now && g->undocked > 0u && g->end != NULL && !g->behind_me && g->moving_fsm >= 0 &&
        cfg->line.expected_group == 0u) {
        send(out, ctx, false, LINE_DOCKED);
        line_set_fsm(st, LINE_DOCKED, s);
        return;
    }
    /* A gap too wide for the line: back the way it came, at once (no
     * reversal hold: a gap does not wait). */
    const bool refuse = gap_too_wide(st, cfg, g, back);
    if (refuse) {
        st->gaps_refused++;
    }
    if (refuse || (blocked_ahead(st, cfg, ctx, g) &&
                   (uint32_t)(s->now_ms - st->last_reverse_ms) >= cfg->reverse_hold_ms)) {
        const bool crossing = line_fsm_crossing((int8_t)st->fsm);
        const line_fsm_t next = back ? (crossing ? LINE_CROSS_FWD : LINE_MOVE_FWD)
                                         : (crossing ? LINE_CROSS_BACK : LINE_MOVE_BACK);
        send(out, ctx, true, next); /* conditions 10, 11 */
        line_set_motion(st, next);
        st->last_reverse_ms = s->now_ms;
        st->reversals++;
    }
    out->cmd = line_track_twist(st, &cfg->line, ctx, line_fsm_backward((int8_t)st->fsm), cfg->move_v_mps);
}

void bridging_enter(bridging_state_t *st, line_axis_t axis, const bhv_ctx_t *ctx)
{
    line_enter(st, axis, -1.0f, ctx);
}

void bridging_step(bridging_state_t *st, const bridging_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    receive(st, cfg, ctx); /* the organism's move and stop signals */
    const line_view_t g = line_begin(st, &cfg->line, ctx, out);
    if (line_fsm_connected((int8_t)st->fsm)) {
        if (line_connected_step(st, &cfg->line, ctx, &g, out)) {
            line_motion(st, cfg, ctx, &g, out);
        }
    } else if (line_free_step(st, &cfg->line, ctx, &g, out) == LINE_FREE_HEAD) {
        line_head_turn(st, &cfg->line, ctx, out);
    }
    line_end(st, ctx, out);
}

/* The registry's view (bhv.h). */
static void enter_h(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    bridging_enter(st, LINE_ALONG_X, ctx);
}

static void enter_v(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    bridging_enter(st, LINE_ALONG_Y, ctx);
}

static void step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out) { bridging_step(st, cfg, ctx, out); }

static void leave(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    (void)cfg;
    line_exit(st, ctx, out); /* gripper released, LED off */
}

static bool locked(const void *st) { return line_locked(st); /* §5.4.2 condition 8 */ }
static bool roaming(const void *st) { return line_roaming(st); }
static bool organism(const void *st) { return line_organism(st); }
static bool engaged(const void *st) { return line_engaged(st); }

static void blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    line_blocked(st, ctx);
}

const bhv_ops_t bhv_bridging_h_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_SELF_ASSEMBLING | BHV_FLAG_COOPERATIVE,
                                       .enter = enter_h,
                                       .step = step,
                                       .exit = leave,
                                       .locked = locked,
                                       .roaming = roaming,
                                       .blocked = blocked,
                                       .organism = organism,
                                       .engaged = engaged };
const bhv_ops_t bhv_bridging_v_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_SELF_ASSEMBLING | BHV_FLAG_COOPERATIVE,
                                       .enter = enter_v,
                                       .step = step,
                                       .exit = leave,
                                       .locked = locked,
                                       .roaming = roaming,
                                       .blocked = blocked,
                                       .organism = organism,
                                       .engaged = engaged };
