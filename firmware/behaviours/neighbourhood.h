/* H7 Neighbourhood Search (§4.3.7, Alg. 9): keep going while the surface
 * ahead is dirty; when it is not, turn towards the dirt camera that sees
 * the most dirt. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_NEIGHBOURHOOD_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_NEIGHBOURHOOD_H

#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/sense.h"
#include "behaviours/bhv.h"
#include "swarmhh/hal/hal.h"

typedef struct neighbourhood_config {
    float v_mps;               /* speed of the straight runs */
    float t_neigh;             /* Alg. 9 line 2: T_neigh, on r_u = R̂_front [0, 1] */
    uint32_t check_period_ms;  /* §4.3.7 "periodically checks": R̂_d is the mean over this */
    float switch_margin;       /* another camera must beat R̂_front by this to turn */
    float turn_tolerance_rad;  /* a turn to the new direction is done within this */
    float blocked_clear_m;     /* a camera's direction with IR nearer than this is blocked */
    uint32_t turn_timeout_ms;  /* a turn that takes longer is cut short */
} neighbourhood_config_t;

typedef enum neighbourhood_phase {
    NEIGHBOURHOOD_MOVE = 0,    /* straight ahead, d_i = d_{i-1} (line 6) */
    NEIGHBOURHOOD_TURN,        /* turning on the spot to d_i = argmax R̂_d (line 4) */
    NEIGHBOURHOOD_PHASE_COUNT
} neighbourhood_phase_t;

typedef struct neighbourhood_state {
    neighbourhood_phase_t phase;
    float dirt_sum[HAL_DIRT_COUNT]; /* Σ of each camera's readings in the window */
    uint32_t samples;               /* readings in the window */
    uint32_t window_start_ms;
    float expected[HAL_DIRT_COUNT]; /* R̂_d of the last check (line 3) */
    float target_heading_rad;       /* NEIGHBOURHOOD_TURN: the new direction's world heading */
    uint32_t turn_start_ms;
    uint32_t turns;                 /* turns started since enter (for tests) */
} neighbourhood_state_t;

neighbourhood_config_t neighbourhood_default_config(void);
void neighbourhood_enter(neighbourhood_state_t *st, const sense_t *s);

/* Body bearing [rad] of dirt camera `cam`, CCW from ahead (front 0, left
 * π/2, back π, right −π/2). */
float neighbourhood_camera_bearing_rad(hal_dirt_camera_t cam);

/* The robot has made no progress (the dispatch's stall watch, after its
 * back-off): turn to the dirtiest of the back, left and right cameras as
 * they read now, the back on a tie (the way out of a corner), leaving out
 * the directions an IR sensor (within ±30°) sees blocked nearer than
 * blocked_clear and, with the back gap sensor over a gap, the back. */
void neighbourhood_blocked(neighbourhood_state_t *st, const neighbourhood_config_t *cfg,
                           const sense_t *s);

/* One control step: the body twist to command (before avoidance). */
body_twist_t neighbourhood_step(neighbourhood_state_t *st, const neighbourhood_config_t *cfg,
                                const target_reaching_config_t *reach,
                                const diff_drive_config_t *drive, const sense_t *s);

/* H7 Neighbourhood Search for the registry (heuristic.h). */
extern const bhv_ops_t bhv_neighbourhood_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_NEIGHBOURHOOD_H */
