/* Differential-drive kinematics (§3.2.1, Eq. 3.1 and 3.2): body twist
 * (v, ω) to wheel angular speeds and back, with the robot's limits. */
#ifndef SWARMHH_FIRMWARE_MOTION_KINEMATICS_H
#define SWARMHH_FIRMWARE_MOTION_KINEMATICS_H

/* The defaults are the robot's facts (swarmhh/hal/robot_facts.h). */
typedef struct diff_drive_config {
    float wheel_base_m;      /* L, Table 3.1: HAL_WHEEL_BASE_M */
    float wheel_radius_m;    /* R, Table 3.1: HAL_WHEEL_RADIUS_M */
    float v_max_mps;         /* V_max, Table 3.1: HAL_V_MAX_MPS */
    float omega_max_radps;   /* Ω_max, Table 3.1: HAL_OMEGA_MAX_RADPS */
} diff_drive_config_t;

/* Body twist: linear speed along the heading [m/s] and yaw rate [rad/s],
 * CCW positive. */
typedef struct body_twist {
    float v_mps;
    float omega_radps;
} body_twist_t;

/* Wheel angular speeds [rad/s]; positive drives the wheel forward. */
typedef struct wheel_speeds {
    float left_radps;
    float right_radps;
} wheel_speeds_t;

diff_drive_config_t diff_drive_default_config(void);

/* Clamp v to [-V_max, V_max] and ω to [-Ω_max, Ω_max]. */
body_twist_t diff_drive_saturate(const diff_drive_config_t *cfg, body_twist_t twist);

/* Eq. 3.1, 3.2: v_right = (2v + ωL) / 2R, v_left = (2v − ωL) / 2R. The
 * twist is used as given (saturate first if it may exceed the limits). */
wheel_speeds_t diff_drive_wheels_from_twist(const diff_drive_config_t *cfg, body_twist_t twist);

/* Inverse of Eq. 3.1, 3.2: v = R (l + r) / 2, ω = R (r − l) / L. */
body_twist_t diff_drive_twist_from_wheels(const diff_drive_config_t *cfg, wheel_speeds_t wheels);

#endif /* SWARMHH_FIRMWARE_MOTION_KINEMATICS_H */
