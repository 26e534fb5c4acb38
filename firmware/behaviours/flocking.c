/* H3 Flocking, §4.3.5.
 *
 * The three rules become one target position per step (the thesis's
 * equations for x', z'; our y is the thesis's z):
 *   - cohesion: x̄ is the mean position of the teammates heard nearby (their
 *     beacons, perception/neighbours.h) that are flocking too;
 *   - alignment: Ō is their mean orientation, taken as the circular mean
 *     atan2(Σ sin o_i, Σ cos o_i), since the arithmetic mean of angles
 *     breaks across ±π; the target sits S ahead of x̄ along Ō;
 *   - separation: R_rep = −D_minobs, D_minobs the unit vector towards the
 *     nearest thing any IR sensor sees (teammates included), when one does.
 * With no teammate nearby, x̄ and Ō are the robot's own position and
 * heading, so it runs straight ahead (and Alg. 4 keeps it off obstacles).
 * The target is reached with Eq. 3.3.
 *
 * The rules have no way out of a wedge: a flock whose Ō points into a
 * wall or between pillars keeps every target there, R_rep only holding the
 * front robots off it, and the group stands pressed together (seen: four
 * of five robots standing for ten minutes between two pillars, and robots
 * on the gaps preset's 1.06 m strip pushed over its edge by the group
 * behind them). The dispatch's stall watch then backs a robot off and
 * flocking_blocked turns it on the spot to a heading away and runs it
 * straight from there for a while. The turn alone is undone at once (the
 * robot's own heading is not in Ō; its target stays in the wedge: seen,
 * five robots knotted for minutes at an end of the 1.06 m strip, each
 * turning away and back every 10 s); during the run the teammates average
 * its new heading into Ō, and those that stalled with it run out too.
 * The same run takes a robot at the group's edge on a strip away from the
 * gap its target lay over (R_rep from the teammate inward points out by a
 * full metre; seen: Eq. 3.3 turning it to the gap and Alg. 5 from it, on
 * the spot, until the measuring window closed). */
#include "behaviours/flocking.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"
#include "util/fw_math.h"
#include "util/fw_random.h"

flocking_config_t flocking_default_config(void)
{
    flocking_config_t cfg = {
        .s_x = 0.5f, /* Table 4.2 */
        .s_z = 0.5f, /* Table 4.2 */
        /* Not in the thesis: ~8 body lengths, well inside radio range, so
         * separate groups flock separately. */
        .flock_radius_m = 5.0f,
        /* As Circling's turn: above Eq. 3.3's θ_threshold (0.02 rad); a π
         * turn at Ω_max takes 4.8 s, and Eq. 3.3 slows the last 0.11 rad. */
        .turn_tolerance_rad = 0.05f,
        .turn_timeout_ms = 8000u,
        /* 2 m at V_max: over three body lengths, out of the knot. */
        .run_ms = 4000u,
    };
    return cfg;
}

void flocking_enter(flocking_state_t *st)
{
    st->teammates = 0u;
    st->target_x_m = 0.0f;
    st->target_y_m = 0.0f;
    st->turning = false;
    st->running = false;
    st->turn_heading_rad = 0.0f;
    st->turn_start_ms = 0u;
}

void flocking_blocked(flocking_state_t *st, const fw_rng_t *rng, const sense_t *s)
{
    st->turning = true;
    st->running = false;
    st->turn_heading_rad =
        fw_wrap_angle(s->heading_rad + FW_PI + fw_random_range(rng, -FW_HALF_PI, FW_HALF_PI));
    st->turn_start_ms = s->now_ms;
}

body_twist_t flocking_step(flocking_state_t *st, const flocking_config_t *cfg,
                           const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                           const sense_t *s, const neighbours_t *nbrs, int8_t flocking_id)
{
    const float px = s->position.x_m, py = s->position.y_m;
    if (st->turning) { /* after a stall: on the spot to the new heading */
        body_twist_t turn;
        if (target_reaching_turn(reach, drive, s->heading_rad, st->turn_heading_rad, cfg->turn_tolerance_rad,
                                 s->now_ms, st->turn_start_ms, cfg->turn_timeout_ms, &turn)) {
            return turn;
        }
        st->turning = false;
        st->running = true;
        st->turn_start_ms = s->now_ms;
    }
    if (st->running) {
        if ((uint32_t)(s->now_ms - st->turn_start_ms) < cfg->run_ms) {
            const body_twist_t run = { .v_mps = drive->v_max_mps, .omega_radps = 0.0f };
            return run;
        }
        st->running = false;
    }
    float sum_x = 0.0f, sum_y = 0.0f, sum_sin = 0.0f, sum_cos = 0.0f;
    uint8_t n = 0u;
    const float r2 = cfg->flock_radius_m * cfg->flock_radius_m;
    for (uint8_t i = 0; i < nbrs->count; ++i) {
        const neighbour_t *b = &nbrs->n[i];
        const float dx = b->x_m - px, dy = b->y_m - py;
        if (b->heuristic != flocking_id || dx * dx + dy * dy > r2) {
            continue;
        }
        sum_x += b->x_m;
        sum_y += b->y_m;
        sum_sin += sinf(b->heading_rad);
        sum_cos += cosf(b->heading_rad);
        n++;
    }
    float mean_x = px, mean_y = py, mean_o = s->heading_rad;
    if (n > 0u) {
        mean_x = sum_x / (float)n;
        mean_y = sum_y / (float)n;
        mean_o = atan2f(sum_sin, sum_cos);
    }
    float rep_x = 0.0f, rep_y = 0.0f; /* R_rep = −D_minobs */
    const obstacle_t ob = collision_avoidance_nearest_any(s->ir);
    if (ob.seen) {
        rep_x = -cosf(s->heading_rad + ob.bearing_rad);
        rep_y = -sinf(s->heading_rad + ob.bearing_rad);
    }
    const float tx = mean_x + cfg->s_x * cosf(mean_o) + rep_x;
    const float ty = mean_y + cfg->s_z * sinf(mean_o) + rep_y;
    st->teammates = n;
    st->target_x_m = tx;
    st->target_y_m = ty;

    /* World → body frame, then Eq. 3.3. */
    const float c = cosf(s->heading_rad), sn = sinf(s->heading_rad);
    const float dx = tx - px, dy = ty - py;
    return target_reaching_point(reach, drive, c * dx + sn * dy, -sn * dx + c * dy);
}

/* The registry's view (bhv.h). */
static void ops_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    flocking_enter(st);
}

static void ops_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = flocking_step(st, cfg, ctx->reach, ctx->drive, ctx->sense, ctx->neighbours, ctx->heuristic);
}

static void ops_blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    flocking_blocked(st, ctx->rng, ctx->sense);
}

const bhv_ops_t bhv_flocking_ops = {
    .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT | BHV_FLAG_BEACON | BHV_FLAG_COOPERATIVE,
    .enter = ops_enter,
    .step = ops_step,
    .blocked = ops_blocked };
