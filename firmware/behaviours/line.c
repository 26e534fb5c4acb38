/* The line machinery (line.h): rules 1–7 of §5.4.2 over the beacons of
 * nearby robots of the same heuristic, the docking primitive, and what
 * every connected member does whatever its heuristic's motion. */
#include "behaviours/line.h"

#include <math.h>

#include "util/fw_math.h"
#include "util/fw_random.h"

line_config_t line_default_config(void)
{
    line_config_t cfg = {
        /* Not in the thesis ("nearby"): the IR range is 0.53 m and the radio's
         * 200 m (Table 4.1); 4 m takes in a start area of five robots (its
         * radius is 1.4 m) and leaves apart groups at opposite walls of the
         * 8 m surface. */
        .group_radius_m = 4.0f,
        .expected_group = 0u, /* §5.4: the group size is not known */
        /* A head waits for the first member at most this long in all (one
         * and a half docking attempts), then gives up and roams: with the
         * 20 s of a blocked approach (docking.c), no robot stands for two
         * minutes on end (the watchdog's window, test_behaviours.cpp). */
        .head_timeout_ms = 90000u,
        /* Long enough for the rest to finish assembling without it. */
        .backoff_ms = 60000u,
        /* A member standing in a line this long gives up: the line waits
         * for robots docking (60 s each at most, docking.c), so this is a
         * fault's bound, under the watchdog's 2 min (test_behaviours.cpp). */
        .stand_timeout_ms = 110000u,
        /* Each state's own timer restarts when the state changes: a head
         * waiting alone, then with a member docked, stood 140 s in a corner
         * (seen, sweeping on gaps_obstacles, seed 2). So standing on one spot
         * (within a body radius) is bounded too, across states, by the
         * head's own bound: the robot then has half a minute of the
         * watchdog's 2 min to roam off (from a corner it took 20 s). */
        .stand_spot_ms = 90000u,
        .stand_moved_m = 0.3f,
        /* Alg. 4 guards the approach until this near the approach point:
         * two and a half body lengths, past the members already in line. */
        .free_approach_m = 1.5f,
        /* There, at most 0.15 m/s, and stopped by anything within 0.05 m
         * ahead (±60°): it turns, and waits, but does not push. */
        .near_v_mps = 0.15f,
        .near_clear_m = 0.05f,
        /* Steering for a point 1 m down the track: a gentle correction, the
         * line's own length is 3 m for five robots. */
        .lookahead_m = 1.0f,
        .docking = docking_default_config(),
        .roam = exploring_default_config(),
    };
    /* Searching at half V_max: Alg. 6 at V_max in the gaps layout's
     * 1.06 m corridors pushed robots over the edge (Exploring: 9 falls in
     * 30 min, tests/sil/test_behaviours.cpp). */
    cfg.roam.v_exp_mps = 0.5f * HAL_V_MAX_MPS;
    return cfg;
}

bool line_fsm_connected(int8_t fsm)
{
    return fsm == LINE_HEAD_READY || fsm == LINE_DOCKED || fsm == LINE_MOVE_FWD ||
           fsm == LINE_MOVE_BACK || fsm == LINE_CROSS_FWD || fsm == LINE_CROSS_BACK;
}

bool line_organism(const line_state_t *st)
{
    return st->holding || st->fsm == LINE_DOCKED || line_fsm_moving((int8_t)st->fsm);
}

float line_axis_heading_rad(line_axis_t axis)
{
    return axis == LINE_ALONG_X ? FW_PI : -0.5f * FW_PI; /* facing the head: −x or −y */
}

/* Rules 1–3 compare the coordinate along the axis. */
static float along(line_axis_t axis, float x, float y) { return axis == LINE_ALONG_X ? x : y; }

/* Distance from the head's end: the head has the least (rule 1, bridging:
 * the least coordinate; a sweeping line travelling +axis: the greatest). */
static float key(const line_state_t *st, float x, float y) { return -st->dir * along(st->axis, x, y); }

/* a nearer the head than b (ties by id, so every robot agrees). */
static bool before(const line_state_t *st, float ax, float ay, uint16_t aid, float bx, float by, uint16_t bid)
{
    const float ca = key(st, ax, ay), cb = key(st, bx, by);
    return ca < cb || (ca == cb && aid < bid);
}

