/* H1 Sweeping (sweeping.h): the LED-coordinated motion of a sweeping line,
 * its coming apart and the new head's lane change; the assembly is the
 * line machinery's (line.c). */
#include "behaviours/sweeping.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"
#include "perception/ir.h"
#include "util/fw_math.h"

sweeping_config_t sweeping_default_config(void)
{
    sweeping_config_t cfg = {
        .line = line_default_config(),
        /* As bridging's organism: half V_max (the thesis gives no speed). */
        .v_mps = 0.5f * HAL_V_MAX_MPS,
        /* As bridging's reversal distance (bridging.c). */
        .clear_m = 0.2f,
        /* Twenty ticks: the white reaches the last of five members in four. */
        .split_ms = 1000u,
        /* A body width (Table 3.1's radius 0.3 m, twice): the next lane. */
        .lane_m = 2.0f * HAL_BODY_RADIUS_M,
        /* 0.6 m sideways: a quarter turn, the run, a quarter turn back, ~6 s. */
        .shift_timeout_ms = 15000u,
        /* Members hold the line's heading within a few hundredths of a
         * radian; 0.3 rad off, the line is being turned. */
        .max_turn_rad = 0.3f,
    };
    return cfg;
}

void sweeping_enter(sweeping_state_t *st, const bhv_ctx_t *ctx)
{
    line_enter(&st->line, LINE_ALONG_Y, -1.0f, ctx);
    st->shift_pending = false;
    st->shift_x_m = 0.0f;
    st->shift_y_m = 0.0f;
    st->splits = 0u;
}

/* Obstacle or gap ahead of the head (Fig. 4.3 transitions 6, 7). */
static bool blocked(const sweeping_config_t *cfg, const bhv_ctx_t *ctx)
{
    const sense_t *s = ctx->sense;
    if (s->gap[HAL_GAP_FRONT]) {
        return true;
    }
    const obstacle_t ob = collision_avoidance_nearest(s->ir, true);
    return ob.seen && ob.distance_m < cfg->clear_m && fw_absf(ob.bearing_rad) <= HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD;
}

/* Transition 8: let go, show white; the line will re-form the other way. */
static void split(sweeping_state_t *sw, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    line_state_t *st = &sw->line;
    if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
        out->gripper = BHV_GRIPPER_RELEASE;
    }
    st->holding = false;
    st->dir = -st->dir;          /* transition 5 after re-forming */
    sw->shift_pending = true;    /* if we head the new line */
    sw->splits++;
    line_set_fsm(st, LINE_SPLIT, ctx->sense);
    bhv_out_led(out, HAL_LED_WHITE);
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
}

/* A connected member (the line machinery has done its part). */
static void line_motion(sweeping_state_t *sw, const sweeping_config_t *cfg, const bhv_ctx_t *ctx,
                        const line_view_t *g, bhv_output_t *out)
{
    line_state_t *st = &sw->line;
    const sense_t *s = ctx->sense;
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    /* A line turned off its heading is being pushed round (seen: a pillar
     * dragging along a line turned it 0.5 rad and walked it into a gap):
     * every member sees it, and all come apart. */
    if (st->fsm == LINE_MOVE_FWD &&
        fw_absf(fw_wrap_angle(line_heading_rad(st) - s->heading_rad)) > cfg->max_turn_rad) {
        split(sw, ctx, out);
        return;
    }
    if (st->holding) {
        /* A member copies the colour of the robot it holds, ahead of it:
         * blue moves, green stands; white, or anything else (the robot ahead
         * left the line), comes apart. */
        if (s->gripper_camera == HAL_LED_BLUE) {
            if (st->fsm != LINE_MOVE_FWD) {
                line_set_fsm(st, LINE_MOVE_FWD, s);
            }
        } else if (s->gripper_camera == HAL_LED_GREEN) {
            if (st->fsm == LINE_MOVE_FWD) {
                line_set_fsm(st, LINE_DOCKED, s);
            }
        } else {
            split(sw, ctx, out);
            return;
        }
    } else {
        /* The head leads. */
        if (st->fsm == LINE_HEAD_READY && g->behind_me && line_group_complete(&cfg->line, g)) {
            if (blocked(cfg, ctx)) {
                split(sw, ctx, out); /* transitions 6, 7, then 5 */
                return;
            }
            line_set_fsm(st, LINE_MOVE_FWD, s); /* transition 4 */
        } else if (st->fsm == LINE_MOVE_FWD && blocked(cfg, ctx)) {
            split(sw, ctx, out);
            return;
        }
    }
    if (st->fsm == LINE_MOVE_FWD) {
        bhv_out_led(out, HAL_LED_BLUE);
        out->cmd = line_track_twist(st, &cfg->line, ctx, false, cfg->v_mps);
    } else {
        bhv_out_led(out, HAL_LED_GREEN);
    }
}

