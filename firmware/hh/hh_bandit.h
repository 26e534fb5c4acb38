/* The multi-armed-bandit heuristic learner of §4.2 (Alg. 3, Eq. 4.1-4.5):
 * choice-function + UCB scores per heuristic and SR / GR / RW selection.
 * Domain-free (DESIGN.md invariant 1): it sees heuristic indices, scalar
 * rewards and random words, and returns indices; no robot, behaviour or HAL
 * header is included. No heap, no globals, no randomness of its own: every
 * random choice is made from a 32-bit word the caller passes.
 *
 * Two sets of readings of the thesis are kept (hh_bandit_default_config:
 * "v2", the default; hh_bandit_legacy_config: "v1", the readings every run
 * before v2 used, kept so those runs stay reproducible). Common to both:
 *  - Eq. 4.1's Σ is over the time steps of one interval; the caller passes
 *    their total (or rate) as the one objective value f of that interval, so
 *    h = α f + β f^ij + γ M for the arm that ran.
 *  - Only the arm that ran is updated: f is observed for it alone and Eq. 4.2
 *    defines M for "the index of the current heuristic". Other arms keep
 *    their score until they are used again.
 *  - f^ij (Eq. 4.1, "heuristic i given the previous heuristic j") is the
 *    running mean of f over every interval in which i ran right after j,
 *    this one included. A mean, not the last value, because β weighs the
 *    pair's history against f itself. With no previous heuristic (the first
 *    interval) there is no pair and the term is 0.
 *  - Eq. 4.2 uses the natural logarithm (UCB1, [26]), counts taken after
 *    this use: n_i ≥ 1, so there is no division by zero.
 *  - Scores and the initial range are in the reward's unit, which is the
 *    caller's business (controller/mab.h says which unit the robot uses and
 *    why: it sets the weight of α f against the unit-free γ M).
 *
 * v2 readings (the default), each against what v1 did:
 *  - Eq. 4.3's θ as Alg. 3 line 8 writes it: ĥ = θ ĥ_prev + (1-θ) h, so
 *    with Table 4.2's θ = 0.29 an interval's h weighs 0.71. The thesis gives
 *    both forms (Eq. 4.3 puts θ on h, "higher θ favours recent knowledge");
 *    only this one lets a score reflect its heuristic within the chapter's
 *    horizon: 50 intervals over 9 heuristics are ~5.5 uses each, after which
 *    a prior keeps 0.29^5.5 ≈ 0.1 % of its weight here but 0.71^5.5 ≈ 15 %
 *    under Eq. 4.3's form. Table 4.2's θ was tuned (irace, §4.5) on those
 *    50-interval runs and Table 7.1 shows usage concentrated (the best
 *    heuristic ~40 %, bridging < 2 %), which Eq. 4.3's form cannot give in
 *    50 intervals. v1: Eq. 4.3 (θ on h).
 *  - Eq. 4.2's M enters at selection, not the stored score (ucb_every_arm,
 *    standard UCB1 [26]: the bonus is recomputed from the current counts for
 *    every heuristic, so it does not accumulate into the learnt value, and
 *    an untried heuristic is tried first — "unexplored heuristics are given
 *    more weight", §4.2.4). v1: M stored into the score of the arm that ran
 *    (whose first update has M = √(2 ln 1) = 0). Selectable on its own
 *    (ucb=ran|all in the controller spec).
 *  - Initial scores are random (§4.2.1: "when there is no prior knowledge,
 *    heuristic scores are initialised with random values"): ĥ_0 ~ U[0, f_max)
 *    over the whole range of the objective, f_max the best possible
 *    interval — no prior knowledge is uniform over what f can be. The
 *    range is positive (RW, Eq. 4.5, needs it), the values differ between
 *    heuristics and robots (so no order is favoured), and with Alg. 3's θ a
 *    prior keeps only 0.29 of its weight after the first use. Drawn from the
 *    caller's random word (the HAL's random source). v1: every score 1.0
 *    (§4.4.2's "the same score").
 *  - Every argmax tie (GR, Eq. 4.4, and MAX-SUM / MAX-MIN in hh_group.h
 *    through hh_bandit_ties_random) is broken uniformly at random from the
 *    caller's random word, never by index: with ucb_every_arm every untried
 *    heuristic ties at HH_BANDIT_UNTRIED_VALUE, and a lowest-index rule would
 *    make the repository's order the exploration order. v1: lowest index.
 *  - The scale of f against γ M is set by the caller (controller/mab.h: Eq.
 *    3.4 with D_t as a percentage, so one interval's f ranges [0, 50] and
 *    γ M ≈ 1 weighs like a few per cent of a good heuristic's f, as in the
 *    unit Table 4.2's α, γ were tuned in). v1: f over V_max, [0, 1], where
 *    γ M ≈ 1 outweighs every f a heuristic earns (0.01-0.33 on obstacles).
 */#ifndef SWARMHH_FIRMWARE_HH_HH_BANDIT_H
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
    /* Eq. 4.3 vs Alg. 3 line 8 (above). false (v1): ĥ = θ h + (1-θ) ĥ_prev;
     * true (v2): ĥ = θ ĥ_prev + (1-θ) h. */
    bool theta_on_previous;
    /* Argmax ties (GR here; MAX-SUM / MAX-MIN through hh_bandit_ties_random):
     * true (v2) uniformly at random from the caller's word, false (v1) to the
     * lowest index. */
    bool ties_random;
    /* Where Eq. 4.2's M enters. false (v1): into the stored score of the
     * heuristic that ran. true (v2, above): the stored score is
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
    bool ties_random;                                      /* cfg's, at init */
    float gamma;                                           /* cfg's γ, at init */
} hh_bandit_t;

/* Table 4.2 values with the v2 readings (above) for an f in [0, 1]
 * (ĥ_0 ~ U[0, 1)); a caller with another unit sets initial_score and
 * initial_jitter to half its f_max each. */
hh_bandit_config_t hh_bandit_default_config(void);

/* Table 4.2 values with the v1 readings: Eq. 4.3's θ, M stored into the
 * score of the arm that ran, every ĥ_0 = 1.0, ties to the lowest index. */
hh_bandit_config_t hh_bandit_legacy_config(void);

/* k heuristics (clamped to 1..HH_BANDIT_ARMS_MAX), all scores initial_score
 * (plus jitter drawn from random_word when initial_jitter > 0), no uses. */
void hh_bandit_init(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t k,
                    uint32_t random_word);

/* End of an interval in which heuristic `used` ran and earned objective f:
 * n_used += 1, Eq. 4.2, 4.1, 4.3 for that arm; `used` becomes the previous
 * heuristic. An index ≥ k or a non-finite f is ignored (no change). */
void hh_bandit_update(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t used, float f);

/* H_c by the given method from one uniform random word (GR uses it only to
 * break a tie, and only under ties_random). */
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
bool hh_bandit_ties_random(const hh_bandit_t *b); /* how group argmaxes break ties */

/* Prior knowledge (§4.2.1: "the initial heuristic score for that heuristic
 * can be weighted up or down"). An index ≥ k or a non-finite score is ignored. */
void hh_bandit_set_score(hh_bandit_t *b, uint8_t i, float score);

#endif /* SWARMHH_FIRMWARE_HH_HH_BANDIT_H */