float line_heading_rad(const line_state_t *st)
{
    const float h = line_axis_heading_rad(st->axis);
    return st->dir < 0.0f ? h : fw_wrap_angle(h + FW_PI);
}

int8_t line_beacon_state(line_fsm_t fsm, bool dir_positive, bool gap_now)
{
    const unsigned byte = ((unsigned)fsm & LINE_BEACON_FSM_MASK) | (dir_positive ? LINE_BEACON_DIR_BIT : 0u) |
                          (gap_now ? LINE_BEACON_GAP_BIT : 0u);
    return byte > 127u ? (int8_t)((int)byte - 256) : (int8_t)byte;
}

/* The FSM state in a neighbour's beacon. */
static int8_t fsm_of(const neighbour_t *n) { return line_beacon_fsm(n->state); }

bool line_group_complete(const line_config_t *cfg, const line_view_t *g)
{
    return g->undocked == 0u || (cfg->expected_group > 0u && (uint32_t)g->connected + 1u >= cfg->expected_group);
}

/* A neighbour running our heuristic, near enough to group with. */
static bool groupmate(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, const neighbour_t *n)
{
    const float dx = n->x_m - ctx->sense->position.x_m, dy = n->y_m - ctx->sense->position.y_m;
    const float r = cfg->group_radius_m;
    return n->heuristic == st->heuristic && fsm_of(n) != (int8_t)LINE_BACKOFF &&
           fsm_of(n) != (int8_t)LINE_SPLIT &&
           dx * dx + dy * dy <= r * r;
}

static const neighbour_t *find(const neighbours_t *t, uint16_t id)
{
    for (uint8_t i = 0; i < t->count; ++i) {
        if (t->n[i].id == id) {
            return &t->n[i];
        }
    }
    return NULL;
}

const neighbour_t *line_mate(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                             uint16_t id)
{
    const neighbour_t *n = find(ctx->neighbours, id);
    return n != NULL && groupmate(st, cfg, ctx, n) ? n : NULL;
}

/* The robot one spacing ahead of us (the one we hold) still bridges, by
 * its beacon. */
static bool ahead_is_mate(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx)
{
    const sense_t *s = ctx->sense;
    const float d = cfg->docking.d_dock_m;
    const float ax = s->position.x_m + d * cosf(s->heading_rad), ay = s->position.y_m + d * sinf(s->heading_rad);
    const float tol = 0.5f * d; /* beacons lag a period: 6 cm at 0.25 m/s */
    for (uint8_t i = 0; i < ctx->neighbours->count; ++i) {
        const neighbour_t *n = &ctx->neighbours->n[i];
        const float dx = n->x_m - ax, dy = n->y_m - ay;
        if (dx * dx + dy * dy <= tol * tol) {
            return n->heuristic == st->heuristic && line_fsm_connected(fsm_of(n));
        }
    }
    return false;
}

/* Our own line's members on one side of us (`side` −1: towards the head,
 * +1: away from it): connected groupmates on our track, each about one
 * spacing from the last, outwards from us. Another line's members nearby
 * (group_radius_m) are not ours unless they stand in our train. */
static uint8_t chain(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, float side)
{
    const sense_t *s = ctx->sense;
    const neighbours_t *t = ctx->neighbours;
    const float spacing = cfg->docking.d_dock_m;
    const float side_me = st->axis == LINE_ALONG_X ? s->position.y_m : s->position.x_m;
    float at = key(st, s->position.x_m, s->position.y_m);
    uint8_t count = 0u;
    bool found = true;
    while (found && count < t->count) { /* each step takes one more member: bounded */
        found = false;
        for (uint8_t i = 0; i < t->count && !found; ++i) {
            const neighbour_t *n = &t->n[i];
            if (!groupmate(st, cfg, ctx, n) || !line_fsm_connected(fsm_of(n))) {
                continue;
            }
            const float d_along = side * (key(st, n->x_m, n->y_m) - at);
            const float d_side = (st->axis == LINE_ALONG_X ? n->y_m : n->x_m) - side_me;
            if (d_along > 0.5f * spacing && d_along < 1.5f * spacing && fw_absf(d_side) < 0.5f * spacing) {
                at = key(st, n->x_m, n->y_m);
                count++;
                found = true;
            }
        }
    }
    return count;
}

