/* H4 Circling, Alg. 7 of §4.3.4.
 *
 * Alg. 7 starts v small and ω large, then at each control step adds α_vt
 * to v (held at V_max, line 4) and takes β_vt off ω (held at 0, line 6):
 * the robot spirals outward, and once ω is 0 it runs straight (§4.3.4:
 * "in the second stage of the heuristic, robots perform a movement in a
 * straight line"). The thesis's summary, "a spiral motion, following with
 * straight lines in random directions", is read as a cycle:
 *
 *   SPIRAL   lines 3–6 until ω_vt reaches 0;
 *   TURN     on the spot (Eq. 3.3, zero distance error) to a heading drawn
 *            uniformly from the HAL's random source, ending within
 *            turn_tolerance or at turn_timeout;
 *   STRAIGHT ω = 0 at V_max for straight_ms (lines 3–6 continued);
 *
 * then line 2 again: a new spiral from (v_0, ω_0) where the run ended.
 * Collision avoidance (Alg. 4) acts on top of the spiral and the run as for
 * every heuristic (§4.3): a spiral near a wall bends around it and carries
 * on. A gap is different: a spiral, or a turn to a random heading, would
 * bring the robot back to the edge Alg. 5 has just turned it from, over and
 * over (seen in simulation: a robot turning for a minute at an edge, until
 * a neighbour pushed it in). So when the front gap sensor sees a gap (Alg.
 * 5 is turning the robot) the heuristic switches to the straight run,
 * which then leaves the edge in the direction Alg. 5 chose. */
#include "behaviours/circling.h"

#include "util/fw_math.h"
#include "util/fw_random.h"

#define CIRCLING_MS_TO_S 0.001f

circling_config_t circling_default_config(void)
{
    circling_config_t cfg = {
        /* The thesis gives none of v_0, ω_0, α_vt, β_vt (§4.3.4). ω_0 =
         * Ω_max (Table 3.1) for the tightest first loop the motors allow;
         * v_0 = 0.2 m/s makes its radius v_0/ω_0 = 0.30 m, the body's
         * radius, so the first loop is cleaned without a hole in the
         * middle (the cleaning head is 1.0 m wide). */
        .v0_mps = 0.2f,
        .omega0_radps = HAL_OMEGA_MAX_RADPS, /* Table 3.1 */
        /* Both ramps end together after 30 s: v reaches V_max (0.5 m/s)
         * at 0.01 m/s², ω reaches 0 at 0.022 rad/s². The radius v/ω grows
         * 0.30 → 0.68 m (10 s) → 1.8 m (20 s) → straight (30 s), about 1.6
         * turns (∫ω dt = ω_0·30 s / 2 = 9.9 rad). 30 s of spiral and 10 s of
         * straight run fit one reward interval T = 40 s (Table 4.2), so a
         * learner that picks Circling sees its whole pattern. */
        .alpha_vt_mps2 = 0.01f,
        .beta_vt_radps2 = 0.022f,
        /* 5 m at V_max: the next spiral starts about one spiral's width
         * (~4 m) away, over surface this one did not clean. */
        .straight_ms = 10000u,
        /* Above Eq. 3.3's θ_threshold (0.02 rad), as gap avoidance's. */
        .turn_tolerance_rad = 0.05f,
        /* A π turn at Ω_max takes 4.8 s; Eq. 3.3 slows the last 0.11 rad. */
        .turn_timeout_ms = 8000u,
    };
    return cfg;
}

static void start_spiral(circling_state_t *st, const circling_config_t *cfg, uint32_t now_ms)
{
    st->phase = CIRCLING_SPIRAL;
    st->v_vt_mps = cfg->v0_mps;           /* line 2 */
    st->omega_vt_radps = cfg->omega0_radps;
    st->phase_start_ms = now_ms;
    st->spirals++;
}

