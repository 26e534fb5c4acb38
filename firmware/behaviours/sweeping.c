/* H1 Sweeping (sweeping.h): the LED-coordinated motion of a sweeping line,
 * its coming apart and the new head's lane change; the assembly is the
 * line machinery's (line.c). */
#include "behaviours/sweeping.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"
#include "behaviours/heuristic.h"
#include "util/fw_math.h"

sweeping_config_t sweeping_default_config(void)
{
    sweeping_config_t cfg = {
        /* As bridging's organism: half V_max (the thesis gives no speed). */
        .v_mps = 0.25f,
        /* As bridging's reversal distance (bridging.c). */
        .clear_m = 0.2f,
        /* Twenty ticks: the white reaches the last of five members in four. */
        .split_ms = 1000u,
        /* A body width (0.6 m, Table 3.1's radius 0.3 m): the next lane. */
        .lane_m = 0.6f,
        /* 0.6 m sideways: a quarter turn, the run, a quarter turn back, ~6 s. */
        .shift_timeout_ms = 15000u,
        /* Members hold the line's heading within a few hundredths of a
         * radian; 0.3 rad off, the line is being turned. */
        .max_turn_rad = 0.3f,
    };
    return cfg;
}

void sweeping_enter(line_state_t *st, const bhv_ctx_t *ctx)
{
    /* §5.4.1: a vertical line; first way down (−y), head at the least y. */
    line_enter(st, LINE_ALONG_Y, (int8_t)BHV_SWEEPING, -1.0f, true, ctx);
}

/* Obstacle or gap ahead of the head (Fig. 4.3 transitions 6, 7). */
static bool blocked(const bhv_ctx_t *ctx)
{
    const sense_t *s = ctx->sense;
    if (s->gap[HAL_GAP_FRONT]) {
        return true;
    }
    const obstacle_t ob = collision_avoidance_nearest(s->ir, true);
    return ob.seen && ob.distance_m < ctx->cfg->sweeping.clear_m &&
           fw_absf(ob.bearing_rad) <= HAL_IR_SPACING_RAD + 1e-3f;
}

/* Transition 8: let go, show white; the line will re-form the other way. */
static void split(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
        hal_gripper_disconnect(ctx->hal);
    }
    st->holding = false;
    st->dir = -st->dir;          /* transition 5 after re-forming */
    st->shift_pending = true;    /* if we head the new line */
    st->splits++;
    line_set_fsm(st, LINE_SPLIT, ctx->sense);
    hal_led_set(ctx->hal, HAL_LED_WHITE);
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
}

void sweeping_line_step(line_state_t *st, const bhv_ctx_t *ctx, const line_view_t *g, bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    /* A line turned off its heading is being pushed round (seen: a pillar
     * dragging along a line turned it 0.5 rad and walked it into a gap):
     * every member sees it, and all come apart. */
    if (st->fsm == LINE_MOVE_FWD &&
        fw_absf(fw_wrap_angle(line_heading_rad(st) - s->heading_rad)) > ctx->cfg->sweeping.max_turn_rad) {
        split(st, ctx, out);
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
            split(st, ctx, out);
            return;
        }
    } else {
        /* The head leads. */
        const uint8_t expected = ctx->cfg->line.expected_group;
        const bool complete = g->undocked == 0u || (expected > 0u && (uint32_t)g->connected + 1u >= expected);
        if (st->fsm == LINE_HEAD_READY && g->behind_me && complete) {
            if (blocked(ctx)) {
                split(st, ctx, out); /* transitions 6, 7, then 5 */
                return;
            }
            line_set_fsm(st, LINE_MOVE_FWD, s); /* transition 4 */
        } else if (st->fsm == LINE_MOVE_FWD && blocked(ctx)) {
            split(st, ctx, out);
            return;
        }
    }
    if (st->fsm == LINE_MOVE_FWD) {
        hal_led_set(ctx->hal, HAL_LED_BLUE);
        out->cmd = line_track_twist(st, ctx, false, ctx->cfg->sweeping.v_mps);
    } else {
        hal_led_set(ctx->hal, HAL_LED_GREEN);
    }
}

void sweeping_split_step(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    out->avoid_collisions = false;
    out->avoid_gaps = false; /* standing */
    if ((uint32_t)(ctx->sense->now_ms - st->since_ms) < ctx->cfg->sweeping.split_ms) {
        hal_led_set(ctx->hal, HAL_LED_WHITE);
        return;
    }
    line_set_fsm(st, LINE_SEARCH, ctx->sense);
    hal_led_set(ctx->hal, HAL_LED_RED);
}

bool sweeping_shift_step(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    const sweeping_config_t *cfg = &ctx->cfg->sweeping;
    if (s->now_ms == st->since_ms) {
        /* Just became head: the lane beside us on the dirtier side (left or
         * right dirt camera, Fig. 3.5). */
        const float side = s->dirt[HAL_DIRT_LEFT] >= s->dirt[HAL_DIRT_RIGHT] ? 1.0f : -1.0f;
        const float a = s->heading_rad + side * 0.5f * FW_PI;
        st->shift_x_m = s->position.x_m + cfg->lane_m * cosf(a);
        st->shift_y_m = s->position.y_m + cfg->lane_m * sinf(a);
    }
    const float dx = st->shift_x_m - s->position.x_m, dy = st->shift_y_m - s->position.y_m;
    const float c = cosf(s->heading_rad), sn = sinf(s->heading_rad);
    const float bx = c * dx + sn * dy, by = -sn * dx + c * dy;
    if (sqrtf(dx * dx + dy * dy) < ctx->cfg->docking.approach_tol_m || s->gap[HAL_GAP_FRONT] ||
        s->gap[HAL_GAP_BACK] || (uint32_t)(s->now_ms - st->since_ms) >= cfg->shift_timeout_ms) {
        st->shift_pending = false; /* there, or a gap or the time says no farther */
        return false;
    }
    /* Eq. 3.3, gently: the old line's members stand right beside us, and
     * Alg. 4 among them held the head still (seen: no lane change after
     * the first coming apart). */
    out->cmd = docking_gentle(s, target_reaching_point(ctx->reach, ctx->drive, bx, by),
                              ctx->cfg->line.near_v_mps, ctx->cfg->line.near_clear_m);
    out->avoid_collisions = false;
    out->avoid_gaps = true;
    return true;
}