static line_view_t look(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx)
{
    const sense_t *s = ctx->sense;
    const uint16_t me = ctx->robot_id;
    const float px = s->position.x_m, py = s->position.y_m;
    const float spacing = cfg->docking.d_dock_m;
    line_view_t g = { 0u, 0u, false, false, -1, NULL, NULL, false, 1u, false, 0u, 0u, 0.0f };
    const neighbours_t *t = ctx->neighbours;
    for (uint8_t i = 0; i < t->count; ++i) {
        const neighbour_t *n = &t->n[i];
        if (!groupmate(st, cfg, ctx, n)) {
            continue;
        }
        if (line_fsm_connected(fsm_of(n))) {
            g.connected++;
            g.crossing = g.crossing || line_fsm_crossing(fsm_of(n));
            g.gap_seen = g.gap_seen || line_beacon_gap(n->state);
            if (line_fsm_moving(fsm_of(n))) {
                g.moving_fsm = fsm_of(n);
            }
            g.dir = line_beacon_dir_positive(n->state) ? 1.0f : -1.0f;
            if (g.end == NULL || before(st, g.end->x_m, g.end->y_m, g.end->id, n->x_m, n->y_m, n->id)) {
                g.end = n;
            }
            /* Behind us: past us along the axis by about one spacing, on our line. */
            const float d_along = key(st, n->x_m, n->y_m) - key(st, px, py);
            const float d_side = st->axis == LINE_ALONG_X ? n->y_m - py : n->x_m - px;
            if (d_along > 0.5f * spacing && d_along < 1.5f * spacing && fw_absf(d_side) < 0.5f * spacing) {
                g.behind_me = true;
            }
        } else {
            g.undocked++;
            if (g.head == NULL || before(st, n->x_m, n->y_m, n->id, g.head->x_m, g.head->y_m, g.head->id)) {
                g.head = n;
            }
        }
    }
    g.ahead = chain(st, cfg, ctx, -1.0f);
    g.behind = chain(st, cfg, ctx, 1.0f);
    /* Without a line the head is the undocked robot least along the axis
     * (rule 1), which may be us. */
    if (g.end == NULL && g.undocked > 0u &&
        (g.head == NULL || before(st, px, py, me, g.head->x_m, g.head->y_m, g.head->id))) {
        g.self_is_head = true;
    }
    /* Rule 5: our rank among the undocked robots behind the line's end (or
     * behind the head, who is not ranked). */
    for (uint8_t i = 0; i < t->count; ++i) {
        const neighbour_t *n = &t->n[i];
        if (!groupmate(st, cfg, ctx, n) || line_fsm_connected(fsm_of(n)) || (g.end == NULL && n == g.head)) {
            continue;
        }
        if (before(st, n->x_m, n->y_m, n->id, px, py, me)) {
            g.rank++;
        }
    }
    return g;
}

static void enter(line_state_t *st, line_fsm_t fsm, const sense_t *s)
{
    if (line_fsm_moving((int8_t)fsm) && !line_fsm_moving((int8_t)st->fsm)) {
        /* The line's track: our lateral coordinate as the organism sets off. */
        st->lateral_m = st->axis == LINE_ALONG_X ? s->position.y_m : s->position.x_m;
    }
    st->fsm = fsm;
    st->since_ms = s->now_ms;
}

void line_set_fsm(line_state_t *st, line_fsm_t fsm, const sense_t *s) { enter(st, fsm, s); }

void line_set_motion(line_state_t *st, line_fsm_t moving) { st->fsm = moving; }

/* Alg. 6's straight runs with Alg. 4 and 5 (Fig. 5.7, conditions 1, 2). */
static void roam(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = exploring_step(&st->roam, &cfg->roam, ctx->reach, ctx->drive, ctx->rng, ctx->sense);
    out->avoid_collisions = true;
    out->avoid_gaps = true;
    bhv_out_led(out, st->fsm == LINE_BACKOFF ? HAL_LED_OFF : HAL_LED_RED);
}