/* LINE_SPLIT: stand, white, then search again. */
static void split_step(line_state_t *st, const sweeping_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    out->avoid_collisions = false;
    out->avoid_gaps = false; /* standing */
    if ((uint32_t)(ctx->sense->now_ms - st->since_ms) < cfg->split_ms) {
        bhv_out_led(out, HAL_LED_WHITE);
        return;
    }
    line_set_fsm(st, LINE_SEARCH, ctx->sense);
    bhv_out_led(out, HAL_LED_RED);
}

/* A new head's lane change (Fig. 4.4(e)); true while it lasts (out->cmd set). */
static bool shift_step(sweeping_state_t *sw, const sweeping_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    line_state_t *st = &sw->line;
    const sense_t *s = ctx->sense;
    if (s->now_ms == st->since_ms) {
        /* Just became head: the lane beside us on the dirtier side (left or
         * right dirt camera, Fig. 3.5). */
        const float side = s->dirt[HAL_DIRT_LEFT] >= s->dirt[HAL_DIRT_RIGHT] ? 1.0f : -1.0f;
        const float a = s->heading_rad + side * 0.5f * FW_PI;
        sw->shift_x_m = s->position.x_m + cfg->lane_m * cosf(a);
        sw->shift_y_m = s->position.y_m + cfg->lane_m * sinf(a);
    }
    const float dx = sw->shift_x_m - s->position.x_m, dy = sw->shift_y_m - s->position.y_m;
    const float c = cosf(s->heading_rad), sn = sinf(s->heading_rad);
    const float bx = c * dx + sn * dy, by = -sn * dx + c * dy;
    if (sqrtf(dx * dx + dy * dy) < cfg->line.docking.approach_tol_m || s->gap[HAL_GAP_FRONT] ||
        s->gap[HAL_GAP_BACK] || (uint32_t)(s->now_ms - st->since_ms) >= cfg->shift_timeout_ms) {
        sw->shift_pending = false; /* there, or a gap or the time says no farther */
        return false;
    }
    /* Eq. 3.3, gently: the old line's members stand right beside us, and
     * Alg. 4 among them held the head still (seen: no lane change after
     * the first coming apart). */
    out->cmd = docking_gentle(s, target_reaching_point(ctx->reach, ctx->drive, bx, by), cfg->line.near_v_mps,
                              cfg->line.near_clear_m);
    out->avoid_collisions = false;
    out->avoid_gaps = true;
    return true;
}

void sweeping_step(sweeping_state_t *sw, const sweeping_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    line_state_t *st = &sw->line;
    const line_view_t g = line_begin(st, &cfg->line, ctx, out);
    if (line_fsm_connected((int8_t)st->fsm)) {
        if (line_connected_step(st, &cfg->line, ctx, &g, out)) {
            line_motion(sw, cfg, ctx, &g, out); /* the line moves by LED colours */
        }
    } else if (st->fsm == LINE_SPLIT) {
        split_step(st, cfg, ctx, out);
    } else {
        if (g.dir != 0.0f && g.dir != st->dir && st->fsm != LINE_HEAD) {
            st->dir = g.dir; /* a sweeping line's way: its members' beacons */
        }
        const line_free_result_t r = line_free_step(st, &cfg->line, ctx, &g, out);
        if (r == LINE_FREE_HEAD) {
            /* A new head moves over a lane first (Fig. 4.4(e)), then turns. */
            if (!(sw->shift_pending && shift_step(sw, cfg, ctx, out))) {
                line_head_turn(st, &cfg->line, ctx, out);
            }
        } else if (r == LINE_FREE_DOCKING) {
            sw->shift_pending = false; /* only a head moves over a lane */
        }
    }
    line_end(st, ctx, out);
}

/* The registry's view (bhv.h). */
static void enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    sweeping_enter(st, ctx);
}

static void step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out) { sweeping_step(st, cfg, ctx, out); }

static void leave(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    (void)cfg;
    line_exit(&((sweeping_state_t *)st)->line, ctx, out); /* gripper released, LED off */
}

/* Never locked: the head comes apart at a gap instead of crossing it. */
static bool locked(const void *st) { return line_locked(&((const sweeping_state_t *)st)->line); }
static bool roaming(const void *st) { return line_roaming(&((const sweeping_state_t *)st)->line); }
static bool organism(const void *st) { return line_organism(&((const sweeping_state_t *)st)->line); }

static void wedged(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    line_blocked(&((sweeping_state_t *)st)->line, ctx);
}

const bhv_ops_t bhv_sweeping_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_SELF_ASSEMBLING | BHV_FLAG_COOPERATIVE,
                                     .enter = enter,
                                     .step = step,
                                     .exit = leave,
                                     .locked = locked,
                                     .roaming = roaming,
                                     .blocked = wedged,
                                     .organism = organism };
