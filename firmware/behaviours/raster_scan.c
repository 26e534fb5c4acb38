/* H5 / H6 Raster Scan, Alg. 8 of §4.3.6.
 *
 * The robot keeps a map of the cells it has visited and, each time it has
 * reached a cell, checks its neighbours in a fixed order (north, south,
 * east, west for H6, "north-south motion"; east, west, north, south for H5)
 * and moves one cell to the first available one. With lanes blocked at
 * their ends this order gives the boustrophedon of Fig. 4.10: up a column
 * until blocked, one cell across, down the next column, and so on.
 *
 * Readings of the thesis made concrete:
 *
 * - Availability (line 7). Read literally, "no obstacle or gap in that
 *   direction OR location has not been visited" makes every free direction
 *   available, visited or not, and north would be taken forever: the robot
 *   would shuttle against the north wall and never sweep. The text's
 *   purpose (a record of visited locations, a raster) needs both: a
 *   direction is available when nothing blocks it AND its neighbouring
 *   cell is not yet visited.
 * - Blocked by an obstacle: an IR sensor looking along the direction (within
 *   sector_half of it) reads nearer than obstacle_clear; while moving, the
 *   same test on the move's direction gives the move up.
 * - Blocked by a gap: the gap sensors only look ahead and behind (Fig.
 *   3.5), so a gap blocks a direction the robot faces (front sensor) or has
 *   behind it (back sensor), within ±π/4. A gap is there for good, so the
 *   neighbouring cell is also marked visited.
 * - Line 11, "move towards a random direction": a direction is drawn from
 *   the HAL's random source among the unblocked ones whose cell is on the
 *   map, and kept from cell to cell while no direction is available, so
 *   the robot crosses visited surface in a straight line to unvisited cells
 *   (O(n) moves rather than a random walk's O(n²)). A direction given up
 *   from a cell is not drawn again from that cell. With every direction
 *   blocked or given up (boxed in by robots at the end of a corridor) the
 *   robot waits, standing, and decides again each step; when the
 *   dispatch's stall watch calls the wait long, every way is tried again.
 * - Moving: one cell at a time to the neighbouring cell's centre with
 *   Eq. 3.3 from GPS and compass; with the target more than
 *   drive_heading off the nose the robot turns on the spot first (Eq. 3.3
 *   alone would reverse to a target behind). A cell is reached within
 *   arrive of its centre, or on passing the centre line inside it. A move
 *   that takes longer than move_timeout (a cell it cannot reach), or meets
 *   an obstacle or a gap on the way, is given up and its cell marked
 *   visited, so no robot waits forever.
 * - Map: RASTER_SCAN_MAP_SIDE² bits centred on where the heuristic was
 *   entered; cells outside it count as visited. The cell under the robot is
 *   marked each step (line 5). */
#include "behaviours/raster_scan.h"
#include "perception/ir.h"

#include <math.h>
#include <string.h>

#include "util/fw_math.h"
#include "util/fw_random.h"

/* Beyond this many cells from the origin a coordinate is clamped before
 * the float → int conversion (any such cell is off the map anyway). */
#define RASTER_SCAN_COORD_LIMIT 1.0e6f

static const float dir_heading_rad[RASTER_SCAN_DIR_COUNT] = {
    [RASTER_SCAN_NORTH] = FW_HALF_PI,
    [RASTER_SCAN_SOUTH] = -FW_HALF_PI,
    [RASTER_SCAN_EAST] = 0.0f,
    [RASTER_SCAN_WEST] = FW_PI,
};
static const int32_t dir_dx[RASTER_SCAN_DIR_COUNT] = { 0, 0, 1, -1 };
static const int32_t dir_dy[RASTER_SCAN_DIR_COUNT] = { 1, -1, 0, 0 };

/* Alg. 8 line 6. */
static const raster_scan_dir_t dir_order[RASTER_SCAN_AXIS_COUNT][RASTER_SCAN_DIR_COUNT] = {
    [RASTER_SCAN_HORIZONTAL] = { RASTER_SCAN_EAST, RASTER_SCAN_WEST, RASTER_SCAN_NORTH, RASTER_SCAN_SOUTH },
    [RASTER_SCAN_VERTICAL] = { RASTER_SCAN_NORTH, RASTER_SCAN_SOUTH, RASTER_SCAN_EAST, RASTER_SCAN_WEST },
};

