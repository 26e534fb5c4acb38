/* The heuristic repository's dispatch: names, ids and the enter/step/exit
 * calls routed to each heuristic's own file; and, around H2–H7, the stall
 * watch and edge escape (heuristic.h) that keep a robot from standing for
 * good where Alg. 4 and 5 alone leave it. */
#include "behaviours/heuristic.h"

#include <string.h>

#include "behaviours/collision_avoidance.h"
#include "util/fw_math.h"

static const char *const bhv_names[BHV_COUNT] = {
    [BHV_BRIDGING_H] = "bridging_h",
    [BHV_SWEEPING] = "sweeping",
    [BHV_EXPLORING] = "exploring",
    [BHV_FLOCKING] = "flocking",
    [BHV_CIRCLING] = "circling",
    [BHV_RASTER_H] = "raster_h",
    [BHV_RASTER_V] = "raster_v",
    [BHV_NEIGHBOURHOOD] = "neighbourhood",
    [BHV_BRIDGING_V] = "bridging_v",
};

bhv_config_t bhv_default_config(void)
{
    bhv_config_t cfg = {
        .exploring = exploring_default_config(),
        .flocking = flocking_default_config(),
        .circling = circling_default_config(),
        .raster_scan = raster_scan_default_config(),
        .neighbourhood = neighbourhood_default_config(),
        .docking = docking_default_config(),
        .line = line_default_config(),
        .bridging = bridging_default_config(),
        .sweeping = sweeping_default_config(),
        .progress = {
            /* Longer than the longest legitimate stand: a π turn on the spot
             * at Ω_max (4.8 s) and Eq. 3.3's slow last 0.1 rad; shorter than
             * the 8 s turn timeouts plus what follows them. */
            .window_ms = 8000u,
            /* 10 GPS σ (1 cm in the simulator); a fifth of a raster cell. */
            .min_progress_m = 0.1f,
            /* 1.5 s at half V_max: 0.375 m, more than the 0.3 m body radius,
             * so the turn that follows is clear of what stopped the robot. */
            .backoff_ms = 1500u,
            .backoff_v_mps = 0.25f,
            /* Nothing straight behind within 0.15 m: the back-off runs without
             * Alg. 4 (which would stop it in the wedge), and a robot backing
             * blindly into a neighbour pushed it into a gap (seen). */
            .backoff_clear_m = 0.15f,
        },
        /* Half V_max: a body radius (0.3 m) off the edge in 1.2 s. */
        .edge_escape_v_mps = 0.25f,
        /* R_avoid (Table 4.2): nearer, Alg. 4 slows and turns the robot. */
        .edge_escape_clear_m = 0.46f,
    };
    return cfg;
}

const char *bhv_name(bhv_id_t id) { return (unsigned)id < BHV_COUNT ? bhv_names[id] : NULL; }

bhv_id_t bhv_from_name(const char *name)
{
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        if (strcmp(bhv_names[i], name) == 0) {
            return (bhv_id_t)i;
        }
    }
    return BHV_COUNT;
}

bool bhv_implemented(bhv_id_t id)
{
    switch (id) {
    case BHV_BRIDGING_H:
    case BHV_SWEEPING:
    case BHV_BRIDGING_V:
    case BHV_EXPLORING:
    case BHV_FLOCKING:
    case BHV_CIRCLING:
    case BHV_RASTER_H:
    case BHV_RASTER_V:
    case BHV_NEIGHBOURHOOD:
        return true;
    default:
        return false;
    }
}

/* The line heuristics: H0, H8 and H1 share the line machinery (line.h). */
static bool is_bridging(bhv_id_t id) { return id == BHV_BRIDGING_H || id == BHV_BRIDGING_V || id == BHV_SWEEPING; }

static bool watches_progress(bhv_id_t id)
{
    return id == BHV_EXPLORING || id == BHV_FLOCKING || id == BHV_CIRCLING || id == BHV_RASTER_H ||
           id == BHV_RASTER_V || id == BHV_NEIGHBOURHOOD;
}

/* Bridging is watched only while it roams alone (search, back-off): a
 * robot docking or in a line stands still for good reasons. */
static bool watched(const bhv_state_t *st)
{
    return watches_progress(st->id) || (is_bridging(st->id) && line_roaming(&st->u.line));
}

static void progress_restart(bhv_progress_t *p, const sense_t *s)
{
    p->anchor = s->position;
    p->anchor_ms = s->now_ms;
    p->backing = false;
    p->gap_seen = false;
}

