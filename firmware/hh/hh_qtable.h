/* The tabular Q-learner over heuristics of §5.2 (Alg. 11, Eq. 5.6, Table
 * 5.2): Q(s, h) for 2^13 packed states × k ≤ 16 heuristics, ε-greedy
 * selection with a decaying ε, and the visit counts N(s) that Eq. 5.7's
 * advising needs. Domain-free (DESIGN.md invariant 1): it sees state
 * indices, heuristic indices, scalar rewards and random words, and returns
 * indices. No heap, no globals, no randomness of its own: the table's
 * storage belongs to the caller, and every random choice is made from a
 * 32-bit word the caller passes.
 *
 * Storage and value type. Q is single-precision float (DESIGN.md invariant
 * 6: the reference MCU, a Cortex-M4F, has a single-precision FPU; an update
 * is a handful of FPU operations once per 1 s interval). Fixed point was
 * weighed and rejected: with α = 0.01 an update moves Q by α·(target − Q),
 * which rounds to nothing in a 16-bit Q whenever |target − Q| < 50 LSB, so
 * every Q would stall up to 50 LSB short of its target; and this layer
 * does not know the reward's unit, so it could not choose a scale. A float
 * keeps 24 significant bits at any scale; |Q| ≤ r_max / (1 − γ) = 3.3 r_max.
 * The caller owns
 *   float    q[HH_QTABLE_VALUES(k)]     row s at q[s·k .. s·k+k-1]
 *   uint16_t visits[HH_QTABLE_STATES]   N(s)
 * which for 8 heuristics is 8192·8·4 + 8192·2 = 278528 B (272 KiB,
 * HH_QTABLE_BYTES(8)): it fits the reference board's 4 MiB of RAM, not a
 * 256 KiB-SRAM part (there, a smaller state set or fewer heuristics).
 *
 * Readings of the thesis:
 *  - One iteration is one call of hh_qtable_update: Alg. 11 lines 4-18,
 *    one interval (§5.5.1: "each time interval is 1 second", runs
 *    "terminating after 5880 iterations").
 *  - Eq. 5.6 as written: Q(s,h) ← (1−α) Q(s,h) + α (r + γ max_h' Q(s',h')),
 *    α = 0.01, γ = 0.7 (Table 5.2). r is whatever the caller credits (Alg.
 *    11: r_u, or the team average r_a); there is no terminal state ("this
 *    study considers infinite horizon", §5.1).
 *  - ε decay. Table 5.2: "Initial exploration factor ε 0.5", "ε decay rate
 *    0.2 per 200 iteration". Read as multiplicative, ε ← ε (1 − 0.2) after
 *    every 200th iteration (0.5, 0.4, 0.32, ...): a "rate" is a proportion,
 *    and the subtractive reading (ε ← ε − 0.2: 0.5, 0.3, 0.1, then 0 at
 *    iteration 600) would end exploration at 600 of the 5880-14700
 *    iterations of §5.5.1, while the thesis has the Q-heuristic learner
 *    improving until 2700 (obstacles), 3960 (empty) and 8700 iterations
 *    (gaps: "within 8700 iterations the Q-heuristic method converges"); a
 *    greedy learner with equal initial Q and rewards ≥ 0 stops trying new
 *    heuristics in a state once one has earned a positive Q. The
 *    multiplicative ε is still 0.027 at 2700 and 0.007 at 3960. The
 *    subtractive reading is kept as HH_QTABLE_DECAY_SUBTRACTIVE.
 *  - Floor. Table 5.2 names none: epsilon_min = 0. Under the multiplicative
 *    reading it is never reached in a run (0.5·0.8^73 = 4e-8 at 14700
 *    iterations); under the subtractive one it holds ε at 0 from 600 on.
 *  - Initial Q. Alg. 11 line 2, "Initialise Q(s_u, h_u)", gives no value:
 *    this layer's default is q_initial = 0, the same for every heuristic;
 *    the Q controllers set 20 (CTRL_Q_INITIAL, controller/q.h: chosen by
 *    pilot runs).
 *  - Alg. 11 lines 4-8: u uniform in [0, 1) from the word's top 24 bits;
 *    u < ε explores (a uniformly random heuristic, the greedy one among
 *    them), else the heuristic of maximum Q(s, ·). (The listing's
 *    "probability > ε" greedy; u = ε, probability 2^-24, is the one
 *    difference, and it makes ε = 0 never explore.) The index comes from
 *    the mixed word (hh_random_mix), independent of u.
 *  - Ties in max Q are broken uniformly at random, never by index: in a
 *    state never seen every heuristic ties at q_initial, and a lowest-index
 *    rule would make the repository's order the policy.
 *  - N(s) counts the updates made from state s (the iterations that began
 *    in s) and saturates at 65535: Eq. 5.7's (1+v)^−√N is then at most
 *    (1+v)^−256, below 1e-10 for any v ≥ 0.1.
 */
#ifndef SWARMHH_FIRMWARE_HH_HH_QTABLE_H
#define SWARMHH_FIRMWARE_HH_HH_QTABLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define HH_QTABLE_STATE_BITS 13u                       /* Table 5.1 */
#define HH_QTABLE_STATES (1u << HH_QTABLE_STATE_BITS)  /* 8192 */
#define HH_QTABLE_HEURISTICS_MAX 16u                   /* q_score_t's row */
#define HH_QTABLE_VISITS_MAX UINT16_MAX                /* N(s) saturates here */

