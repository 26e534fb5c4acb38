/* The multi-armed-bandit heuristic learner of §4.2 (Alg. 3, Eq. 4.1-4.5):
 * choice-function + UCB scores per heuristic and SR / GR / RW selection.
 * Domain-free (DESIGN.md invariant 1): it sees heuristic indices, scalar
 * rewards and random words, and returns indices; no robot, behaviour or HAL
 * header is included. No heap, no globals, no randomness of its own: every
 * random choice is made from a 32-bit word the caller passes.
 *
 * How this file reads the thesis (each point is cited again where coded):
 *  - Eq. 4.1's Σ is over the time steps of one interval; the caller passes
 *    their total (or rate) as the one objective value f of that interval, so
 *    h = α f + β f^ij + γ M for the arm that ran.
 *  - Only the arm that ran is updated: f is observed for it alone and Eq. 4.2
 *    defines M for "the index of the current heuristic". Other arms keep
 *    their score until they are used again.
 *  - Eq. 4.3 is followed, ĥ = θ h + (1-θ) ĥ_prev ("higher θ favours recent
 *    knowledge"); Alg. 3 line 8 has θ on the previous score instead, which
 *    with θ = 0.29 would make the learner mostly forget what it just saw.
 *  - f^ij (Eq. 4.1, "heuristic i given the previous heuristic j") is the
 *    running mean of f over every interval in which i ran right after j,
 *    this one included. A mean, not the last value, because β weighs the
 *    pair's history against f itself. With no previous heuristic (the first
 *    interval) there is no pair and the term is 0.
 *  - Eq. 4.2 uses the natural logarithm (UCB1, [26]), counts taken after
 *    this use: n_i ≥ 1, so there is no division by zero, and the first-ever
 *    update has ln 1 = 0, M = 0.
 *  - Scores and initial_score are in the reward's unit, which is the caller's
 *    business. M is unit-free, so rewards of order 1 balance α f against γ M.
 */
#ifndef SWARMHH_FIRMWARE_HH_HH_BANDIT_H
#define SWARMHH_FIRMWARE_HH_HH_BANDIT_H

#include <stdbool.h>
#include <stdint.h>

#define HH_BANDIT_ARMS_MAX 16u   /* heuristic_score_t.SCORES_MAX */
#define HH_BANDIT_NO_ARM 0xFFu   /* "no previous heuristic" */
#define HH_BANDIT_UNTRIED_VALUE 1.0e6f /* ucb_every_arm: an untried heuristic's value */

/* Local selection method H_c = SelectHeuristic(Ĥ) (§4.2.4). */
typedef enum hh_select {
    HH_SELECT_SR = 0, /* Simple Random: uniform over the k heuristics */
    HH_SELECT_GR,     /* Greedy, Eq. 4.4 */
    HH_SELECT_RW,     /* Roulette Wheel, Eq. 4.5 */
    HH_SELECT_COUNT
} hh_select_t;

typedef struct hh_bandit_config {
    float theta;          /* Eq. 4.3 learning rate θ */
    float alpha;          /* Eq. 4.1 weight of f */
    float beta;           /* Eq. 4.1 weight of f^ij */
    float gamma;          /* Eq. 4.1 weight of the UCB term M */
    float initial_score;  /* ĥ_0^i, reward unit (§4.4.2: the same for all) */
    float initial_jitter; /* ĥ_0^i += U[-j, +j] (§4.2.1 "random values"); 0: off */
    /* Where Eq. 4.2's M enters. false (the default reading, above): into
     * the stored score of the heuristic that ran. true: the stored score is
     * θ(α f + β f^ij) + (1-θ) ĥ_prev, and every heuristic's γ·M_i is added
     * when selecting and when a score row is shared (standard UCB1: "unexplored
     * heuristics are given more weight", §4.2.4); an untried heuristic counts
     * HH_BANDIT_UNTRIED_VALUE, so it is tried first. */
    bool ucb_every_arm;
} hh_bandit_config_t;

typedef struct hh_bandit {
    uint8_t k;                                             /* heuristics, 1..ARMS_MAX */
    uint8_t previous;                                      /* j, or HH_BANDIT_NO_ARM */
    float score[HH_BANDIT_ARMS_MAX];                       /* ĥ^i, Eq. 4.3 */
    uint32_t uses[HH_BANDIT_ARMS_MAX];                     /* n_i, Eq. 4.2 */
    float pair_mean[HH_BANDIT_ARMS_MAX][HH_BANDIT_ARMS_MAX]; /* f^ij: [i][j] */
    uint32_t pair_uses[HH_BANDIT_ARMS_MAX][HH_BANDIT_ARMS_MAX];
    bool ucb_every_arm;                                    /* cfg's, at init */
    float gamma;                                           /* cfg's γ, at init */
} hh_bandit_t;

/* Table 4.2 values; initial_score 1.0, initial_jitter 0 (see the .c). */
hh_bandit_config_t hh_bandit_default_config(void);

/* k heuristics (clamped to 1..HH_BANDIT_ARMS_MAX), all scores initial_score
 * (plus jitter drawn from random_word when initial_jitter > 0), no uses. */
void hh_bandit_init(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t k,
                    uint32_t random_word);

/* End of an interval in which heuristic `used` ran and earned objective f:
 * n_used += 1, Eq. 4.2, 4.1, 4.3 for that arm; `used` becomes the previous
 * heuristic. An index ≥ k or a non-finite f is ignored (no change). */
void hh_bandit_update(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t used, float f);

/* H_c by the given method from one uniform random word (GR ignores it). */
uint8_t hh_bandit_select(const hh_bandit_t *b, hh_select_t sel, uint32_t random_word);

/* Eq. 4.2 for arm i with the current counts; 0 when n_i = 0 (never used). */
float hh_bandit_ucb(const hh_bandit_t *b, uint8_t i);

/* What selection and score sharing see of heuristic i: its score, plus
 * γ·M_i under ucb_every_arm (HH_BANDIT_UNTRIED_VALUE if never used). */
float hh_bandit_value(const hh_bandit_t *b, uint8_t i);

/* All k values: the row a robot shares in MAX-SUM / MAX-MIN (§4.4.2). */
void hh_bandit_values(const hh_bandit_t *b, float out[HH_BANDIT_ARMS_MAX]);

/* Accessors. Out-of-range indices read 0. */
float hh_bandit_score(const hh_bandit_t *b, uint8_t i);
const float *hh_bandit_scores(const hh_bandit_t *b); /* ĥ^0..ĥ^(k-1): a §4.4.2 row */
uint32_t hh_bandit_uses(const hh_bandit_t *b, uint8_t i);
float hh_bandit_pair(const hh_bandit_t *b, uint8_t i, uint8_t j); /* f^ij */
uint8_t hh_bandit_count(const hh_bandit_t *b);

/* Prior knowledge (§4.2.1: "the initial heuristic score for that heuristic
 * can be weighted up or down"). An index ≥ k or a non-finite score is ignored. */
void hh_bandit_set_score(hh_bandit_t *b, uint8_t i, float score);

#endif /* SWARMHH_FIRMWARE_HH_HH_BANDIT_H */