/* The heuristic chooses anew after a stall. */
static void progress_blocked(bhv_state_t *st, const bhv_ctx_t *ctx)
{
    switch (st->id) {
    case BHV_EXPLORING:
        exploring_blocked(&st->u.exploring, &ctx->cfg->exploring, ctx->hal, ctx->sense);
        break;
    case BHV_FLOCKING:
        flocking_blocked(&st->u.flocking, ctx->hal, ctx->sense);
        break;
    case BHV_CIRCLING:
        circling_blocked(&st->u.circling, ctx->drive, ctx->hal, ctx->sense);
        break;
    case BHV_RASTER_H:
    case BHV_RASTER_V:
        raster_scan_blocked(&st->u.raster_scan);
        break;
    case BHV_NEIGHBOURHOOD:
        neighbourhood_blocked(&st->u.neighbourhood, &ctx->cfg->neighbourhood, ctx->sense);
        break;
    case BHV_BRIDGING_H:
    case BHV_BRIDGING_V:
    case BHV_SWEEPING:
        line_blocked(&st->u.line, ctx);
        break;
    default:
        break;
    }
}

/* Something straight behind (an IR sensor within ±30° of behind) nearer
 * than clear_m. */
static bool blocked_behind(const sense_t *s, float clear_m)
{
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        const float off = FW_PI - fw_absf(fw_wrap_angle(hal_ir_bearing_rad(i)));
        if (off <= HAL_IR_SPACING_RAD + 1e-3f &&
            (1.0f - fw_clampf(s->ir[i], 0.0f, 1.0f)) * HAL_IR_RANGE_M < clear_m) {
            return true;
        }
    }
    return false;
}

/* The stall watch; true while it owns the motors (out->cmd set). */
static bool progress_step(bhv_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    bhv_progress_t *p = &st->progress;
    const bhv_progress_config_t *cfg = &ctx->cfg->progress;
    const sense_t *s = ctx->sense;
    if (p->backing) {
        if ((uint32_t)(s->now_ms - p->backing_start_ms) < cfg->backoff_ms &&
            !blocked_behind(s, cfg->backoff_clear_m)) {
            out->cmd = (body_twist_t){ .v_mps = -cfg->backoff_v_mps, .omega_radps = 0.0f };
            return true;
        }
        progress_restart(p, s);
        progress_blocked(st, ctx); /* backed off: the heuristic chooses anew */
        return false;
    }
    p->gap_seen = p->gap_seen || s->gap[HAL_GAP_FRONT] || s->gap[HAL_GAP_BACK];
    const float dx = s->position.x_m - p->anchor.x_m, dy = s->position.y_m - p->anchor.y_m;
    if (dx * dx + dy * dy > cfg->min_progress_m * cfg->min_progress_m) {
        progress_restart(p, s);
        return false;
    }
    if ((uint32_t)(s->now_ms - p->anchor_ms) < cfg->window_ms) {
        return false;
    }
    p->stalls++;
    if (p->gap_seen || blocked_behind(s, cfg->backoff_clear_m)) { /* no reversing near an edge */
        progress_restart(p, s);
        progress_blocked(st, ctx);
        return false;
    }
    p->backing = true;
    p->backing_start_ms = s->now_ms;
    out->cmd = (body_twist_t){ .v_mps = -cfg->backoff_v_mps, .omega_radps = 0.0f };
    return true;
}

bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_ctx_t *ctx)
{
    if (!bhv_implemented(id)) {
        return false;
    }
    st->id = id;
    progress_restart(&st->progress, ctx->sense);
    st->progress.stalls = 0u;
    switch (id) {
    case BHV_EXPLORING:
        exploring_enter(&st->u.exploring);
        break;
    case BHV_FLOCKING:
        flocking_enter(&st->u.flocking);
        break;
    case BHV_CIRCLING:
        circling_enter(&st->u.circling, &ctx->cfg->circling, ctx->sense);
        break;
    case BHV_RASTER_H:
        raster_scan_enter(&st->u.raster_scan, RASTER_SCAN_HORIZONTAL, ctx->sense);
        break;
    case BHV_RASTER_V:
        raster_scan_enter(&st->u.raster_scan, RASTER_SCAN_VERTICAL, ctx->sense);
        break;
    case BHV_NEIGHBOURHOOD:
        neighbourhood_enter(&st->u.neighbourhood, ctx->sense);
        break;
    case BHV_BRIDGING_H:
        bridging_enter(&st->u.line, LINE_ALONG_X, ctx);
        break;
    case BHV_BRIDGING_V:
        bridging_enter(&st->u.line, LINE_ALONG_Y, ctx);
        break;
    case BHV_SWEEPING:
        sweeping_enter(&st->u.line, ctx);
        break;
    default: /* refused above */
        break;
    }
    return true;
}

