/* Collision avoidance (§4.3, Alg. 4): scale the commanded twist by the
 * multipliers v_multi and ω_multi computed from the nearest IR reading. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_COLLISION_AVOIDANCE_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_COLLISION_AVOIDANCE_H

#include <stdbool.h>

#include "motion/kinematics.h"
#include "swarmhh/hal/hal.h"

typedef struct collision_avoidance_config {
    float k_rise;        /* K_rise, Table 4.2: 1.0 */
    float k_omega;       /* K_ω, Table 4.2: 10.0 [1/s] */
    float r_avoid_m;     /* R_avoid, Table 4.2: 0.46 m; also the trigger distance */
} collision_avoidance_config_t;

/* The nearest obstacle seen by the IR ring (Alg. 4, lines 1–7). */
typedef struct obstacle {
    bool seen;           /* some sensor reads an obstacle within range */
    float distance_m;    /* d_obs: from the body surface */
    float bearing_rad;   /* θ_obs: sensor bearing, CCW from ahead, in (-π, π] */
} obstacle_t;

collision_avoidance_config_t collision_avoidance_default_config(void);

/* Alg. 4, lines 1–7: arg-min over the IR proximities (hal.h's linear
 * distance model) of the sensors facing the direction of travel: bearings
 * strictly within ±π/2 of ahead when `forward`, of behind otherwise. */
obstacle_t collision_avoidance_nearest(const float proximity[HAL_IR_COUNT], bool forward);

/* The same arg-min over all 12 sensors, whatever the direction of travel
 * (flocking's repulsion from the nearest obstacle, §4.3.5). */
obstacle_t collision_avoidance_nearest_any(const float proximity[HAL_IR_COUNT]);

/* §4.3: v_multi = 1 − exp(−K_rise · d_obs / R_avoid). */
float collision_avoidance_v_multi(const collision_avoidance_config_t *cfg, float d_obs_m);

/* §4.3: ω_multi = K_ω (π/2 − θ) if π > θ > 0, else K_ω (−π/2 − θ), with θ
 * the obstacle bearing measured clockwise (see collision_avoidance.c). */
float collision_avoidance_omega_multi(const collision_avoidance_config_t *cfg, float theta_obs_cw_rad);

/* Alg. 4, lines 8–10: the twist after avoidance. Unchanged when no
 * obstacle is nearer than R_avoid. */
body_twist_t collision_avoidance_apply(const collision_avoidance_config_t *cfg,
                                       const diff_drive_config_t *drive,
                                       const obstacle_t *obstacle, body_twist_t cmd);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_COLLISION_AVOIDANCE_H */
