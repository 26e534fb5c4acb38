/* Collision avoidance, Alg. 4 with the multipliers of §4.3.
 *
 * Three readings of the thesis are made explicit here:
 *
 * 1. θ_obs sign. §4.3 gives ω_multi = K_ω(π/2 − θ_obs) for 0 < θ_obs < π and
 *    K_ω(−π/2 − θ_obs) otherwise. With CCW-positive ω this steers away from
 *    the obstacle, bringing it abeam, only if θ_obs is measured clockwise
 *    (to the right) from the heading — the thesis's Webots frame is y-up,
 *    which flips the sense of rotation. So θ_obs = −(CCW sensor bearing).
 *    An obstacle ahead-right (θ_obs = +30°) then gives ω > 0, a left turn;
 *    one exactly abeam gives ω = 0, so the robot slides along it.
 *
 * 2. How ω_multi applies. Alg. 4 line 10 reads ω ← ω × ω_multi; taken
 *    literally a robot driving straight (ω = 0) would never turn away.
 *    ω_multi has the units of an angular speed (K_ω [1/s] × angle), so it is
 *    added to the behaviour's ω as the avoidance turn, and the sum is
 *    saturated at Ω_max. Line 9 (v ← v × v_multi) is applied as written.
 *
 * 3. Which sensors. Alg. 4 takes the arg-min over all 12 sensors. Taken
 *    literally, v_multi → 0 for a robot touching a wall beside or behind
 *    it, and with the wall abeam ω_multi = 0 too: the robot stops for good
 *    (seen in simulation on the narrow surfaces of the gaps preset). Only
 *    what lies in the direction of travel can be run into, so the arg-min is
 *    over the sensors facing it (bearing strictly within ±π/2).
 *
 * Avoidance acts while the nearest obstacle is closer than R_avoid. */
#include "behaviours/collision_avoidance.h"
#include "perception/ir.h"

#include <math.h>

#include "util/fw_math.h"

collision_avoidance_config_t collision_avoidance_default_config(void)
{
    collision_avoidance_config_t cfg = {
        .k_rise = 1.0f,     /* Table 4.2: K_rise */
        .k_omega = 10.0f,   /* Table 4.2: K_ω */
        .r_avoid_m = 0.46f, /* Table 4.2: R_avoid */
    };
    return cfg;
}

/* Alg. 4, lines 1–7 over the sensors whose bearing lies strictly within
 * `max_off_rad` of `axis` (ahead: 0, behind: π). */
static obstacle_t nearest_within(const float proximity[HAL_IR_COUNT], bool behind, float max_off_rad)
{
    obstacle_t ob = { .seen = false, .distance_m = HAL_IR_RANGE_M, .bearing_rad = 0.0f };
    float best = 0.0f;
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) { /* Alg. 4, lines 1–5 */
        const float bearing = fw_wrap_angle(hal_ir_bearing_rad(i));
        const float off = behind ? FW_PI - fw_absf(bearing) : fw_absf(bearing);
        if (off >= max_off_rad) {
            continue;
        }
        const float p = fw_clampf(proximity[i], 0.0f, 1.0f);
        if (p > best) { /* line 6: arg-min distance is arg-max proximity */
            best = p;
            ob.seen = true;
            ob.distance_m = ir_distance_m(p);
            ob.bearing_rad = bearing;
        }
    }
    return ob;
}

obstacle_t collision_avoidance_nearest(const float proximity[HAL_IR_COUNT], bool forward)
{
    /* beside or behind the direction of travel is left out (reading 3) */
    return nearest_within(proximity, !forward, FW_HALF_PI - IR_SECTOR_EPS_RAD);
}

obstacle_t collision_avoidance_nearest_any(const float proximity[HAL_IR_COUNT])
{
    return nearest_within(proximity, false, FW_PI + 1.0f);
}

float collision_avoidance_v_multi(const collision_avoidance_config_t *cfg, float d_obs_m)
{
    return 1.0f - expf(-cfg->k_rise * d_obs_m / cfg->r_avoid_m);
}

float collision_avoidance_omega_multi(const collision_avoidance_config_t *cfg, float theta_obs_cw_rad)
{
    if (theta_obs_cw_rad > 0.0f && theta_obs_cw_rad < FW_PI) {
        return cfg->k_omega * (FW_HALF_PI - theta_obs_cw_rad);
    }
    return cfg->k_omega * (-FW_HALF_PI - theta_obs_cw_rad);
}

body_twist_t collision_avoidance_apply(const collision_avoidance_config_t *cfg,
                                       const diff_drive_config_t *drive,
                                       const obstacle_t *obstacle, body_twist_t cmd)
{
    if (!obstacle->seen || obstacle->distance_m >= cfg->r_avoid_m) {
        return cmd;
    }
    const float theta_cw = fw_wrap_angle(-obstacle->bearing_rad);
    body_twist_t out = {
        .v_mps = cmd.v_mps * collision_avoidance_v_multi(cfg, obstacle->distance_m),      /* line 9 */
        .omega_radps = cmd.omega_radps + collision_avoidance_omega_multi(cfg, theta_cw), /* line 10 */
    };
    return diff_drive_saturate(drive, out);
}
