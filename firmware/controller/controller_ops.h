/* The interface every controller implements (the seam's ops table and what
 * it passes), apart from the list of controllers (controller/controller.h),
 * so a controller's files include this and their own header only. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_OPS_H
#define SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_OPS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "behaviours/heuristic.h"
#include "behaviours/heuristic_set.h"
#include "hh/hh_bandit.h"
#include "perception/neighbours.h"
#include "perception/sense.h"
#include "swarmhh/hal/hal.h"
#include "swarmhh/proto/frame.h"

struct ctrl_mab_config;
struct ctrl_q_config;

/* The robot's radio as a controller uses it on the hyper-heuristic channel.
 * send: the robot frames the message with its id and its next frame
 * counter and queues it. Returns HAL_OK, or why it was not queued
 * (HAL_ERR_FULL: dropped; HAL_ERR_INVALID: the codec refused it).
 * receive: the next frame waiting that passed the robot's checks (the
 * codec's, and with a swarm key the MAC and the replay window, before the
 * payload is read: docs/security.md), decoded into *hdr and *msg; false
 * when none is left. Frames refused on the way are the robot's to count,
 * so every controller hears only what the robot verified. */
typedef struct ctrl_radio {
    void *owner;
    hal_status_t (*send)(void *owner, proto_type_t type, const proto_msg_t *msg);
    bool (*receive)(void *owner, proto_frame_header_t *hdr, proto_msg_t *msg);
} ctrl_radio_t;

/* Memory the platform gives a controller that needs more than its state in
 * ctrl_t (the Q table: hh/hh_qtable.h). Empty (NULL, 0) when none is given;
 * a controller that needs it is then not valid. */
typedef struct ctrl_storage {
    float *values;
    size_t values_len;            /* elements of values */
    uint16_t *counts;
    size_t counts_len;            /* elements of counts */
    uint32_t *model;              /* the DQN controllers' model buffers (controller/dqn_learner.h) */
    size_t model_words;           /* elements of model */
} ctrl_storage_t;

/* What a controller is given on every call: the HAL (random source, robot
 * id; never its radio queues), the radio port, its
 * part of robot_config_t (views of the robot's fields of those names), and
 * what the robot perceives this tick (the learners' state, Table 5.1). */
typedef struct ctrl_env {
    const hal_t *hal;
    ctrl_radio_t radio;
    bhv_id_t heuristic;           /* FIXED: the heuristic run */
    const bhv_set_t *set;         /* RANDOM, MAB, Q: the heuristics chosen among */
    const struct ctrl_mab_config *mab; /* MAB: Table 4.2, selection, decision (controller/mab.h) */
    const struct ctrl_q_config *q;     /* Q, Q_ACTIONS: Table 5.2, teaming, advising (controller/q.h) */
    const sense_t *sense;         /* this tick's snapshot */
    const neighbours_t *neighbours;
    bool organism;                /* the running heuristic has the robot in a line (bhv_organism) */
    bool engaged;                 /* ... is committed to a crossing (bhv_engaged; Q holds it) */
    uint32_t gap_age_ms;          /* since a gap sensor last saw a gap (UINT32_MAX: never) */
    ctrl_storage_t storage;       /* Q, Q_ACTIONS: the table's memory */
} ctrl_env_t;

/* A group decision as this robot saw it end, for the robot's telemetry
 * (swarmhh_telemetry_group_decision_t): the agreed heuristic, the method
 * (hh_decide_t), how the robot came to it (ROLE_*), the proposals made,
 * the time from its start to agreement and whose decision it was. */
typedef struct ctrl_decision {
    bhv_id_t heuristic;
    uint8_t method;
    uint8_t role;
    uint16_t rounds;
    uint32_t consensus_ms;
    uint16_t leader_id;
} ctrl_decision_t;

/* One learning iteration as a learning controller (q, q:actions) saw it,
 * for the robot's telemetry (swarmhh_telemetry_q_iteration_t). */
typedef struct ctrl_iteration {
    uint32_t iteration;           /* 0 for the first update */
    uint16_t state;               /* s: the state the heuristic ran from */
    uint16_t next_state;          /* s' */
    bool actions;                 /* heuristic and chosen are action indices (behaviours/action.h) */
    uint8_t heuristic;            /* h that ran, its set index (or the action that ran) */
    uint8_t chosen;               /* the next heuristic, its set index (or the next action) */
    float r_u;                    /* local reward */
    float r;                      /* reward learnt from (r_a or r_u) */
    uint8_t team;                 /* teammates whose share was averaged */
    uint8_t members;              /* team members when the iteration ended */
    bool asked;                   /* advice requested for s' */
    uint8_t answers;              /* advice answers received */
    bool advised;                 /* the choice was made over the answers */
    uint8_t given;                /* advice answers this robot gave since its last iteration */
    bool locked;                  /* the running heuristic was kept: held (no update) */
    uint16_t stretch;             /* iterations the update's r averaged (1; n ending a held stretch; 0 held) */
    bool capped;                  /* the hold's cap ended the stretch */
    float epsilon;                /* ε after the update */
} ctrl_iteration_t;

