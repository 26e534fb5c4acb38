/* Target reaching, Eq. 3.3 of §3.2.1 (Fig. 3.4).
 *
 * Eq. 3.3 is written for a non-negative θ_target; the robot must turn both
 * ways, so the angular case is applied to |θ_target| and the sign restored.
 * Likewise a target behind the robot gives d_forward < 0 and the equation's
 * middle case then reverses the robot; that is kept, limited to −V_max. */
#include "motion/target_reaching.h"

#include <math.h>

#include "util/fw_math.h"

target_reaching_config_t target_reaching_default_config(void)
{
    target_reaching_config_t cfg = {
        .v_multi = 10.0f,               /* Table 3.1: V_multi */
        .omega_multi = 6.0f,            /* Table 3.1: Ω_multi */
        /* The thesis gives no values for the thresholds. 2 cm is within the
         * docking tolerance a gripper needs; 0.02 rad (1.1°) stops a turn
         * well inside what the compass resolves. */
        .d_threshold_m = 0.02f,
        .theta_threshold_rad = 0.02f,
    };
    return cfg;
}

body_twist_t target_reaching_twist(const target_reaching_config_t *cfg,
                                   const diff_drive_config_t *drive,
                                   float x_m, float y_m, float theta_target_rad)
{
    const float d_error = sqrtf(x_m * x_m + y_m * y_m);
    const float theta_error = atan2f(y_m, x_m);
    const float d_forward = d_error * cosf(theta_error);

    body_twist_t out = { .v_mps = 0.0f, .omega_radps = 0.0f };
    if (d_error >= cfg->d_threshold_m) {
        const float v = d_forward * cfg->v_multi;
        out.v_mps = v >= drive->v_max_mps ? drive->v_max_mps : fw_clampf(v, -drive->v_max_mps, v);
    }

    const float theta_abs = fw_absf(theta_target_rad);
    if (theta_abs >= cfg->theta_threshold_rad) {
        const float w = theta_abs * cfg->omega_multi;
        const float w_abs = w >= drive->omega_max_radps ? drive->omega_max_radps : w;
        out.omega_radps = theta_target_rad < 0.0f ? -w_abs : w_abs;
    }
    return out;
}

body_twist_t target_reaching_point(const target_reaching_config_t *cfg,
                                   const diff_drive_config_t *drive,
                                   float x_m, float y_m)
{
    return target_reaching_twist(cfg, drive, x_m, y_m, atan2f(y_m, x_m));
}

bool target_reached(const target_reaching_config_t *cfg, float x_m, float y_m,
                    float theta_target_rad)
{
    return sqrtf(x_m * x_m + y_m * y_m) < cfg->d_threshold_m &&
           fw_absf(theta_target_rad) < cfg->theta_threshold_rad;
}

bool target_reaching_turn(const target_reaching_config_t *cfg, const diff_drive_config_t *drive,
                          float heading_rad, float target_heading_rad, float tolerance_rad,
                          uint32_t now_ms, uint32_t start_ms, uint32_t timeout_ms, body_twist_t *cmd)
{
    const float error = fw_wrap_angle(target_heading_rad - heading_rad);
    const bool timed_out = (uint32_t)(now_ms - start_ms) >= timeout_ms; /* wrap-safe */
    if (fw_absf(error) <= tolerance_rad || timed_out) {
        return false;
    }
    *cmd = target_reaching_twist(cfg, drive, 0.0f, 0.0f, error);
    return true;
}
