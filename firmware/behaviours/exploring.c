/* H2 Exploring, Alg. 6 of §4.3.3.
 *
 * Line 5 adds randomNoise(−0.1, 1) to ω on every tick the total dirt is
 * below T_dirt, so over clean surface the robot curls away (the range is
 * biased to the left, as written) until it sees dirt, when line 7 sets
 * ω = 0 and it runs straight. The accumulated ω is held within ±Ω_max so
 * it cannot wind up beyond what the motors can turn.
 *
 * Alg. 6 has no way out of a wedge: a robot curling left at Ω_max into a
 * corner, a pillar or a knot of robots has Alg. 4 turn it right as hard,
 * and the two cancel with v_multi ≈ 0 (seen: five robots standing for 20
 * minutes at the ends of the gaps preset's 1.06 m strip, and robots there
 * creeping into a neighbour until it was pushed over the edge). The
 * dispatch's stall watch then backs the robot off and exploring_blocked
 * turns it on the spot to a new heading away from what held it; the walk
 * goes on from there with ω = 0, as after line 7. The heading is drawn
 * again while IR sees it blocked or it points back to a gap just seen: a
 * robot at the strip's edge, squeezed by a neighbour creeping into it
 * under Alg. 4, turned to the neighbour and to the gap in turn, on the
 * spot, until it was pushed in (seen: 100 stalls in 24 minutes, then a
 * fall). */
#include "behaviours/exploring.h"
#include "perception/ir.h"

#include "util/fw_math.h"
#include "util/fw_random.h"

exploring_config_t exploring_default_config(void)
{
    exploring_config_t cfg = {
        /* The thesis gives neither v_exp nor T_dirt (both irace-tuned, §4.5).
         * v_exp = V_max (Table 3.1) cleans fastest. A pass removes 14.9 % of
         * the dirt (§3.2.1), so once-cleaned surface reads 0.851 per camera;
         * T_dirt = 3.6 of 4 flags surface that is mostly cleaned already. */
        .v_exp_mps = HAL_V_MAX_MPS,
        .t_dirt = 3.6f,
        .noise_lo_radps = -0.1f, /* Alg. 6 line 5 */
        .noise_hi_radps = 1.0f,  /* Alg. 6 line 5 */
        /* As Circling's turn: above Eq. 3.3's θ_threshold (0.02 rad); a π
         * turn at Ω_max takes 4.8 s, and Eq. 3.3 slows the last 0.11 rad. */
        .turn_tolerance_rad = 0.05f,
        .turn_timeout_ms = 8000u,
        /* As Neighbourhood Search's blocked_clear: within 0.25 m Alg. 4 has
         * cut v to 42 %. */
        .blocked_clear_m = 0.25f,
        /* The stall watch's window (heuristic.c): a gap seen while the
         * robot was stalling. */
        .gap_memory_ms = 8000u,
        /* Half the circle is ruled out by a gap and IR sees a neighbour or
         * two: 8 draws find a free heading unless there is none. */
        .turn_draws = 8u,
    };
    return cfg;
}

void exploring_enter(exploring_state_t *st)
{
    st->omega_radps = 0.0f;
    st->turning = false;
    st->target_heading_rad = 0.0f;
    st->turn_start_ms = 0u;
    st->gap_seen = false;
    st->gap_heading_rad = 0.0f;
    st->gap_seen_ms = 0u;
}

/* An IR sensor within ±30° of `bearing` (body frame) sees something nearer
 * than clear_m. */
static bool ir_blocked(const sense_t *s, float bearing_rad, float clear_m)
{
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const float off = fw_absf(fw_wrap_angle(hal_ir_bearing_rad(i) - bearing_rad));
        if (off <= HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD &&
            ir_distance_m(s->ir[i]) < clear_m) {
            return true;
        }
    }
    return false;
}

void exploring_blocked(exploring_state_t *st, const exploring_config_t *cfg, const fw_rng_t *rng,
                       const sense_t *s)
{
    const bool gap_recent =
        st->gap_seen && (uint32_t)(s->now_ms - st->gap_seen_ms) <= cfg->gap_memory_ms;
    float heading = s->heading_rad + FW_PI;
    for (uint8_t k = 0; k < cfg->turn_draws; ++k) {
        heading = fw_wrap_angle(s->heading_rad + FW_PI + fw_random_range(rng, -FW_HALF_PI, FW_HALF_PI));
        const bool towards_gap =
            gap_recent && fw_absf(fw_wrap_angle(heading - st->gap_heading_rad)) < FW_HALF_PI;
        if (!towards_gap &&
            !ir_blocked(s, fw_wrap_angle(heading - s->heading_rad), cfg->blocked_clear_m)) {
            break;
        }
    }
    st->turning = true;
    st->target_heading_rad = heading;
    st->turn_start_ms = s->now_ms;
    st->omega_radps = 0.0f;
}

body_twist_t exploring_step(exploring_state_t *st, const exploring_config_t *cfg,
                            const target_reaching_config_t *reach,
                            const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s)
{
    if (s->gap[HAL_GAP_FRONT]) { /* remembered for exploring_blocked */
        st->gap_seen = true;
        st->gap_heading_rad = s->heading_rad;
        st->gap_seen_ms = s->now_ms;
    }
    if (st->turning) { /* after a stall: on the spot to the new heading */
        body_twist_t turn;
        if (target_reaching_turn(reach, drive, s->heading_rad, st->target_heading_rad, cfg->turn_tolerance_rad,
                                 s->now_ms, st->turn_start_ms, cfg->turn_timeout_ms, &turn)) {
            return turn;
        }
        st->turning = false;
        st->omega_radps = 0.0f;
    }
    if (sense_total_dirt(s) < cfg->t_dirt) { /* line 4 */
        const float noise = fw_random_range(rng, cfg->noise_lo_radps, cfg->noise_hi_radps);
        st->omega_radps = fw_clampf(st->omega_radps + noise, -drive->omega_max_radps,
                                    drive->omega_max_radps); /* line 5 */
    } else {
        st->omega_radps = 0.0f; /* line 7 */
    }
    const body_twist_t cmd = { .v_mps = cfg->v_exp_mps, .omega_radps = st->omega_radps }; /* line 2 */
    return cmd;
}

/* The registry's view (bhv.h). */
static void ops_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    exploring_enter(st);
}

static void ops_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = exploring_step(st, cfg, ctx->reach, ctx->drive, ctx->rng, ctx->sense);
}

static void ops_blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    exploring_blocked(st, cfg, ctx->rng, ctx->sense);
}

const bhv_ops_t bhv_exploring_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT,
    .enter = ops_enter,
    .step = ops_step,
    .blocked = ops_blocked };
