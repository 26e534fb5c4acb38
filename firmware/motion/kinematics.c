/* Differential-drive kinematics, Eq. 3.1 and 3.2 of §3.2.1. */
#include "motion/kinematics.h"

#include "swarmhh/hal/robot_facts.h"
#include "util/fw_math.h"

diff_drive_config_t diff_drive_default_config(void)
{
    diff_drive_config_t cfg = {
        .wheel_base_m = HAL_WHEEL_BASE_M,       /* Table 3.1: L */
        .wheel_radius_m = HAL_WHEEL_RADIUS_M,   /* Table 3.1: R */
        .v_max_mps = HAL_V_MAX_MPS,             /* Table 3.1: V_max */
        .omega_max_radps = HAL_OMEGA_MAX_RADPS, /* Table 3.1: Ω_max */
    };
    return cfg;
}

body_twist_t diff_drive_saturate(const diff_drive_config_t *cfg, body_twist_t twist)
{
    body_twist_t out = {
        .v_mps = fw_clampf(twist.v_mps, -cfg->v_max_mps, cfg->v_max_mps),
        .omega_radps = fw_clampf(twist.omega_radps, -cfg->omega_max_radps, cfg->omega_max_radps),
    };
    return out;
}

wheel_speeds_t diff_drive_wheels_from_twist(const diff_drive_config_t *cfg, body_twist_t twist)
{
    const float two_r = 2.0f * cfg->wheel_radius_m;
    const float turn = twist.omega_radps * cfg->wheel_base_m;
    wheel_speeds_t w = {
        .left_radps = (2.0f * twist.v_mps - turn) / two_r,  /* Eq. 3.2 */
        .right_radps = (2.0f * twist.v_mps + turn) / two_r, /* Eq. 3.1 */
    };
    return w;
}

body_twist_t diff_drive_twist_from_wheels(const diff_drive_config_t *cfg, wheel_speeds_t wheels)
{
    /* Sum and difference of Eq. 3.1 and 3.2. */
    body_twist_t t = {
        .v_mps = cfg->wheel_radius_m * (wheels.left_radps + wheels.right_radps) / 2.0f,
        .omega_radps = cfg->wheel_radius_m * (wheels.right_radps - wheels.left_radps) / cfg->wheel_base_m,
    };
    return t;
}
