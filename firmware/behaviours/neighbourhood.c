/* H7 Neighbourhood Search, Alg. 9 of §4.3.7.
 *
 * Readings of the thesis made concrete:
 *
 * - The directions are the four dirt cameras' (front, left, back, right;
 *   §4.3.7's Dr), and the expected reward of a direction, R̂_d (line 3), is
 *   the dirty fraction its camera sees, averaged over a check period: the
 *   text says the heuristic "periodically checks the robot dirt sensors",
 *   and the mean of ~20 readings keeps sensor noise from turning the robot.
 * - The reward obtained, r_u(t) (R_i in line 2), is R̂_front: the dirt in
 *   the cone the robot is driving into, i.e. what it is about to clean.
 *   The back camera sees its own cleaned track and the side cameras what it
 *   passes by, so neither is the reward of the current direction.
 * - "Move towards the direction d" (line 4) turns the robot on the spot to
 *   that camera's world heading (Eq. 3.3 with zero distance error), then
 *   drives straight; "d_i ← d_{i−1}" (line 6) keeps driving straight, ω = 0,
 *   so a deflection by collision or gap avoidance is kept rather than
 *   fought (a held world heading would steer back into the gap it was
 *   turned away from).
 * - argmax prefers the current direction: another camera is taken only
 *   when it beats R̂_front by switch_margin, so equal or nearly equal
 *   surfaces (clean everywhere, or dirty everywhere) give straight runs,
 *   not a robot that turns at every check. Among the others the first
 *   maximum in camera order (left, back, right) wins.
 * - A turn ends within turn_tolerance or at turn_timeout, and the check
 *   window restarts after it, so R̂_d always describes one heading.
 * - A gap ahead (Alg. 5 is turning the robot away from it) ends a turn and
 *   restarts the window: the robot drives on the way Alg. 5 leaves it
 *   rather than turning back to the edge.
 * - After a stall (the dispatch's stall watch, heuristic.c) the robot turns
 *   to the dirtiest free one of its back, left and right: see
 *   neighbourhood_blocked. */
#include "behaviours/neighbourhood.h"
#include "perception/ir.h"

#include "util/fw_math.h"

neighbourhood_config_t neighbourhood_default_config(void)
{
    neighbourhood_config_t cfg = {
        /* V_max (Table 3.1): the fastest cleaning rate (§3.2.1). */
        .v_mps = HAL_V_MAX_MPS,
        /* The thesis gives no T_neigh (irace-tuned, §4.5). A pass removes
         * 14.9 % of the dirt (§3.2.1), so surface this or another robot has
         * cleaned once reads ≤ 0.851: T_neigh = 0.9 keeps the robot going
         * over fresh dirt and makes it look around as soon as what lies ahead
         * has been cleaned (Exploring's T_dirt = 3.6 of 4, per camera). */
        .t_neigh = 0.9f,
        /* 1 s = 0.5 m at V_max, near the cameras' 0.6 m reach: each check
         * sees mostly new surface; 20 readings at 20 Hz shrink the camera
         * noise (σ 0.02 in the simulator) to σ ≈ 0.005. */
        .check_period_ms = 1000u,
        /* A once-cleaned track (0.851) next to fresh dirt (1.0) differs by
         * 0.149; 0.05 is a third of that and 7 σ of the difference of two
         * averaged readings (σ ≈ 0.007). */
        .switch_margin = 0.05f,
        /* As Circling's turn: above Eq. 3.3's θ_threshold; a π turn at
         * Ω_max takes 4.8 s. */
        .turn_tolerance_rad = 0.05f,
        .turn_timeout_ms = 8000u,
        /* As Raster Scan's obstacle_clear: within 0.25 m Alg. 4 has cut v
         * to 42 %; a robot stalled between a pillar and a gap turned back
         * into the pillar for minutes without this (seen in simulation). */
        .blocked_clear_m = 0.25f,
    };
    return cfg;
}

float neighbourhood_camera_bearing_rad(hal_dirt_camera_t cam)
{
    switch (cam) {
    case HAL_DIRT_LEFT: return FW_HALF_PI;
    case HAL_DIRT_BACK: return FW_PI;
    case HAL_DIRT_RIGHT: return -FW_HALF_PI;
    default: return 0.0f;
    }
}

static void start_window(neighbourhood_state_t *st, uint32_t now_ms)
{
    for (unsigned d = 0; d < HAL_DIRT_COUNT; ++d) {
        st->dirt_sum[d] = 0.0f;
    }
    st->samples = 0u;
    st->window_start_ms = now_ms;
}

void neighbourhood_enter(neighbourhood_state_t *st, const sense_t *s)
{
    st->phase = NEIGHBOURHOOD_MOVE;
    for (unsigned d = 0; d < HAL_DIRT_COUNT; ++d) {
        st->expected[d] = 0.0f;
    }
    st->target_heading_rad = s->heading_rad;
    st->turn_start_ms = s->now_ms;
    st->turns = 0u;
    start_window(st, s->now_ms);
}

