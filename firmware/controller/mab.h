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

extern const ctrl_ops_t ctrl_mab_ops;

#endif /* SWARMHH_FIRMWARE_CONTROLLER_MAB_H */
