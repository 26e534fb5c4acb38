/* The robot's side of chapter 6's deep Q-learning, shared by the DQN
 * controllers over heuristics (controller/dqn.h) and over actions
 * (controller/dqn_actions.h): the int8 network it acts with, the model
 * blobs a host trainer sends it, and Table 5.2's ε-greedy choice. The
 * robot never trains: it reports each learning step as a transition
 * (s, h or a, r, s', stretch; proto dqn_transition_t, which the robot emits
 * from its controller's answer) and a trainer on a host (tools/train/: in
 * process in the simulator) answers with new blobs on the HAL's model
 * channel (hal_ops_t.model_receive).
 *
 *   Model channel. A blob (firmware/nn/nn_blob.h) arrives as proto
 *   model_chunk_t messages of one sequence, in offset order, for this
 *   robot's id. They are reassembled in a buffer of the platform's; the
 *   whole blob is offered to the model holder (nn_model_offer: copied into
 *   the staging buffer and validated there: size, version, shape, CRC,
 *   identity), and a staged blob becomes the acting model at the start of
 *   the controller's next step (nn_model_commit), so a tick's inference
 *   never sees a half-written network. A chunk that does not decode, is
 *   for another robot, or does not continue the blob being assembled (a
 *   gap, another sequence or size) is refused and counted, and the partial
 *   blob is dropped (counted); a first chunk (offset 0) always starts a new
 *   blob. A rejected blob is counted by status (nn_model_t.rejected_by)
 *   and the robot keeps acting on its previous model (DESIGN.md 10).
 *
 *   Choice (Alg. 13, 14 line 5-9 and Table 5.2 as chapter 5 reads it,
 *   hh/hh_qtable.h): from one random word, u < ε explores (a uniformly
 *   random index), else the argmax of the int8 network's outputs for the
 *   state's 13 bits (input code 127 for a set bit: the quantiser's s_x =
 *   1/127); equal largest outputs (int8 outputs tie where the float
 *   network's differ by less than a quantisation step) are broken
 *   uniformly at random by the word's second half (hh_qtable_explores's
 *   index word, unused when the choice is greedy), as Q's ties are. Before
 *   the first model is committed every choice is uniformly random (counted
 *   in random_choices): a robot with no network explores (the simulator's
 *   trainers can send the untrained network at the start instead:
 *   --dqn-initial network, docs/dqn.md).
 *
 *   ε. Table 6.1's "ε 0.5 decaying as Table 5.2": the Q controller's
 *   schedule (ctrl_q_config_t.table's ε0, rate, period and reading,
 *   hh_qtable_epsilon_after), one step per iteration learnt from, so a
 *   held stretch of n iterations counts n as it does for the Q table.
 *
 * Storage (no heap): CTRL_DQN_STORAGE_WORDS words of the platform's
 * (ctrl_storage_t.model): the two model buffers, the reassembly buffer
 * (CTRL_DQN_BLOB_MAX bytes each) and the identity's text. */
#ifndef SWARMHH_FIRMWARE_CONTROLLER_DQN_LEARNER_H
#define SWARMHH_FIRMWARE_CONTROLLER_DQN_LEARNER_H

#include <stdbool.h>
#include <stdint.h>

#include "controller/controller_ops.h"
#include "nn_model.h"

/* [bytes] The largest blob a robot takes: Fig. 6.1's network per channel
 * is 16 300 B for 8 outputs with a 32-byte set text, 16 396 B for the 14
 * action bins; 20 KiB leaves room for a set of 16 and its text. */
#define CTRL_DQN_BLOB_MAX 20480u
#define CTRL_DQN_TEXT_MAX 512u          /* the identity's text, NUL included (NN_BLOB_TARGET_MAX) */
#define CTRL_DQN_OUTPUTS_MAX 16u        /* a network's outputs: the transition's CHOICES_MAX */
#define CTRL_DQN_STORAGE_WORDS ((3u * CTRL_DQN_BLOB_MAX + CTRL_DQN_TEXT_MAX) / 4u)

typedef struct ctrl_dqn_counters {
    uint32_t chunks;              /* model chunks accepted into a blob */
    uint32_t chunks_refused;      /* chunks refused (undecodable, another robot's, out of order, too large) */
    uint32_t blobs_dropped;       /* partial blobs dropped by a refused or new first chunk */
    uint32_t blobs_offered;       /* whole blobs offered to the model holder */
    uint32_t random_choices;      /* choices made with no model yet (every one random) */
    uint32_t greedy_choices;      /* choices made by the network */
} ctrl_dqn_counters_t;

typedef struct ctrl_dqn_learner {
    nn_model_t model;             /* the acting and staging blobs (nn/nn_model.h) */
    uint8_t *assembly;            /* the reassembly buffer, CTRL_DQN_BLOB_MAX bytes */
    uint16_t self;                /* chunks for this id only */
    uint8_t k;                    /* outputs: the set's size or the action bins */
    int32_t rx_sequence;          /* the blob being assembled ... */
    int32_t rx_total;
    int32_t rx_next;              /* ... the next offset expected (0: none in progress) */
    float epsilon;                /* ε for the next choice */
    uint32_t iterations;          /* iterations learnt from (ε's schedule) */
    ctrl_dqn_counters_t counters;
} ctrl_dqn_learner_t;

/* Whether env carries the platform's model storage and what the choice reads. */
bool ctrl_dqn_learner_fits(const ctrl_env_t *env);

/* Bind the storage and start with no model; target_kind and the text
 * (copied into the storage) are what every blob must name, k its outputs.
 * False for k outside 1 .. CTRL_DQN_OUTPUTS_MAX or a text too long. */
bool ctrl_dqn_learner_init(ctrl_dqn_learner_t *l, const ctrl_env_t *env, uint8_t target_kind, const char *text,
                           uint8_t k);

/* At the start of a step: commit a staged blob, then read the model
 * channel (a blob completed now is committed at the next step). */
void ctrl_dqn_learner_between_ticks(ctrl_dqn_learner_t *l, const ctrl_env_t *env);

/* One message of the model channel (what between_ticks does per message),
 * for tests: the status of the blob it completed, NN_BLOB_OK otherwise. */
nn_blob_status_t ctrl_dqn_learner_receive(ctrl_dqn_learner_t *l, const uint8_t *msg, size_t len);

/* ε-greedy in state s (Table 5.1's bits) from one random word. */
uint8_t ctrl_dqn_learner_select(ctrl_dqn_learner_t *l, uint16_t s, uint32_t random_word);

/* The network's choice in s alone (no ε), or k when there is no model;
 * equal largest outputs tie, broken by tie_word (uniformly over the tied,
 * hh_random_select; 0 takes the lowest index). */
uint8_t ctrl_dqn_learner_greedy(const ctrl_dqn_learner_t *l, uint16_t s, uint32_t tie_word);

/* n iterations were learnt from (one transition of stretch n): ε's schedule. */
void ctrl_dqn_learner_learnt(ctrl_dqn_learner_t *l, const ctrl_env_t *env, uint16_t n);

/* The acting model's sequence (0: none). */
uint32_t ctrl_dqn_learner_sequence(const ctrl_dqn_learner_t *l);

#endif /* SWARMHH_FIRMWARE_CONTROLLER_DQN_LEARNER_H */