/* An IR sensor within ±30° of camera `cam`'s bearing reads nearer than
 * clear_m, or, for the back, the back gap sensor sees a gap. */
static bool camera_blocked(const sense_t *s, hal_dirt_camera_t cam, float clear_m)
{
    if (cam == HAL_DIRT_BACK && s->gap[HAL_GAP_BACK]) {
        return true;
    }
    const float bearing = neighbourhood_camera_bearing_rad(cam);
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const float off = fw_absf(fw_wrap_angle(hal_ir_bearing_rad(i) - bearing));
        if (off <= HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD &&
            ir_distance_m(s->ir[i]) < clear_m) {
            return true;
        }
    }
    return false;
}

/* Line 4's argmax over the cameras, keeping the front unless another beats
 * it by the margin. */
static hal_dirt_camera_t best_direction(const float expected[HAL_DIRT_COUNT], float margin)
{
    hal_dirt_camera_t best = HAL_DIRT_LEFT;
    for (unsigned d = HAL_DIRT_LEFT; d < HAL_DIRT_COUNT; ++d) {
        if (expected[d] > expected[best]) {
            best = (hal_dirt_camera_t)d;
        }
    }
    return expected[best] > expected[HAL_DIRT_FRONT] + margin ? best : HAL_DIRT_FRONT;
}

static void start_turn(neighbourhood_state_t *st, const sense_t *s, hal_dirt_camera_t d)
{
    st->phase = NEIGHBOURHOOD_TURN;
    st->target_heading_rad = fw_wrap_angle(s->heading_rad + neighbourhood_camera_bearing_rad(d));
    st->turn_start_ms = s->now_ms;
    st->turns++;
}

void neighbourhood_blocked(neighbourhood_state_t *st, const neighbourhood_config_t *cfg,
                           const sense_t *s)
{
    static const hal_dirt_camera_t order[3] = { HAL_DIRT_BACK, HAL_DIRT_LEFT, HAL_DIRT_RIGHT };
    hal_dirt_camera_t best = HAL_DIRT_COUNT;
    for (unsigned k = 0; k < 3u; ++k) {
        const hal_dirt_camera_t d = order[k];
        if (!camera_blocked(s, d, cfg->blocked_clear_m) &&
            (best == HAL_DIRT_COUNT || s->dirt[d] > s->dirt[best])) {
            best = d;
        }
    }
    if (best == HAL_DIRT_COUNT) { /* all blocked: away from a gap behind, else back */
        best = s->gap[HAL_GAP_BACK] ? HAL_DIRT_LEFT : HAL_DIRT_BACK;
    }
    start_turn(st, s, best);
}

body_twist_t neighbourhood_step(neighbourhood_state_t *st, const neighbourhood_config_t *cfg,
                                const target_reaching_config_t *reach,
                                const diff_drive_config_t *drive, const sense_t *s)
{
    if (s->gap[HAL_GAP_FRONT]) {
        st->phase = NEIGHBOURHOOD_MOVE;
        start_window(st, s->now_ms);
    }
    if (st->phase == NEIGHBOURHOOD_TURN) {
        body_twist_t turn;
        if (target_reaching_turn(reach, drive, s->heading_rad, st->target_heading_rad, cfg->turn_tolerance_rad,
                                 s->now_ms, st->turn_start_ms, cfg->turn_timeout_ms, &turn)) {
            return turn;
        }
        st->phase = NEIGHBOURHOOD_MOVE; /* facing d_i: drive on, a new window */
        start_window(st, s->now_ms);
    }

    for (unsigned d = 0; d < HAL_DIRT_COUNT; ++d) {
        st->dirt_sum[d] += s->dirt[d];
    }
    st->samples++;

    if ((uint32_t)(s->now_ms - st->window_start_ms) >= cfg->check_period_ms) {
        for (unsigned d = 0; d < HAL_DIRT_COUNT; ++d) { /* line 3: R̂_d */
            st->expected[d] = st->dirt_sum[d] / (float)st->samples;
        }
        start_window(st, s->now_ms);
        if (st->expected[HAL_DIRT_FRONT] < cfg->t_neigh) { /* line 2: r_u < T_neigh */
            const hal_dirt_camera_t d = best_direction(st->expected, cfg->switch_margin);
            if (d != HAL_DIRT_FRONT) { /* line 4 */
                start_turn(st, s, d);
                return target_reaching_twist(reach, drive, 0.0f, 0.0f,
                                             fw_wrap_angle(st->target_heading_rad - s->heading_rad));
            }
        }
    }

    const body_twist_t cmd = { .v_mps = cfg->v_mps, .omega_radps = 0.0f }; /* line 6 */
    return cmd;
}

/* The registry's view (bhv.h). */
static void ops_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    neighbourhood_enter(st, ctx->sense);
}

static void ops_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = neighbourhood_step(st, cfg, ctx->reach, ctx->drive, ctx->sense);
}

static void ops_blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    neighbourhood_blocked(st, cfg, ctx->sense);
}

const bhv_ops_t bhv_neighbourhood_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT,
    .enter = ops_enter,
    .step = ops_step,
    .blocked = ops_blocked };
