/* Target reaching (§3.2.1, Fig. 3.4, Eq. 3.3): the body twist that drives
 * the robot to a position given relative to itself. */
#ifndef SWARMHH_FIRMWARE_MOTION_TARGET_REACHING_H
#define SWARMHH_FIRMWARE_MOTION_TARGET_REACHING_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"

typedef struct target_reaching_config {
    float v_multi;               /* V_multi, Table 3.1: 10.0 [1/s] */
    float omega_multi;           /* Ω_multi, Table 3.1: 6.0 [1/s] */
    float d_threshold_m;         /* d_threshold of Eq. 3.3 */
    float theta_threshold_rad;   /* θ_threshold of Eq. 3.3 */
} target_reaching_config_t;

target_reaching_config_t target_reaching_default_config(void);

/* Eq. 3.3. The target is (x_m, y_m) in the robot's body frame (x ahead,
 * y to the left); theta_target_rad is the heading error still to turn
 * (CCW positive). Returns the twist, limited to V_max and Ω_max. */
body_twist_t target_reaching_twist(const target_reaching_config_t *cfg,
                                   const diff_drive_config_t *drive,
                                   float x_m, float y_m, float theta_target_rad);

/* Convenience for go-to-point: the heading error is the bearing of the
 * target itself, θ_target = θ_error = atan2(y, x). */
body_twist_t target_reaching_point(const target_reaching_config_t *cfg,
                                   const diff_drive_config_t *drive,
                                   float x_m, float y_m);

/* An on-the-spot turn to `target_heading_rad` (Eq. 3.3 with no distance to
 * go), begun at start_ms: while the heading is more than tolerance_rad off
 * and timeout_ms has not passed, returns true with the twist in *cmd; then
 * false (the turn is over). Every on-the-spot turn of the heuristics. */
bool target_reaching_turn(const target_reaching_config_t *cfg, const diff_drive_config_t *drive,
                          float heading_rad, float target_heading_rad, float tolerance_rad,
                          uint32_t now_ms, uint32_t start_ms, uint32_t timeout_ms, body_twist_t *cmd);

/* True when both the distance and heading errors are under their thresholds. */
bool target_reached(const target_reaching_config_t *cfg, float x_m, float y_m,
                    float theta_target_rad);

#endif /* SWARMHH_FIRMWARE_MOTION_TARGET_REACHING_H */
