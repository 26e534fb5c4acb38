/* H2 Exploring (§4.3.3, Alg. 6): a random walk at v_exp that keeps straight
 * over dirt and wanders (ω accumulates noise) over clean surface. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/sense.h"
#include "behaviours/bhv.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

typedef struct exploring_config {
    float v_exp_mps;        /* Alg. 6 line 2: v_exp */
    float t_dirt;           /* Alg. 6 line 4: T_dirt, on the total of the 4 cameras [0, 4] */
    float noise_lo_radps;   /* Alg. 6 line 5: randomNoise(−0.1, 1) */
    float noise_hi_radps;
    float turn_tolerance_rad;  /* the turn away after a stall is done within this */
    uint32_t turn_timeout_ms;  /* a turn away that takes longer is cut short */
    float blocked_clear_m;     /* a heading with IR (within ±30°) nearer than this is blocked */
    uint32_t gap_memory_ms;    /* a gap seen ahead this recently rules out headings towards it */
    uint8_t turn_draws;        /* headings drawn at most for a free one */
} exploring_config_t;

typedef struct exploring_state {
    float omega_radps;      /* ω, carried between ticks (line 5 accumulates) */
    bool turning;           /* turning away on the spot after a stall */
    float target_heading_rad; /* the turn's world heading */
    uint32_t turn_start_ms;
    bool gap_seen;          /* the front gap sensor has seen a gap ... */
    float gap_heading_rad;  /* ... facing this world heading ... */
    uint32_t gap_seen_ms;   /* ... at this time */
} exploring_state_t;

exploring_config_t exploring_default_config(void);
void exploring_enter(exploring_state_t *st);

/* The robot has made no progress (the dispatch's stall watch, after its
 * back-off): turn on the spot to a new heading, drawn within ±π/2 of
 * straight back, and walk on from there with ω = 0. Up to turn_draws
 * headings are drawn; the first that no IR sensor sees blocked and that is
 * not within π/2 of a gap seen ahead in the last gap_memory_ms is taken,
 * else the last drawn. */
void exploring_blocked(exploring_state_t *st, const exploring_config_t *cfg, const fw_rng_t *rng,
                       const sense_t *s);

/* One tick of Alg. 6: the body twist to command (before avoidance). */
body_twist_t exploring_step(exploring_state_t *st, const exploring_config_t *cfg,
                            const target_reaching_config_t *reach,
                            const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s);

/* H2 Exploring for the registry (heuristic.h). */
extern const bhv_ops_t bhv_exploring_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_EXPLORING_H */