/* Elements of the caller's q array, and the bytes of q plus visits, for k
 * heuristics. */
#define HH_QTABLE_VALUES(k) ((size_t)HH_QTABLE_STATES * (size_t)(k))
#define HH_QTABLE_BYTES(k) \
    (HH_QTABLE_VALUES(k) * sizeof(float) + (size_t)HH_QTABLE_STATES * sizeof(uint16_t))


/* How ε falls after every epsilon_period-th iteration (readings above). */
typedef enum hh_qtable_decay {
    HH_QTABLE_DECAY_MULTIPLICATIVE = 0, /* ε ← max(ε_min, ε (1 − d)): the default */
    HH_QTABLE_DECAY_SUBTRACTIVE,        /* ε ← max(ε_min, ε − d) */
    HH_QTABLE_DECAY_COUNT
} hh_qtable_decay_t;

typedef struct hh_qtable_config {
    float alpha;              /* learning rate α, (0, 1] */
    float gamma;              /* discount factor γ, [0, 1) */
    float epsilon0;           /* initial exploration factor ε, [0, 1] */
    float epsilon_decay;      /* d, [0, 1] */
    uint32_t epsilon_period;  /* iterations between decays, ≥ 1 */
    hh_qtable_decay_t decay;
    float epsilon_min;        /* floor, [0, epsilon0] */
    float q_initial;          /* every Q(s, h) at init, finite */
} hh_qtable_config_t;

typedef struct hh_qtable {
    float *q;                 /* caller's, HH_QTABLE_VALUES(k) */
    uint16_t *visits;         /* caller's, HH_QTABLE_STATES */
    hh_qtable_config_t cfg;
    uint8_t k;                /* heuristics; 0 if init failed */
    uint32_t iterations;      /* updates applied (saturating) */
    float epsilon;            /* ε for the next selection */
} hh_qtable_t;

/* Table 5.2 with the readings above. */
hh_qtable_config_t hh_qtable_default_config(void);

/* Bind the caller's storage (q_len elements of q, visits_len of visits)
 * and fill it: every Q = q_initial, every N = 0, ε = ε0. false, with k = 0
 * (every later call then does nothing, selects 0 and reads 0), when k is
 * not in 1..HH_QTABLE_HEURISTICS_MAX, a storage is missing or short, or a
 * configuration value is outside its range. */
bool hh_qtable_init(hh_qtable_t *t, const hh_qtable_config_t *cfg, uint8_t k, float *q,
                    size_t q_len, uint16_t *visits, size_t visits_len);

/* Alg. 11 lines 4-8: ε-greedy in state s from one uniform random word.
 * A state ≥ HH_QTABLE_STATES, of which nothing is known, is explored. */
uint8_t hh_qtable_select(const hh_qtable_t *t, uint16_t s, uint32_t random_word);

/* argmax_h Q(s, h), ties broken uniformly at random from the word. */
uint8_t hh_qtable_greedy(const hh_qtable_t *t, uint16_t s, uint32_t random_word);

/* Eq. 5.6 for heuristic h run in state s that earned reward r and led to
 * s_next; N(s) += 1 (saturating); one iteration, after which ε decays if
 * the count reached a multiple of epsilon_period. Ignored (false, nothing
 * changes) for s or s_next ≥ HH_QTABLE_STATES, h ≥ k, a non-finite r, or a
 * new Q that would not be finite. */
bool hh_qtable_update(hh_qtable_t *t, uint16_t s, uint8_t h, float r, uint16_t s_next);

/* Table 5.2's schedule and Alg. 11's draw on their own, for a learner
 * that keeps no table (the DQN controllers, controller/dqn_learner.h),
 * with the arithmetic hh_qtable_update and hh_qtable_select use:
 * ε after the iterations-th update given ε before it (decayed when
 * iterations is a multiple of epsilon_period); and whether random_word
 * explores at ε (u from its top 24 bits below ε), with *index_word the
 * mixed word to choose the explored index from (hh_random_select). */
float hh_qtable_epsilon_after(const hh_qtable_config_t *cfg, float epsilon, uint32_t iterations);
bool hh_qtable_explores(float epsilon, uint32_t random_word, uint32_t *index_word);

/* Set one Q(s, h) (a loaded policy, prior knowledge); ignored (false) for
 * bad indices or a non-finite value. */
bool hh_qtable_set(hh_qtable_t *t, uint16_t s, uint8_t h, float value);

/* Resume a learner where it stopped (a loaded policy, hh_policy.h): set ε
 * and the iteration count, so that ε's schedule continues from there.
 * Ignored (false, nothing changes) for an uninitialised table, or an ε that
 * is not finite or outside [epsilon_min, 1]. */
bool hh_qtable_restore_progress(hh_qtable_t *t, float epsilon, uint32_t iterations);

/* Accessors; bad indices read 0. */
float hh_qtable_q(const hh_qtable_t *t, uint16_t s, uint8_t h);
float hh_qtable_max(const hh_qtable_t *t, uint16_t s);   /* max_h Q(s, h) */
uint16_t hh_qtable_visits(const hh_qtable_t *t, uint16_t s);
float hh_qtable_epsilon(const hh_qtable_t *t);
uint32_t hh_qtable_iterations(const hh_qtable_t *t);
uint8_t hh_qtable_count(const hh_qtable_t *t);

#endif /* SWARMHH_FIRMWARE_HH_HH_QTABLE_H */
