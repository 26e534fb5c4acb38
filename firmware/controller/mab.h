/* The MAB controller (DESIGN.md's `mab`, §4.2 and §4.4): the robot side of
 * the hyper-heuristic layer. At each interval's end it gives the bandit
 * (hh/hh_bandit) the reward credited to the heuristic that ran and, unless
 * that heuristic is locked (an organism over a gap keeps it, §5.4.2),
 * starts a group decision (hh/hh_decision); every tick it carries the
 * decision's messages over the hyper-heuristic radio channel (received from
 * the HAL, sent through the robot's port: controller/group_radio.h) and
 * answers with the agreed heuristic, held while the running one is locked.
 * The hh layer numbers heuristics 0..k-1 by position in the robot's set;
 * this file maps them to the repository. Its ops are ctrl_mab_ops
 * (controller/controller.h). */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_MAB_H
#define SWARMHH_FIRMWARE_CONTROLLER_MAB_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic.h"
#include "controller/controller_ops.h"
#include "hh/hh_bandit.h"
#include "hh/hh_decision.h"
#include "hh/hh_team.h"

typedef struct ctrl_mab_config {
    hh_bandit_config_t bandit;      /* Eq. 4.1-4.3, Table 4.2 */
    hh_decision_config_t decision;  /* selection, group decision, Eq. 4.6 δ, timeouts */
    /* The bandit's objective is Eq. 3.4's f (m/s: L_t · D_t, D_t a fraction)
     * over this speed. Eq. 4.1 weighs f against the unit-free UCB term M
     * (Eq. 4.2) with Table 4.2's α = 0.99 and γ = 0.9, so the scale of f is a
     * reading of the thesis, not a free choice:
     *  - v3 (the default) and v2, CTRL_MAB_PERCENT_SCALE_MPS: f = L_t · D_t
     *    with D_t as a percentage, Eq. 3.4 as the thesis's figures use it (its team
     *    rewards, e.g. 35.83 per 1 s iteration, §5.5.1, are 14 % of the
     *    ceiling 5 × 0.5 m/s × 100 = 250, as §4.5's ≈ 0.7 of 5 units per
     *    iteration is; no reading in m² fits both chapters). One robot's f
     *    is in [0, 50); measured on `obstacles` inside random group
     *    sequences (SR + voting, 20 seeds), a robot's mean f per interval
     *    is 7.6-8.9 for the three weakest heuristics and 17.7-24.3 for the
     *    best three over intervals 1-9, and 3.2-3.8 against 6.8-9.3 over
     *    intervals 26-50. γ M is 1.9 for a heuristic
     *    tried once after the first nine intervals, 2.5 by interval 50, and
     *    shrinks as a heuristic is used: a bonus that matters against the
     *    weak heuristics' f late in a run and steers among close ones,
     *    while a heuristic used often is ranked by its f.
     *  - v1 HAL_V_MAX_MPS: f over V_max, in [0, 1], the fraction of the
     *    maximum cleaning rate. There γ M ≈ 1 outweighs every f a heuristic
     *    earns (0.01-0.33 on `obstacles`), and the scores stay within ~7 %
     *    of each other over 50 intervals (measured on `obstacles`). */
    float reward_scale_mps;
    /* §5.5.3 compares Q with "the MAB-based online learning ... adjusted
     * to have the same time interval length as the Q-learning
     * hyper-heuristic and the same reward averaging mechanism among
     * cooperating robots". With `teaming` (the spec's `share`), a robot
     * whose heuristic is cooperative joins a team for it by the Q
     * learner's handshake (hh/hh_team.h, the same messages); at an
     * interval's end it broadcasts its f and waits share_window_ms for its
     * teammates', and Eq. 4.1 learns from the average of those that came
     * (its own f when none did). The decision's weight (§4.2.4) stays the
     * robot's own Σ f: sharing changes what the bandit learns, not whose
     * voice counts. Off by default: chapter 4 has no sharing. */
    bool teaming;
    hh_team_config_t team;
    uint32_t share_window_ms;
} ctrl_mab_config_t;

/* Eq. 3.4 with D_t in percent: f = L_t[m/s] · 100 D_t = f_mps / 0.01 m/s. */
#define CTRL_MAB_PERCENT_SCALE_MPS 0.01f

/* The bundles of readings a spec can name (`readings=v1|v2|v3`, robot/
 * controller_spec.h); hh_bandit.h states and justifies each reading. */
typedef enum ctrl_mab_readings {
    CTRL_MAB_READINGS_V1 = 0, /* every run before v2: Eq. 4.3's θ, M stored, ĥ_0 = 1, index ties, f / V_max */
    CTRL_MAB_READINGS_V2,     /* Alg. 3's θ, M at selection, ĥ_0 ~ U[0, f_max), random ties, f in % */
    CTRL_MAB_READINGS_V3,     /* the default: Eq. 4.3's θ, M at selection, every ĥ_0 = 1, random ties, f in % */
    CTRL_MAB_READINGS_COUNT
} ctrl_mab_readings_t;

/* Set cfg's bandit readings, their ucb_every_arm and reward scale to the
 * bundle r (Table 4.2's α, β, γ, θ values are untouched). */
void ctrl_mab_apply_readings(ctrl_mab_config_t *cfg, ctrl_mab_readings_t r);

/* Which bundle cfg holds, ucb_every_arm and the initial scores aside (the
 * spec's ucb= and h0= may override them); CTRL_MAB_READINGS_COUNT if none. */
ctrl_mab_readings_t ctrl_mab_readings_of(const ctrl_mab_config_t *cfg);

typedef struct ctrl_mab {
    hh_bandit_t bandit;
    hh_decision_t decision;
    float weight;                 /* accumulated reward: Σ f of every interval (§4.2.4's weight) */
    bool pending;                 /* an agreed heuristic waits for the running one to unlock */
    bhv_id_t pending_id;
    uint32_t rx_refused;          /* HH frames that were not for this set (the robot counts malformed ones) */
    uint32_t tx_failed;           /* messages the radio queue refused */
    uint32_t decisions;           /* results taken */
    bool leading;                 /* leading a decision, as last reported (ctrl_answer_t.lead_changed) */
    /* Sharing (ctrl_mab_config_t.teaming): */
    hh_team_t team;
    bool waiting;                 /* an interval's f shared, its update waits for teammates' shares */
    uint32_t wait_until_ms;
    int8_t wait_arm;              /* the arm that ran (-1: not in the set) */
    float wait_f;                 /* its own f */
    uint32_t updates;             /* bandit updates made */
    uint32_t team_updates;        /* ... from an average over at least one teammate */
} ctrl_mab_t;

ctrl_mab_config_t ctrl_mab_default_config(void);

extern const ctrl_ops_t ctrl_mab_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_MAB_H */