/* Start (or re-aim) docking behind the line's end, or behind the head. */
static void aim(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, const line_view_t *g)
{
    const neighbour_t *ref = g->end != NULL ? g->end : g->head;
    const float spacing = cfg->docking.d_dock_m;
    const float heading = line_heading_rad(st);
    /* The robot ahead of us: rank − 1 spacings behind the reference, on its
     * line (rule 5: x_h + r_i · d_dock with the line's end for the head). */
    const float k = -st->dir * (float)(g->rank - 1u) * spacing;
    const float qx = st->axis == LINE_ALONG_X ? ref->x_m + k : ref->x_m;
    const float qy = st->axis == LINE_ALONG_X ? ref->y_m : ref->y_m + k;
    if (st->fsm != LINE_DOCKING) {
        enter(st, LINE_DOCKING, ctx->sense);
        docking_start(&st->dock, ctx->sense, qx, qy, heading);
    } else {
        if (g->rank < st->rank) {
            st->dock.start_ms = ctx->sense->now_ms; /* the line grew: a fresh wait */
        }
        docking_retarget(&st->dock, qx, qy, heading);
    }
    st->rank = g->rank;
    st->partner_id = g->rank == 1u ? ref->id : 0u;
    /* Only the first in rank may close in; the others hold at their
     * approach point until the line reaches them. */
    st->dock.hold = g->rank != 1u;
}

/* Standing in one spot (head, docked) longer than any wait may last. */
static bool stood_too_long(const line_state_t *st, const line_config_t *cfg, const sense_t *s)
{
    return (uint32_t)(s->now_ms - st->stand_since_ms) >= cfg->stand_spot_ms;
}

static void give_up(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
        out->gripper = BHV_GRIPPER_RELEASE;
    }
    st->gave_up++;
    st->head_ms = 0u;
    st->partner_id = 0u;
    st->holding = false;
    enter(st, LINE_BACKOFF, ctx->sense);
}

void line_enter(line_state_t *st, line_axis_t axis, float dir, const bhv_ctx_t *ctx)
{
    st->axis = axis;
    st->heuristic = ctx->heuristic;
    st->dir = dir;
    st->fsm = LINE_SEARCH;
    st->since_ms = ctx->sense->now_ms;
    st->last_gap_ms = 0u;
    st->last_reverse_ms = ctx->sense->now_ms;
    st->lateral_m = 0.0f;
    st->head_ms = 0u;
    st->last_step_ms = ctx->sense->now_ms;
    st->stand_at = ctx->sense->position;
    st->stand_since_ms = ctx->sense->now_ms;
    st->rank = 1u;
    st->partner_id = 0u;
    st->holding = false;
    docking_start(&st->dock, ctx->sense, 0.0f, 0.0f, 0.0f);
    exploring_enter(&st->roam);
    st->moves_sent = 0u;
    st->reversals = 0u;
    st->crossings = 0u;
    st->gave_up = 0u;
    st->gaps_refused = 0u;
    for (int k = 0; k < (int)HAL_GAP_COUNT; ++k) {
        st->gap_depth_m[k] = 0.0f;
        st->gap_base_m[k] = 0.0f;
        st->gap_onset[k] = (hal_position_t){ 0.0f, 0.0f };
        st->gap_prev[k] = false;
    }
    st->gap_tracked = false;
    st->last_v_mps = 0.0f;
}