raster_scan_config_t raster_scan_default_config(void)
{
    raster_scan_config_t cfg = {
        /* The thesis gives no map resolution. Half the 1.0 m cleaning head
         * (§3.2.1: 0.0745 m²/s at V_max with 14.9 % per pass): neighbouring
         * lanes overlap by half, so steering and GPS errors leave no
         * uncleaned seam; a 1.06 m surface of the gaps layout (§3.3) holds
         * two lanes. 64 cells of 0.5 m map 32 m × 32 m around the entry
         * point, the 20 m arenas included from anywhere near their middle. */
        .cell_m = 0.5f,
        /* Less than R_avoid (0.46 m, Table 4.2), where Alg. 4 starts to
         * slow and steer the robot: with 0.46 m a robot between pillars
         * 0.7 m apart (the layouts' narrowest passage) saw every way
         * blocked and stayed for minutes (seen in simulation). Within
         * 0.25 m Alg. 4 has cut v to 42 % and the move ends; farther out
         * the robot drives on through its correction. The three sensors
         * around the direction (±30°) look along it; the ±60° ones would
         * also see a wall beside a lane and, in the gaps layout's 1.06 m
         * strips, block every lane. */
        .obstacle_clear_m = 0.25f,
        .sector_half_rad = HAL_IR_SPACING_RAD, /* π/6: one sensor spacing */
        /* A fifth of a cell: the lanes stay on the cell centres. */
        .arrive_m = 0.1f,
        /* 20°: inside it Eq. 3.3 drives and steers (Ω_max gives a 0.76 m
         * turning radius at V_max), beyond it the robot turns first. */
        .drive_heading_rad = 0.35f,
        /* A π turn at Ω_max (4.8 s) and a 0.5 m move at V_max (1 s), with
         * room for Alg. 4 slowing the robot near others. */
        .move_timeout_ms = 10000u,
    };
    return cfg;
}

raster_scan_dir_t raster_scan_order(raster_scan_axis_t axis, unsigned k)
{
    return dir_order[axis][k % RASTER_SCAN_DIR_COUNT];
}

static bool map_bit(int32_t cx, int32_t cy, uint32_t *byte, uint8_t *mask)
{
    const int32_t ix = cx + RASTER_SCAN_MAP_HALF;
    const int32_t iy = cy + RASTER_SCAN_MAP_HALF;
    if (ix < 0 || iy < 0 || ix >= RASTER_SCAN_MAP_SIDE || iy >= RASTER_SCAN_MAP_SIDE) {
        return false;
    }
    const uint32_t bit = (uint32_t)iy * (uint32_t)RASTER_SCAN_MAP_SIDE + (uint32_t)ix;
    *byte = bit >> 3;
    *mask = (uint8_t)(1u << (bit & 7u));
    return true;
}

static bool on_map(int32_t cx, int32_t cy)
{
    uint32_t byte;
    uint8_t mask;
    return map_bit(cx, cy, &byte, &mask);
}

bool raster_scan_visited(const raster_scan_state_t *st, int32_t cx, int32_t cy)
{
    uint32_t byte;
    uint8_t mask;
    if (!map_bit(cx, cy, &byte, &mask)) {
        return true; /* outside the map counts as visited */
    }
    return (st->visited[byte] & mask) != 0u;
}

void raster_scan_mark(raster_scan_state_t *st, int32_t cx, int32_t cy)
{
    uint32_t byte;
    uint8_t mask;
    if (map_bit(cx, cy, &byte, &mask) && (st->visited[byte] & mask) == 0u) {
        st->visited[byte] = (uint8_t)(st->visited[byte] | mask);
        st->visited_count++;
    }
}

static int32_t cell_coord(float offset_m, float cell_m)
{
    const float c = fw_clampf(offset_m / cell_m, -RASTER_SCAN_COORD_LIMIT, RASTER_SCAN_COORD_LIMIT);
    return (int32_t)floorf(c + 0.5f);
}

void raster_scan_cell_of(const raster_scan_state_t *st, const raster_scan_config_t *cfg,
                         hal_position_t p, int32_t *cx, int32_t *cy)
{
    *cx = cell_coord(p.x_m - st->origin.x_m, cfg->cell_m);
    *cy = cell_coord(p.y_m - st->origin.y_m, cfg->cell_m);
}