void circling_enter(circling_state_t *st, const circling_config_t *cfg, const sense_t *s)
{
    st->spirals = 0u;
    st->target_heading_rad = 0.0f;
    st->last_ms = s->now_ms;
    start_spiral(st, cfg, s->now_ms);
}

void circling_blocked(circling_state_t *st, const diff_drive_config_t *drive, const fw_rng_t *rng,
                      const sense_t *s)
{
    st->phase = CIRCLING_TURN;
    st->target_heading_rad =
        fw_wrap_angle(s->heading_rad + FW_PI + fw_random_range(rng, -FW_HALF_PI, FW_HALF_PI));
    st->phase_start_ms = s->now_ms;
    st->last_ms = s->now_ms;
    st->v_vt_mps = drive->v_max_mps; /* the run after the turn is straight, at V_max */
    st->omega_vt_radps = 0.0f;
}

body_twist_t circling_step(circling_state_t *st, const circling_config_t *cfg,
                           const target_reaching_config_t *reach,
                           const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s)
{
    const float dt_s = (float)(uint32_t)(s->now_ms - st->last_ms) * CIRCLING_MS_TO_S;
    st->last_ms = s->now_ms;

    if (s->gap[HAL_GAP_FRONT]) { /* Alg. 5 owns the motors: run straight after it */
        st->phase = CIRCLING_STRAIGHT;
        st->phase_start_ms = s->now_ms;
        st->v_vt_mps = drive->v_max_mps;
        st->omega_vt_radps = 0.0f;
    }

    if (st->phase == CIRCLING_STRAIGHT &&
        (uint32_t)(s->now_ms - st->phase_start_ms) >= cfg->straight_ms) {
        start_spiral(st, cfg, s->now_ms); /* line 2: the next spiral */
        const body_twist_t first = { .v_mps = st->v_vt_mps, .omega_radps = st->omega_vt_radps };
        return first;
    }

    if (st->phase != CIRCLING_TURN) {
        /* line 3, held at V_max (line 4) so it cannot grow without bound */
        st->v_vt_mps = fw_clampf(st->v_vt_mps + cfg->alpha_vt_mps2 * dt_s, 0.0f, drive->v_max_mps);
        /* line 5, held at 0 (line 6) */
        st->omega_vt_radps = fw_clampf(st->omega_vt_radps - cfg->beta_vt_radps2 * dt_s, 0.0f,
                                       st->omega_vt_radps);
        if (st->phase == CIRCLING_SPIRAL && st->omega_vt_radps <= 0.0f) {
            /* ω has reached 0: the spiral is over; the straight line goes
             * in a random direction. */
            st->phase = CIRCLING_TURN;
            st->target_heading_rad = fw_random_range(rng, -FW_PI, FW_PI);
            st->phase_start_ms = s->now_ms;
        }
    }

    if (st->phase == CIRCLING_TURN) {
        body_twist_t turn;
        if (target_reaching_turn(reach, drive, s->heading_rad, st->target_heading_rad, cfg->turn_tolerance_rad,
                                 s->now_ms, st->phase_start_ms, cfg->turn_timeout_ms, &turn)) {
            return turn;
        }
        st->phase = CIRCLING_STRAIGHT;
        st->phase_start_ms = s->now_ms;
    }

    const body_twist_t cmd = {
        .v_mps = st->v_vt_mps,             /* line 4 */
        .omega_radps = st->omega_vt_radps, /* line 6 */
    };
    return cmd;
}

/* The registry's view (bhv.h). */
static void ops_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    circling_enter(st, cfg, ctx->sense);
}

static void ops_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = circling_step(st, cfg, ctx->reach, ctx->drive, ctx->rng, ctx->sense);
}

static void ops_blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    circling_blocked(st, ctx->drive, ctx->rng, ctx->sense);
}

const bhv_ops_t bhv_circling_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT,
    .enter = ops_enter,
    .step = ops_step,
    .blocked = ops_blocked };
