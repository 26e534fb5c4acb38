/* The stall watch and edge escape (stall_watch.h). */
#include "behaviours/stall_watch.h"

#include "behaviours/collision_avoidance.h"
#include "perception/ir.h"
#include "util/fw_math.h"

stall_watch_config_t stall_watch_default_config(void)
{
    stall_watch_config_t cfg = {
        /* Longer than the longest legitimate stand: a π turn on the spot
         * at Ω_max (4.8 s) and Eq. 3.3's slow last 0.1 rad; shorter than
         * the 8 s turn timeouts plus what follows them. */
        .window_ms = 8000u,
        /* 10 GPS σ (1 cm in the simulator); a fifth of a raster cell. */
        .min_progress_m = 0.1f,
        /* 1.5 s at half V_max: 0.375 m, more than the 0.3 m body radius,
         * so the turn that follows is clear of what stopped the robot. */
        .backoff_ms = 1500u,
        .backoff_v_mps = 0.5f * HAL_V_MAX_MPS,
        /* Nothing straight behind within 0.15 m: the back-off runs without
         * Alg. 4 (which would stop it in the wedge), and a robot backing
         * blindly into a neighbour pushed it into a gap (seen). */
        .backoff_clear_m = 0.15f,
        /* Half V_max: a body radius (0.3 m) off the edge in 1.2 s. */
        .edge_escape_v_mps = 0.5f * HAL_V_MAX_MPS,
        /* R_avoid (Table 4.2): nearer, Alg. 4 slows and turns the robot. */
        .edge_escape_clear_m = 0.46f,
    };
    return cfg;
}

void stall_watch_restart(stall_watch_t *w, const sense_t *s)
{
    w->anchor = s->position;
    w->anchor_ms = s->now_ms;
    w->backing = false;
    w->gap_seen = false;
}

void stall_watch_reset(stall_watch_t *w, const sense_t *s)
{
    stall_watch_restart(w, s);
    w->stalls = 0u;
}

/* Something straight behind (an IR sensor within ±30° of behind) nearer
 * than clear_m. */
static bool blocked_behind(const sense_t *s, float clear_m)
{
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const float off = FW_PI - fw_absf(fw_wrap_angle(hal_ir_bearing_rad(i)));
        if (off <= HAL_IR_SPACING_RAD + IR_SECTOR_EPS_RAD && ir_distance_m(s->ir[i]) < clear_m) {
            return true;
        }
    }
    return false;
}

bool stall_watch_step(stall_watch_t *w, const stall_watch_config_t *cfg, const sense_t *s, body_twist_t *cmd,
                      bool *blocked)
{
    *blocked = false;
    if (w->backing) {
        if ((uint32_t)(s->now_ms - w->backing_start_ms) < cfg->backoff_ms && !blocked_behind(s, cfg->backoff_clear_m)) {
            *cmd = (body_twist_t){ .v_mps = -cfg->backoff_v_mps, .omega_radps = 0.0f };
            return true;
        }
        stall_watch_restart(w, s);
        *blocked = true; /* backed off: the heuristic chooses anew */
        return false;
    }
    w->gap_seen = w->gap_seen || s->gap[HAL_GAP_FRONT] || s->gap[HAL_GAP_BACK];
    const float dx = s->position.x_m - w->anchor.x_m, dy = s->position.y_m - w->anchor.y_m;
    if (dx * dx + dy * dy > cfg->min_progress_m * cfg->min_progress_m) {
        stall_watch_restart(w, s);
        return false;
    }
    if ((uint32_t)(s->now_ms - w->anchor_ms) < cfg->window_ms) {
        return false;
    }
    w->stalls++;
    if (w->gap_seen || blocked_behind(s, cfg->backoff_clear_m)) { /* no reversing near an edge */
        stall_watch_restart(w, s);
        *blocked = true;
        return false;
    }
    w->backing = true;
    w->backing_start_ms = s->now_ms;
    *cmd = (body_twist_t){ .v_mps = -cfg->backoff_v_mps, .omega_radps = 0.0f };
    return true;
}

void stall_watch_edge_escape(const stall_watch_config_t *cfg, const sense_t *s, body_twist_t *cmd)
{
    if (s->gap[HAL_GAP_BACK] && !s->gap[HAL_GAP_FRONT] && cmd->v_mps < cfg->edge_escape_v_mps) {
        const obstacle_t ahead = collision_avoidance_nearest(s->ir, true);
        if (!ahead.seen || ahead.distance_m >= cfg->edge_escape_clear_m) {
            cmd->v_mps = cfg->edge_escape_v_mps; /* off the edge behind */
        }
    }
}