void raster_scan_enter(raster_scan_state_t *st, raster_scan_axis_t axis, const sense_t *s)
{
    memset(st, 0, sizeof *st);
    st->axis = axis;
    st->origin = s->position; /* line 1 */
    st->moving = false;
    st->dir = dir_order[axis][0];
}

/* An IR sensor looking along world direction d sees an obstacle nearer
 * than obstacle_clear. */
static bool obstacle_toward(const raster_scan_config_t *cfg, const sense_t *s, raster_scan_dir_t d)
{
    const float bearing = fw_wrap_angle(dir_heading_rad[d] - s->heading_rad);
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        if (fw_absf(fw_wrap_angle(hal_ir_bearing_rad(i) - bearing)) > cfg->sector_half_rad + IR_SECTOR_EPS_RAD) {
            continue;
        }
        const float distance_m = ir_distance_m(s->ir[i]);
        if (distance_m < cfg->obstacle_clear_m) {
            return true;
        }
    }
    return false;
}

/* A gap sensor facing world direction d sees a gap. */
static bool gap_toward(const sense_t *s, raster_scan_dir_t d)
{
    const float off = fw_absf(fw_wrap_angle(dir_heading_rad[d] - s->heading_rad));
    const float quarter = 0.5f * FW_HALF_PI;
    return (off < quarter && s->gap[HAL_GAP_FRONT]) || (off > FW_PI - quarter && s->gap[HAL_GAP_BACK]);
}

static bool blocked(const raster_scan_config_t *cfg, const sense_t *s, raster_scan_dir_t d)
{
    return obstacle_toward(cfg, s, d) || gap_toward(s, d);
}

static void start_move(raster_scan_state_t *st, raster_scan_dir_t d, bool random_run, uint32_t now_ms)
{
    st->moving = true;
    st->dir = d;
    st->target_x = st->cell_x + dir_dx[d];
    st->target_y = st->cell_y + dir_dy[d];
    st->random_run = random_run;
    st->move_start_ms = now_ms;
    st->moves++;
    if (random_run) {
        st->random_moves++;
    }
}

/* Lines 6–14: pick the next move from the robot's cell. */
static void decide(raster_scan_state_t *st, const raster_scan_config_t *cfg, const fw_rng_t *rng,
                   const sense_t *s)
{
    for (unsigned k = 0; k < RASTER_SCAN_DIR_COUNT; ++k) { /* lines 6–9 */
        const raster_scan_dir_t d = dir_order[st->axis][k];
        const int32_t nx = st->cell_x + dir_dx[d], ny = st->cell_y + dir_dy[d];
        if (gap_toward(s, d)) {
            raster_scan_mark(st, nx, ny); /* a gap does not go away */
        }
        if (!raster_scan_visited(st, nx, ny) && !blocked(cfg, s, d)) {
            start_move(st, d, false, s->now_ms); /* line 13: the first of D_i */
            return;
        }
    }

    /* Lines 10–11: D_i is empty. Keep the random direction while it is free. */
    const bool keep = st->random_run && !blocked(cfg, s, st->dir) &&
                      (st->failed & (1u << st->dir)) == 0u &&
                      on_map(st->cell_x + dir_dx[st->dir], st->cell_y + dir_dy[st->dir]);
    if (keep) {
        start_move(st, st->dir, true, s->now_ms);
        return;
    }
    raster_scan_dir_t candidates[RASTER_SCAN_DIR_COUNT];
    unsigned n = 0u;
    for (unsigned pass = 0; pass < 2u && n == 0u; ++pass) {
        /* free and not given up from this cell; first pass on the map only */
        for (unsigned d = 0; d < RASTER_SCAN_DIR_COUNT; ++d) {
            const raster_scan_dir_t dd = (raster_scan_dir_t)d;
            const bool ok = !blocked(cfg, s, dd) && (st->failed & (1u << d)) == 0u &&
                            (pass == 1u || on_map(st->cell_x + dir_dx[d], st->cell_y + dir_dy[d]));
            if (ok) {
                candidates[n++] = dd;
            }
        }
    }
    if (n == 0u) {
        return; /* boxed in: wait */
    }
    unsigned pick = (unsigned)(fw_random_unit(rng) * (float)n);
    if (pick >= n) {
        pick = n - 1u;
    }
    start_move(st, candidates[pick], true, s->now_ms);
}

