/* H2 Exploring (§4.3.3, Alg. 6): a random walk at v_exp that keeps straight
 * over dirt and wanders (ω accumulates noise) over clean surface. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H

#include "motion/kinematics.h"
#include "robot/sense.h"
#include "swarmhh/hal/hal.h"

typedef struct exploring_config {
    float v_exp_mps;        /* Alg. 6 line 2: v_exp */
    float t_dirt;           /* Alg. 6 line 4: T_dirt, on the total of the 4 cameras [0, 4] */
    float noise_lo_radps;   /* Alg. 6 line 5: randomNoise(−0.1, 1) */
    float noise_hi_radps;
} exploring_config_t;

typedef struct exploring_state {
    float omega_radps;      /* ω, carried between ticks (line 5 accumulates) */
} exploring_state_t;

exploring_config_t exploring_default_config(void);
void exploring_enter(exploring_state_t *st);
/* One tick of Alg. 6: the body twist to command (before avoidance). */
body_twist_t exploring_step(exploring_state_t *st, const exploring_config_t *cfg,
                            const diff_drive_config_t *drive, const hal_t *hal, const sense_t *s);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H */