line_free_result_t line_free_step(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                                  const line_view_t *g, bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    out->avoid_collisions = false;
    out->avoid_gaps = true;
    if (st->fsm == LINE_BACKOFF) {
        if ((uint32_t)(s->now_ms - st->since_ms) >= cfg->backoff_ms) {
            enter(st, LINE_SEARCH, s);
        }
        roam(st, cfg, ctx, out);
        return LINE_FREE_DONE;
    }
    if (g->end == NULL && g->undocked == 0u) { /* nobody to line up with */
        enter(st, LINE_SEARCH, s);
        roam(st, cfg, ctx, out);
        return LINE_FREE_DONE;
    }
    if (g->end != NULL && g->moving_fsm >= 0) { /* a line on the move: wait for it to stop */
        if (st->fsm != LINE_SEARCH) {
            enter(st, LINE_SEARCH, s);
        }
        roam(st, cfg, ctx, out);
        return LINE_FREE_DONE;
    }
    if (g->end == NULL && g->self_is_head) { /* rule 4 */
        if (st->head_ms >= cfg->head_timeout_ms || stood_too_long(st, cfg, s)) {
            give_up(st, ctx, out); /* head too long, nobody docked */
            roam(st, cfg, ctx, out);
            return LINE_FREE_DONE;
        }
        if (st->fsm != LINE_HEAD) {
            enter(st, LINE_HEAD, s);
        }
        bhv_out_led(out, HAL_LED_RED);
        return LINE_FREE_HEAD;
    }
    if (st->fsm == LINE_DOCKING && (s->gap[HAL_GAP_FRONT] || s->gap[HAL_GAP_BACK])) {
        /* The connection point lies over or beyond a gap: no robot on its
         * own may go there (seen: horizontal lines on the gaps preset's
         * 1.06 m surfaces put every member past the first behind a gap, and
         * Eq. 3.3 pulled robots in against Alg. 5). */
        give_up(st, ctx, out);
        roam(st, cfg, ctx, out);
        return LINE_FREE_DONE;
    }
    aim(st, cfg, ctx, g);
    docking_signal(out, false);
    const docking_phase_t ph = docking_step(&st->dock, &cfg->docking, ctx->reach, ctx->drive, s, &out->cmd,
                                            &out->gripper);
    if (ph == DOCKING_DONE) {
        st->holding = true;
        enter(st, LINE_DOCKED, s);
        docking_signal(out, true); /* rule 6 */
        return LINE_FREE_DOCKING;
    }
    if (ph == DOCKING_FAILED) {
        give_up(st, ctx, out);
        roam(st, cfg, ctx, out);
        return LINE_FREE_DOCKING;
    }
    /* Alg. 4 and 5 on the way; the last metre, the turn and the creep are
     * left to Eq. 3.3: Alg. 4's ω_multi (K_ω = 10 /s) would keep a robot
     * beside a wall or its line from turning to a point beside it (seen:
     * 45 s circling 0.13 m from the approach point). */
    const bool near = docking_to_approach_m(&st->dock, &cfg->docking, s) <= cfg->free_approach_m;
    out->avoid_collisions = ph == DOCKING_APPROACH && !near;
    if (ph == DOCKING_APPROACH && near) {
        /* Without Alg. 4, slowly, and never pushing (seen: robots pushed
         * over an edge by an approach at V_max). */
        out->cmd = docking_gentle(s, out->cmd, cfg->near_v_mps, cfg->near_clear_m);
    }
    out->avoid_gaps = true;
    return LINE_FREE_DOCKING;
}

void line_head_turn(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    if (docking_turn_to(ctx->reach, ctx->drive, s, line_heading_rad(st), cfg->docking.align_tol_rad, &out->cmd)) {
        enter(st, LINE_HEAD_READY, s);
        docking_signal(out, true);
    }
}

/* Every member steers for a point lookahead_m down the line where it was
 * when the organism first moved (its lateral coordinate then): they steer
 * alike, so the welds are not wrenched, and a line does not drift sideways
 * off its surface (seen: 0.4 m in 3 min holding the heading alone, the
 * members' headings differing by their docking errors). */
body_twist_t line_track_twist(const line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                              bool backward, float v_mps)
{
    const sense_t *s = ctx->sense;
    /* Along the members' heading is along −dir · axis. */
    const float travel = (backward ? 1.0f : -1.0f) * -st->dir;
    const float la = along(st->axis, s->position.x_m, s->position.y_m) + travel * cfg->lookahead_m;
    const float tx = st->axis == LINE_ALONG_X ? la : st->lateral_m;
    const float ty = st->axis == LINE_ALONG_X ? st->lateral_m : la;
    float want = atan2f(ty - s->position.y_m, tx - s->position.x_m);
    if (backward) {
        want = fw_wrap_angle(want + FW_PI);
    }
    const float err = fw_wrap_angle(want - s->heading_rad);
    const body_twist_t turn = target_reaching_twist(ctx->reach, ctx->drive, 0.0f, 0.0f, err);
    return (body_twist_t){ .v_mps = (backward ? -1.0f : 1.0f) * v_mps, .omega_radps = turn.omega_radps };
}