void bhv_step(bhv_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->avoid_collisions = true;
    out->avoid_gaps = true;
    out->beacon = st->id == BHV_FLOCKING; /* §4.3.5: teammates average our position */
    out->beacon_state = 0;
    out->send_control = false;
    if (is_bridging(st->id) && !line_roaming(&st->u.line)) {
        progress_restart(&st->progress, ctx->sense); /* the window starts when it roams */
    }
    if (watched(st) && progress_step(st, ctx, out)) {
        /* Alg. 4 would scale the back-off by what touches the robot beside
         * and behind it, i.e. stop it in the wedge it is backing out of;
         * Alg. 5 still guards the back edge. */
        out->avoid_collisions = false;
        return;
    }
    switch (st->id) {
    case BHV_EXPLORING:
        out->cmd = exploring_step(&st->u.exploring, &ctx->cfg->exploring, ctx->reach, ctx->drive,
                                  ctx->hal, ctx->sense);
        break;
    case BHV_FLOCKING:
        out->cmd = flocking_step(&st->u.flocking, &ctx->cfg->flocking, ctx->reach, ctx->drive,
                                 ctx->sense, ctx->neighbours, (int8_t)BHV_FLOCKING);
        break;
    case BHV_CIRCLING:
        out->cmd = circling_step(&st->u.circling, &ctx->cfg->circling, ctx->reach, ctx->drive,
                                 ctx->hal, ctx->sense);
        break;
    case BHV_RASTER_H:
    case BHV_RASTER_V:
        out->cmd = raster_scan_step(&st->u.raster_scan, &ctx->cfg->raster_scan, ctx->reach,
                                    ctx->drive, ctx->hal, ctx->sense);
        break;
    case BHV_NEIGHBOURHOOD:
        out->cmd = neighbourhood_step(&st->u.neighbourhood, &ctx->cfg->neighbourhood,
                                      ctx->reach, ctx->drive, ctx->sense);
        break;
    case BHV_BRIDGING_H:
    case BHV_BRIDGING_V:
    case BHV_SWEEPING:
        line_step(&st->u.line, ctx, out); /* sets the flags too */
        break;
    default: /* not implemented: stand still (bhv_enter refuses these) */
        out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
        break;
    }
    if (watched(st)) {
        const sense_t *s = ctx->sense;
        if (s->gap[HAL_GAP_BACK] && !s->gap[HAL_GAP_FRONT] &&
            out->cmd.v_mps < ctx->cfg->edge_escape_v_mps) {
            const obstacle_t ahead = collision_avoidance_nearest(s->ir, true);
            if (!ahead.seen || ahead.distance_m >= ctx->cfg->edge_escape_clear_m) {
                out->cmd.v_mps = ctx->cfg->edge_escape_v_mps; /* off the edge behind */
            }
        }
    }
    if (watches_progress(st->id)) {
        /* Their turns to a new heading are on the spot (v = 0): a round body
         * turning in place sweeps no new ground, and Alg. 4's ω_multi
         * (K_ω = 10 /s, Table 4.2) would overpower the turn's Ω_max and hold
         * the robot facing a wall or a corner for good. */
        out->avoid_collisions = out->cmd.v_mps != 0.0f;
    }
}

void bhv_exit(bhv_state_t *st, const bhv_ctx_t *ctx)
{
    switch (st->id) {
    case BHV_BRIDGING_H:
    case BHV_BRIDGING_V:
    case BHV_SWEEPING:
        line_exit(&st->u.line, ctx); /* gripper released, LED off */
        break;
    default:
        /* No heuristic may leave the robot attached to a partner. */
        if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
            hal_gripper_disconnect(ctx->hal);
        }
        break;
    }
}

bool bhv_locked(const bhv_state_t *st)
{
    switch (st->id) {
    case BHV_BRIDGING_H:
    case BHV_BRIDGING_V:
    case BHV_SWEEPING: /* never crosses: its head comes apart at a gap */
        return line_locked(&st->u.line); /* §5.4.2 condition 8 */
    default:
        return false;
    }
}
