/* The multi-armed-bandit heuristic learner of §4.2 (Alg. 3, Eq. 4.1-4.5):
 * choice-function + UCB scores per heuristic and SR / GR / RW selection.
 * Domain-free (DESIGN.md invariant 1): it sees heuristic indices, scalar
 * rewards and random words, and returns indices; no robot, behaviour or HAL
 * header is included. No heap, no globals, no randomness of its own: every
 * random choice is made from a 32-bit word the caller passes.
 *
 * Three sets of readings of the thesis are kept (hh_bandit_default_config:
 * "v3", the default; hh_bandit_v2_config: "v2"; hh_bandit_legacy_config:
 * "v1", the readings every run before v2 used). Each older one stays so the
 * runs made with it stay reproducible. Common to all:
 *  - Eq. 4.1's Σ is over the time steps of one interval; the caller passes
 *    their total (or rate) as the one objective value f of that interval, so
 *    h = α f + β f^ij + γ M for the arm that ran.
 *  - Only the stored score of the arm that ran is updated: f is observed
 *    for it alone. Other arms keep their score until they are used again
 *    (under ucb_every_arm their exploration term is recomputed at selection;
 *    the stored score is not).
 *  - f^ij (Eq. 4.1, "heuristic i given the previous heuristic j") is the
 *    running mean of f over every interval in which i ran right after j,
 *    this one included. A mean, not the last value, because β weighs the
 *    pair's history against f itself. With no previous heuristic (the first
 *    interval) there is no pair and the term is 0.
 *  - Eq. 4.2 uses the natural logarithm (UCB1, [26]), counts taken after
 *    this use: n_i ≥ 1, so there is no division by zero.
 *  - Scores and the initial score are in the reward's unit, which is the
 *    caller's business (controller/mab.h says which unit the robot uses and
 *    why: it sets the weight of α f against the unit-free γ M).
 *
 * v3 readings (the default):
 *  - Eq. 4.3 as written: ĥ = θ h + (1-θ) ĥ_prev, θ = 0.29 (Table 4.2), so a
 *    score is a slow average (an interval's h weighs 0.29) and "higher θ
 *    values favour recent knowledge", as the prose under Eq. 4.3 says. Alg.
 *    3 line 8 writes the θs the other way round; the equation and its prose
 *    agree against the listing. Measured (docs/ch4, tools/mab_usage.py),
 *    with equal initial scores this form concentrates usage more than the
 *    listing's; the area cleaned does not differ significantly.
 *  - Every heuristic starts with the same score (§4.4.2: "the same score
 *    ĥ_0^i for each heuristic ... the environment is unknown"; §4.2.1 says
 *    "random values" instead, so the thesis is not consistent here), 1.0
 *    in the reward's unit. The value is not the thesis's (it gives none);
 *    it is v1's, and it acts as a pessimistic prior: ĥ_0 never enters a
 *    selection (an untried heuristic counts HH_BANDIT_UNTRIED_VALUE), and
 *    after n uses it keeps 0.71^n of its weight, so a heuristic tried once
 *    scores 0.29 f + 0.71 and one used often is valued by what it earned.
 *    That shrinkage favours heuristics already used (usage concentrates;
 *    under Greedy a run can settle on one good heuristic for good). It is
 *    positive, which RW (Eq. 4.5) needs.
 *  - Eq. 4.2's M enters at selection (ucb_every_arm): every heuristic's γ M_i
 *    is recomputed from the current counts when selecting and when a score
 *    row is shared, standard UCB1 [26]. This departs from Alg. 3 lines 7-8,
 *    which store γ M of the current heuristic inside h; it follows the
 *    thesis's stated intent ("to compensate for heuristics that are
 *    unexplored", "unexplored heuristics are given more weight", §4.2.4),
 *    which a term stored only into the heuristic that ran cannot give. An
 *    untried heuristic counts HH_BANDIT_UNTRIED_VALUE, so each is tried once
 *    first.
 *  - Every argmax tie (GR, Eq. 4.4, and MAX-SUM / MAX-MIN in hh_group.h
 *    through hh_bandit_ties_random) is broken uniformly at random from the
 *    caller's random word, never by index: with ucb_every_arm every untried
 *    heuristic ties at HH_BANDIT_UNTRIED_VALUE, and a lowest-index rule would
 *    make the repository's order the exploration order.
 *  - The scale of f against γ M is set by the caller (controller/mab.h says
 *    which it uses).
 *
 * v2 readings (the default between v1 and v3), as v3 except:
 *  - Alg. 3 line 8's θ: ĥ = θ ĥ_prev + (1-θ) h, an interval's h weighs 0.71.
 *  - Random initial scores (§4.2.1: "heuristic scores are initialised with
 *    random values"), ĥ_0 ~ U[0, f_max) over the objective's whole range
 *    (hh_bandit_v2_config for f in [0, 1]; the controller uses U[0, 50)).
 *    Measured (controller/mab.h), such priors sit above most heuristics'
 *    mean f and a heuristic tried once keeps 0.29 of its prior, so weak
 *    heuristics come back into use late in a run; the fast θ was what let
 *    scores escape their priors at all.
 *
 * v1 readings (every run before v2): Eq. 4.3's θ, M stored into the score of
 * the arm that ran (the run's first update has M = √(2 ln 1) = 0), every ĥ_0 =
 * 1.0, ties to the lowest index, and (controller/mab.h) f over V_max, in
 * [0, 1], where γ M ≈ 1 outweighs every f a heuristic earns.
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
    /* Eq. 4.3 vs Alg. 3 line 8 (above). false (v3, v1): ĥ = θ h + (1-θ) ĥ_prev;
     * true (v2): ĥ = θ ĥ_prev + (1-θ) h. */
    bool theta_on_previous;
    /* Argmax ties (GR here; MAX-SUM / MAX-MIN through hh_bandit_ties_random):
     * true (v3, v2) uniformly at random from the caller's word, false (v1) to
     * the lowest index. */
    bool ties_random;
    /* Where Eq. 4.2's M enters. false (v1): into the stored score of the
     * heuristic that ran. true (v3, v2, above): h leaves γ M out of the
     * stored score, and every heuristic's γ·M_i is added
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

/* Table 4.2 values with the v3 readings (above): ĥ_0 = 1.0 for every
 * heuristic, no jitter. */
hh_bandit_config_t hh_bandit_default_config(void);

/* Table 4.2 values with the v2 readings (above) for an f in [0, 1]
 * (ĥ_0 ~ U[0, 1)); a caller with another unit sets initial_score and
 * initial_jitter to half its f_max each. */
hh_bandit_config_t hh_bandit_v2_config(void);

/* Table 4.2 values with the v1 readings: Eq. 4.3's θ, M stored into the
 * score of the arm that ran, every ĥ_0 = 1.0, ties to the lowest index. */
hh_bandit_config_t hh_bandit_legacy_config(void);

/* k heuristics (clamped to 1..HH_BANDIT_ARMS_MAX), all scores initial_score
 * (plus jitter drawn from random_word when initial_jitter > 0), no uses. */
void hh_bandit_init(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t k,
                    uint32_t random_word);

/* End of an interval in which heuristic `used` ran and earned objective f
 * (cfg: the one b was initialised with; θ, α, β and the θ form are read
 * from it here, γ and the UCB and tie readings were kept at init):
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