/* Connected states: what every line does — let go of a partner that left,
 * end waits that last too long; then the heuristic's own motion follows. */
bool line_connected_step(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx,
                         const line_view_t *g, bhv_output_t *out)
{
    const sense_t *s = ctx->sense;
    out->avoid_collisions = false; /* the IR sees our own members */
    out->avoid_gaps = false;       /* a line crosses gaps, or comes apart at them */
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };

    /* The robot we hold left the heuristic or the line (its beacon says so,
     * or stops) or the run (the gripper is found open): let go; we head
     * what is behind us, or search again if nothing is. Over a gap we hold
     * on whatever its beacon says: letting go there drops someone. */
    if (st->holding && (s->gripper != HAL_GRIPPER_CONNECTED ||
                        (!line_fsm_crossing((int8_t)st->fsm) && !ahead_is_mate(st, cfg, ctx)))) {
        if (s->gripper == HAL_GRIPPER_CONNECTED) {
            out->gripper = BHV_GRIPPER_RELEASE;
        }
        st->holding = false;
        st->partner_id = 0u;
        enter(st, g->behind_me ? LINE_HEAD_READY : LINE_SEARCH, s);
        if (st->fsm == LINE_SEARCH) {
            return false;
        }
    }
    if (!st->holding && !g->behind_me && !line_fsm_crossing((int8_t)st->fsm) &&
        (line_fsm_moving((int8_t)st->fsm) || st->fsm == LINE_DOCKED)) {
        enter(st, LINE_SEARCH, s); /* a line of one */
        return false;
    }
    /* Standing in a line too long: whatever it waits for is not coming
     * (every wait has an end). */
    const bool standing = st->fsm == LINE_DOCKED || st->fsm == LINE_HEAD_READY;
    if ((standing && stood_too_long(st, cfg, s)) ||
        ((st->fsm == LINE_DOCKED || (st->fsm == LINE_HEAD_READY && g->behind_me)) &&
         (uint32_t)(s->now_ms - st->since_ms) >= cfg->stand_timeout_ms)) {
        give_up(st, ctx, out);
        return false;
    }
    if (st->fsm == LINE_HEAD_READY && !st->holding && !g->behind_me) { /* a head nobody has docked to yet */
        if (g->undocked == 0u) {
            enter(st, LINE_SEARCH, s);
            return false;
        }
        if (st->head_ms >= cfg->head_timeout_ms) {
            give_up(st, ctx, out);
            return false;
        }
    }
    return true;
}

static float maxf(float a, float b) { return a > b ? a : b; }

/* Each gap sensor's travel over the gap it sees (line_gap_depth_m): the
 * front one goes deeper moving forward, the back one moving backward. Two
 * measures, the larger kept: the travel commanded (no noise; overstates by
 * the drive's lag), and the GPS displacement along the heading since the
 * sensor first saw the gap (σ 1.4 cm) — what the robot did move. The
 * commanded travel alone understates when a line's ends disagree: for a
 * tick at each reversal one end drives back while the other still drives
 * on (seen: 2.5 m gaps, a pair trapped between a gap and a robot ahead,
 * reversing every 2 s, its count drifted 0.1 m under the truth until both
 * fell). Adding the commanded travel only one way instead made lines that
 * turned inside a gap count it twice (pairs refused 0.67 m gaps under
 * radio loss). */
