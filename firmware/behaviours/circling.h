/* H4 Circling (§4.3.4, Alg. 7): a spiral whose radius grows as v rises to
 * V_max and ω decays to 0, then a straight run in a random direction, then
 * the next spiral. */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_CIRCLING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_CIRCLING_H

#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "perception/sense.h"
#include "behaviours/bhv.h"
#include "swarmhh/hal/hal.h"
#include "util/fw_random.h"

typedef struct circling_config {
    float v0_mps;              /* Alg. 7 line 2: v_0 */
    float omega0_radps;        /* Alg. 7 line 2: ω_0 */
    /* Alg. 7 lines 3 and 5 add α_vt and take β_vt off at each control
     * step; here they are rates, applied as α·Δt and β·Δt with Δt the
     * step's length, so the spiral does not depend on the control rate. */
    float alpha_vt_mps2;       /* α_vt per second [m/s²] */
    float beta_vt_radps2;      /* β_vt per second [rad/s²] */
    uint32_t straight_ms;      /* the straight run between spirals */
    float turn_tolerance_rad;  /* the turn to the run's heading is done within this */
    uint32_t turn_timeout_ms;  /* a turn that takes longer is cut short */
} circling_config_t;

typedef enum circling_phase {
    CIRCLING_SPIRAL = 0,       /* Alg. 7 lines 3–6 while ω_vt > 0 */
    CIRCLING_TURN,             /* on the spot to a random heading */
    CIRCLING_STRAIGHT,         /* ω = 0 at V_max for straight_ms */
    CIRCLING_PHASE_COUNT
} circling_phase_t;

typedef struct circling_state {
    circling_phase_t phase;
    float v_vt_mps;            /* v_vt of Alg. 7 */
    float omega_vt_radps;      /* ω_vt of Alg. 7 */
    float target_heading_rad;  /* CIRCLING_TURN: the straight run's world heading */
    uint32_t last_ms;          /* time of the previous step (for Δt) */
    uint32_t phase_start_ms;
    uint32_t spirals;          /* spirals started since enter (for tests) */
} circling_state_t;

circling_config_t circling_default_config(void);

/* Alg. 7 line 2: start a spiral at (v_0, ω_0). */
void circling_enter(circling_state_t *st, const circling_config_t *cfg, const sense_t *s);

/* The robot has made no progress (the dispatch's stall watch, after its
 * back-off): give the spiral up for a turn away, a random heading within
 * ±π/2 of straight back, and a straight run from there. */
void circling_blocked(circling_state_t *st, const diff_drive_config_t *drive, const fw_rng_t *rng,
                      const sense_t *s);

/* One control step: the body twist to command (before avoidance). Draws
 * the straight run's heading through `rng`. */
body_twist_t circling_step(circling_state_t *st, const circling_config_t *cfg,
                           const target_reaching_config_t *reach,
                           const diff_drive_config_t *drive, const fw_rng_t *rng, const sense_t *s);

/* H4 Circling for the registry (heuristic.h). */
extern const bhv_ops_t bhv_circling_ops;

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_CIRCLING_H */
