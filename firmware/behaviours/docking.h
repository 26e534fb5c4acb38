/* Docking and the LED handshake (§4.3.1, §5.4.2 rules 5–7): the shared
 * primitives every self-assembling heuristic calls (DESIGN.md invariant 2).
 *
 * A docking robot is given its partner's position and the heading it must
 * dock at (its gripper faces the partner). It goes to an approach point
 * short of the docking point with Eq. 3.3, turns on the spot to the docking
 * heading, then creeps straight at the partner and closes the gripper the
 * moment the gripper camera sees the partner's LED green, and only then
 * (rule 7). A partner whose LED is not green is waited for, standing. Every
 * phase is bounded by one timeout, and an approach that stops getting
 * nearer fails sooner: nobody waits forever for a partner that fell, left
 * or was removed, or behind a pillar.
 *
 * LED: green means "docked, open for connection" (rule 6), red "not
 * docked", off "not assembling". */
#ifndef SWARMHH_FIRMWARE_BEHAVIOURS_DOCKING_H
#define SWARMHH_FIRMWARE_BEHAVIOURS_DOCKING_H

#include <stdbool.h>
#include <stdint.h>

#include "motion/kinematics.h"
#include "motion/target_reaching.h"
#include "behaviours/bhv.h"
#include "perception/sense.h"
#include "swarmhh/hal/hal.h"

typedef struct docking_config {
    float d_dock_m;            /* d_dock of §5.4.2 rule 5: centre spacing in a line */
    float approach_extra_m;    /* the approach point lies this much farther out */
    float approach_tol_m;      /* the approach point is reached within this */
    float align_tol_rad;       /* the docking heading is reached within this */
    float creep_v_mps;         /* the last stretch, straight at the partner */
    float creep_min_m;         /* closer than this to the partner without a connection: failed */
    uint32_t timeout_ms;       /* the whole attempt */
    float progress_m;          /* approaching: this much nearer ... */
    uint32_t stuck_ms;         /* ... at least this often, or failed */
} docking_config_t;

typedef enum docking_phase {
    DOCKING_APPROACH = 0,      /* Eq. 3.3 to the approach point */
    DOCKING_ALIGN,             /* on the spot to the docking heading */
    DOCKING_CREEP,             /* straight at the partner, connect on green */
    DOCKING_DONE,              /* connected */
    DOCKING_FAILED,            /* timed out, or at the partner without a connection */
    DOCKING_PHASE_COUNT
} docking_phase_t;

typedef struct docking {
    docking_phase_t phase;
    uint32_t start_ms;
    float partner_x_m, partner_y_m;  /* where the partner is (updated by the caller) */
    float heading_rad;               /* the docking heading: towards the partner */
    uint32_t waits;                  /* ticks spent standing before a non-green partner */
    float best_m;                    /* nearest to the approach point so far */
    uint32_t best_ms;                /* when it got that near */
    bool hold;                       /* the partner is not there yet: stand aligned at the
                                      * approach point instead of creeping (caller's choice) */
} docking_t;

docking_config_t docking_default_config(void);

/* Begin an attempt to dock to the partner at (x, y), facing heading_rad. */
void docking_start(docking_t *d, const sense_t *s, float partner_x_m, float partner_y_m,
                   float heading_rad);

/* The partner's latest position and the docking heading (it may still be
 * turning); the phase is kept. */
void docking_retarget(docking_t *d, float partner_x_m, float partner_y_m, float heading_rad);

/* One tick: the twist to command; *gripper = BHV_GRIPPER_CONNECT when the
 * camera sees green while creeping (then the phase is DOCKING_DONE: a
 * refused connect shows in the next snapshot as an open gripper). Returns
 * the phase after the tick. */
docking_phase_t docking_step(docking_t *d, const docking_config_t *cfg,
                             const target_reaching_config_t *reach,
                             const diff_drive_config_t *drive, const sense_t *s,
                             body_twist_t *cmd, bhv_gripper_cmd_t *gripper);

/* Close to other robots without Alg. 4 (whose ω_multi would keep a robot
 * from turning to a point beside a wall or a line): at most v_cap_mps, and
 * stopped (still turning) by anything within clear_m ahead in the
 * direction of travel (±60°) — slow, and never pushing: a robot pushed at
 * an edge falls. */
body_twist_t docking_gentle(const sense_t *s, body_twist_t cmd, float v_cap_mps, float clear_m);

/* Distance [m] from the robot to the attempt's approach point. */
float docking_to_approach_m(const docking_t *d, const docking_config_t *cfg, const sense_t *s);

/* The handshake colour: green once docked (open for connection), red while
 * not (§5.4.2 rule 6). */
void docking_signal(bhv_output_t *out, bool docked);

/* Let go of any partner and turn the LED off (every assembling heuristic's
 * exit). */
void docking_release(bhv_output_t *out, const sense_t *s);

/* Turn on the spot towards heading_rad with Eq. 3.3; true once within
 * tol_rad (then the twist is zero). */
bool docking_turn_to(const target_reaching_config_t *reach, const diff_drive_config_t *drive,
                     const sense_t *s, float heading_rad, float tol_rad, body_twist_t *cmd);

#endif /* SWARMHH_FIRMWARE_BEHAVIOURS_DOCKING_H */
