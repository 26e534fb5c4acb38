/* The MAB controller (DESIGN.md's `mab`, §4.2 and §4.4): the robot side of
 * the hyper-heuristic layer. At each interval's end it gives the bandit
 * (hh/hh_bandit) the interval's reward for the heuristic that ran and starts
 * a group decision (hh/hh_decision); every tick it carries the decision's
 * messages over the hyper-heuristic radio channel and hands back the agreed
 * heuristic. The hh layer numbers heuristics 0..k-1 by position in the
 * robot's set; this file maps them to the repository. */
#ifndef SWARMHH_FIRMWARE_ROBOT_CONTROLLER_MAB_H
#define SWARMHH_FIRMWARE_ROBOT_CONTROLLER_MAB_H

#include <stdbool.h>
#include <stdint.h>

#include "behaviours/heuristic_set.h"
#include "hh/hh_bandit.h"
#include "hh/hh_decision.h"
#include "swarmhh/hal/hal.h"

typedef struct ctrl_mab_config {
    hh_bandit_config_t bandit;      /* Eq. 4.1-4.3, Table 4.2 */
    hh_decision_config_t decision;  /* selection, group decision, Eq. 4.6 δ, timeouts */
    /* The bandit's objective is Eq. 3.4's f over this speed: the fraction
     * of the maximum cleaning rate achieved (V_max on fully dirty ground,
     * Table 3.1), in [0, 1]. Eq. 4.1 weighs f against the unit-free UCB term
     * M (Eq. 4.2) with Table 4.2's α and γ; with f in m/s (≤ 0.5) M would
     * drown it. */
    float reward_scale_mps;
} ctrl_mab_config_t;

typedef struct ctrl_mab {
    hh_bandit_t bandit;
    hh_decision_t decision;
    float weight;                 /* accumulated reward: Σ f of every interval (§4.2.4's weight) */
    bool pending;                 /* an agreed heuristic waits for the running one to unlock */
    bhv_id_t pending_id;
    uint32_t rx_refused;          /* HH frames that were not for this set (or malformed) */
    uint32_t tx_failed;           /* messages the radio queue refused */
    uint32_t decisions;           /* results taken */
} ctrl_mab_t;

ctrl_mab_config_t ctrl_mab_default_config(void);

/* Fresh scores over `set`'s heuristics (§4.4.2: all the same); returns the
 * first heuristic, chosen by the selection method (§4.2.1). */
bhv_id_t ctrl_mab_init(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set);

/* An interval ended in which `ran` was applied and earned f [m/s] (Eq. 3.4):
 * update its score (Eq. 4.1-4.3) and, unless `locked` (an organism over a
 * gap keeps its heuristic, §5.4.2), start a group decision. */
void ctrl_mab_interval_end(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set,
                           bhv_id_t ran, float f_mps, bool locked, uint32_t now_ms);

/* One tick: inbound hyper-heuristic frames, the decision's timers, outbound
 * frames (sequence numbers from *tx_sequence). Returns true with *next when
 * an agreed heuristic is to be applied now; one agreed while `locked` waits
 * until the heuristic unlocks. */
bool ctrl_mab_step(ctrl_mab_t *c, const ctrl_mab_config_t *cfg, const hal_t *hal, const bhv_set_t *set,
                   bool locked, uint32_t now_ms, uint16_t *tx_sequence, bhv_id_t *next);

#endif /* SWARMHH_FIRMWARE_ROBOT_CONTROLLER_MAB_H */