/* Give the current move up: mark its cell visited, and its direction as
 * failed from the robot's cell, so it is tried neither in order nor at
 * random again from here. Without this, a robot between a pillar and a
 * wall, each just beyond obstacle_clear from the other's side, shuttled
 * between the two for good; so did one between a gap (seen only when
 * facing it) and a wall (both seen in simulation). An obstacle that moves
 * on (a robot, §5.5's moving pillars) costs one cell, which random runs
 * still cross. */
static void give_up(raster_scan_state_t *st)
{
    raster_scan_mark(st, st->target_x, st->target_y);
    st->moving = false;
    st->random_run = false;
    st->failed = (uint8_t)(st->failed | (1u << st->dir));
}

void raster_scan_blocked(raster_scan_state_t *st)
{
    if (st->moving) {
        give_up(st);
    } else {
        st->failed = 0u; /* waited boxed in long enough: try every way again */
    }
}

body_twist_t raster_scan_step(raster_scan_state_t *st, const raster_scan_config_t *cfg,
                              const target_reaching_config_t *reach,
                              const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s)
{
    raster_scan_cell_of(st, cfg, s->position, &st->cell_x, &st->cell_y);
    raster_scan_mark(st, st->cell_x, st->cell_y); /* line 5 */
    if (st->cell_x != st->failed_x || st->cell_y != st->failed_y) {
        st->failed = 0u; /* a new cell: every way is worth a try */
        st->failed_x = st->cell_x;
        st->failed_y = st->cell_y;
    }

    if (st->moving) {
        const float tx = st->origin.x_m + (float)st->target_x * cfg->cell_m;
        const float ty = st->origin.y_m + (float)st->target_y * cfg->cell_m;
        const float dx = tx - s->position.x_m, dy = ty - s->position.y_m;
        const float ahead_m = dx * (float)dir_dx[st->dir] + dy * (float)dir_dy[st->dir];
        const bool in_target = st->cell_x == st->target_x && st->cell_y == st->target_y;
        if (sqrtf(dx * dx + dy * dy) < cfg->arrive_m || (in_target && ahead_m <= 0.0f)) {
            st->moving = false; /* reached */
        } else if (gap_toward(s, st->dir) || obstacle_toward(cfg, s, st->dir) ||
                   (uint32_t)(s->now_ms - st->move_start_ms) >= cfg->move_timeout_ms) {
            give_up(st);
        }
    }
    if (!st->moving) {
        decide(st, cfg, rng, s);
    }
    if (!st->moving) {
        const body_twist_t wait = { .v_mps = 0.0f, .omega_radps = 0.0f };
        return wait;
    }

    /* Eq. 3.3 to the target cell's centre, in the body frame. */
    const float tx = st->origin.x_m + (float)st->target_x * cfg->cell_m;
    const float ty = st->origin.y_m + (float)st->target_y * cfg->cell_m;
    const float dx = tx - s->position.x_m, dy = ty - s->position.y_m;
    const float c = cosf(s->heading_rad), sn = sinf(s->heading_rad);
    const float x_b = c * dx + sn * dy;
    const float y_b = -sn * dx + c * dy;
    body_twist_t cmd = target_reaching_point(reach, drive, x_b, y_b);
    if (fw_absf(atan2f(y_b, x_b)) > cfg->drive_heading_rad) {
        cmd.v_mps = 0.0f; /* turn on the spot first */
    }
    return cmd;
}

/* The registry's view (bhv.h). */
static void ops_enter_h(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    raster_scan_enter(st, RASTER_SCAN_HORIZONTAL, ctx->sense);
}

static void ops_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = raster_scan_step(st, cfg, ctx->reach, ctx->drive, ctx->rng, ctx->sense);
}

static void ops_blocked(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    raster_scan_blocked(st);
}

static void ops_enter_v(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    raster_scan_enter(st, RASTER_SCAN_VERTICAL, ctx->sense);
}

const bhv_ops_t bhv_raster_h_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT,
    .enter = ops_enter_h,
    .step = ops_step,
    .blocked = ops_blocked };
const bhv_ops_t bhv_raster_v_ops = { .flags = BHV_FLAG_STALL_WATCH | BHV_FLAG_TURNS_ON_SPOT,
    .enter = ops_enter_v,
    .step = ops_step,
    .blocked = ops_blocked };