static void track_gaps(line_state_t *st, const sense_t *s, uint32_t dt_ms)
{
    const float hx = cosf(s->heading_rad), hy = sinf(s->heading_rad);
    for (int k = 0; k < (int)HAL_GAP_COUNT; ++k) {
        const float ahead = k == (int)HAL_GAP_FRONT ? 1.0f : -1.0f;
        const float travel_m = ahead * st->last_v_mps * (float)dt_ms * 1e-3f;
        float *depth = &st->gap_depth_m[k];
        if (!s->gap[k]) {
            *depth = 0.0f;
            st->gap_prev[k] = false;
            continue;
        }
        if (!st->gap_tracked || !st->gap_prev[k]) {
            /* Not seen going in: the most it can be with the robot's centre
             * on a surface; seen: the edge passed within the last tick. */
            st->gap_base_m[k] = st->gap_tracked ? 0.0f : maxf(*depth, HAL_GAP_SENSOR_OFFSET_M);
            *depth = st->gap_tracked ? maxf(0.0f, travel_m) : st->gap_base_m[k];
            st->gap_onset[k] = s->position;
        } else {
            *depth = maxf(0.0f, *depth + travel_m);
        }
        const float moved_m = ahead * ((s->position.x_m - st->gap_onset[k].x_m) * hx +
                                       (s->position.y_m - st->gap_onset[k].y_m) * hy);
        *depth = maxf(*depth, st->gap_base_m[k] + moved_m);
        st->gap_prev[k] = true;
    }
}

float line_gap_depth_m(const line_state_t *st, bool backward)
{
    return st->gap_depth_m[backward ? HAL_GAP_BACK : HAL_GAP_FRONT];
}

line_view_t line_begin(line_state_t *st, const line_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->beacon = true; /* §5.4.2: heuristic and location, continuously */
    const line_view_t g = look(st, cfg, ctx);
    /* Standing: the spot and time the robot stopped moving, roaming or
     * docking, across the states since (stood_too_long). */
    const sense_t *s = ctx->sense;
    const float mx = s->position.x_m - st->stand_at.x_m, my = s->position.y_m - st->stand_at.y_m;
    if (line_fsm_moving((int8_t)st->fsm) || st->fsm == LINE_BACKOFF || st->fsm == LINE_DOCKING ||
        mx * mx + my * my > cfg->stand_moved_m * cfg->stand_moved_m) {
        st->stand_at = s->position;
        st->stand_since_ms = s->now_ms;
    }
    const uint32_t dt = (uint32_t)(ctx->sense->now_ms - st->last_step_ms);
    st->last_step_ms = ctx->sense->now_ms;
    track_gaps(st, ctx->sense, dt);
    /* Time as a head nobody has docked to, across the head's flips to
     * search and back while the others come and go (seen: a head at a
     * wall, turning on the spot for 6 min as dockers gave up in turn). */
    if (g.behind_me || st->holding) {
        st->head_ms = 0u;
    } else if (st->fsm == LINE_HEAD || st->fsm == LINE_HEAD_READY) {
        st->head_ms += dt;
    }
    return g;
}

void line_end(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    /* In a line the twist commanded is the one driven (Alg. 4 and 5 are
     * off); alone, Alg. 5 may change it, so nothing is tracked. */
    st->gap_tracked = line_fsm_connected((int8_t)st->fsm);
    st->last_v_mps = st->gap_tracked ? out->cmd.v_mps : 0.0f;
    /* My gap sensor sees a gap now: a member's own reading, never its
     * crossing state, so crossing ends when nobody sees a gap. */
    const bool gap_now = ctx->sense->gap[HAL_GAP_FRONT] || ctx->sense->gap[HAL_GAP_BACK];
    out->beacon_state = line_beacon_state(st->fsm, st->dir > 0.0f, gap_now);
}

void line_exit(line_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    (void)st;
    docking_release(out, ctx->sense);
}

bool line_locked(const line_state_t *st) { return line_fsm_crossing((int8_t)st->fsm); }

bool line_engaged(const line_state_t *st)
{
    return line_locked(st) || (!line_roaming(st) && st->crossings == 0u);
}

bool line_roaming(const line_state_t *st)
{
    return st->fsm == LINE_SEARCH || st->fsm == LINE_BACKOFF;
}

void line_blocked(line_state_t *st, const bhv_ctx_t *ctx)
{
    /* Wedged while roaming: Alg. 6 starts again turning hard, either way. */
    const float w = ctx->drive->omega_max_radps;
    st->roam.omega_radps = (fw_random_u32(ctx->rng) & 1u) != 0u ? w : -w;
}
