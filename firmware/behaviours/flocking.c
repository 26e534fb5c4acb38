/* H3 Flocking, §4.3.5.
 *
 * The three rules become one target position per step (the thesis's
 * equations for x', z'; our y is the thesis's z):
 *   - cohesion: x̄ is the mean position of the teammates heard nearby (their
 *     beacons, robot/neighbours.h) that are flocking too;
 *   - alignment: Ō is their mean orientation, taken as the circular mean
 *     atan2(Σ sin o_i, Σ cos o_i), since the arithmetic mean of angles
 *     breaks across ±π; the target sits S ahead of x̄ along Ō;
 *   - separation: R_rep = −D_minobs, D_minobs the unit vector towards the
 *     nearest thing any IR sensor sees (teammates included), when one does.
 * With no teammate nearby, x̄ and Ō are the robot's own position and
 * heading, so it runs straight ahead (and Alg. 4 keeps it off obstacles).
 * The target is reached with Eq. 3.3. */
#include "behaviours/flocking.h"

#include <math.h>

#include "behaviours/collision_avoidance.h"

flocking_config_t flocking_default_config(void)
{
    flocking_config_t cfg = {
        .s_x = 0.5f, /* Table 4.2 */
        .s_z = 0.5f, /* Table 4.2 */
        /* Not in the thesis: ~8 body lengths, well inside radio range, so
         * separate groups flock separately. */
        .flock_radius_m = 5.0f,
    };
    return cfg;
}

void flocking_enter(flocking_state_t *st)
{
    st->teammates = 0u;
    st->target_x_m = 0.0f;
    st->target_y_m = 0.0f;
}

body_twist_t flocking_step(flocking_state_t *st, const flocking_config_t *cfg,
                           const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                           const sense_t *s, const neighbours_t *nbrs, int8_t flocking_id)
{
    const float px = s->position.x_m, py = s->position.y_m;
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