/* One bandit update of a MAB controller with sharing (ctrl_mab_config_t.
 * teaming), for the robot's telemetry (mab_update_t). */
typedef struct ctrl_update {
    uint32_t interval;            /* 0 for the first update */
    uint8_t heuristic;            /* the heuristic that ran, its set index */
    float f;                      /* its own reward */
    float r;                      /* what Eq. 4.1 learnt from: the team average, or f */
    uint8_t team;                 /* teammates whose share was averaged */
    uint8_t members;              /* team members at the update */
} ctrl_update_t;

/* A controller's answer at a tick or an interval's end. A controller over
 * actions (q:actions) runs the action primitive (BHV_ACTION, from init and
 * in every `next`) and names the action it drives in `action`: at its
 * first step and at every iteration's end; the robot hands the last one
 * named to the primitive every tick (bhv_ctx_t.action). */
typedef struct ctrl_answer {
    bool apply;                 /* run `next` now (a no-op if it runs already) */
    bhv_id_t next;
    bool act;                   /* drive `action` from now (an action_id_t of behaviours/action.h) */
    uint8_t action;
    bool decided;               /* a group decision ended: report `decision` */
    ctrl_decision_t decision;
    bool lead_changed;          /* this robot began (leading) or stopped leading a group decision */
    bool leading;
    bool iterated;              /* a learning iteration ended: report `iteration` */
    ctrl_iteration_t iteration;
    bool updated;               /* a sharing MAB's bandit update: report `update` */
    ctrl_update_t update;
    /* A DQN controller learnt from the iteration (stretch > 0): report it
     * as a transition for the host trainer too (proto dqn_transition_t),
     * with the sequence of the model it acted with (0: none yet). */
    bool transition;
    uint32_t model_sequence;
} ctrl_answer_t;

/* What a controller has done since init, for a console or a test. */
typedef struct ctrl_counters {
    uint32_t decisions;         /* heuristics chosen at decision points (not the first) */
    uint32_t rx_refused;        /* hyper-heuristic frames not for this set (the robot counts malformed ones) */
    uint32_t tx_failed;         /* messages the radio did not queue */
} ctrl_counters_t;

/* One controller. Every member is set; the seam checks nothing per call.
 * `state` is the controller's own member of ctrl_t's union (its ctrl_NAME_t),
 * as a Zephyr driver gets its data: the controller casts it back. */
typedef struct ctrl_ops {
    const char *name;           /* as the controller spec spells it */
    /* The learner's own iteration [ms] (the Q learners' 1 s, §5.5.1), which
     * a run uses as its reward interval unless told otherwise; 0: the
     * robot's default T (Table 4.2's 40 s). */
    uint32_t iteration_ms;
    /* The learner's state counts the robots within reach (Eq. 5.1's nr,
     * Table 5.1's neighbour bits): every robot running it beacons its
     * position at the robot's beacon period, whatever heuristic runs (a
     * heuristic's own beacons, when it sends them, are those). */
    bool beacons;
    /* Whether env's configuration can run (its heuristics implemented, its
     * set within BHV_SET_MAX and the bandit's arms). No HAL call. */
    bool (*valid)(const ctrl_env_t *env);
    /* Fresh state; returns the first heuristic. May draw random numbers. */
    bhv_id_t (*init)(void *state, const ctrl_env_t *env);
    /* One tick, before the heuristic runs; `locked`: the running heuristic
     * must not be switched now (an organism over a gap, §5.4.2). */
    void (*step)(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out);
    /* An interval ended in which `ran` was running at its end and is
     * credited with f [m/s] (Eq. 3.4, robot/reward.h's credit). */
    void (*interval_end)(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                         uint32_t now_ms, ctrl_answer_t *out);
    ctrl_counters_t (*counters)(const void *state);
} ctrl_ops_t;

/* For the controllers: a set a learner can choose among (1..BHV_SET_MAX
 * heuristics, no more than the bandit's arms, each implemented and no
 * primitive). */
static inline bool ctrl_set_valid(const bhv_set_t *set)
{
    if (set->count == 0u || set->count > BHV_SET_MAX || set->count > HH_BANDIT_ARMS_MAX) {
        return false;
    }
    for (uint8_t i = 0; i < set->count; ++i) {
        if (!bhv_heuristic(set->ids[i])) {
            return false;
        }
    }
    return true;
}

#endif /* SWARMHH_FIRMWARE_CONTROLLER_CONTROLLER_OPS_H */
