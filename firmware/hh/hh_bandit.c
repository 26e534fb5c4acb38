/* The MAB heuristic learner of §4.2: Eq. 4.1-4.3 scores, Eq. 4.4-4.5 selection. */
#include "hh_bandit.h"

#include <math.h>
#include <stddef.h>

#include "hh_random.h"

#define HH_BANDIT_UNIT_SCALE (1.0f / 16777216.0f) /* 2^-24: top 24 bits → [0, 1) */

hh_bandit_config_t hh_bandit_default_config(void)
{
    /* The v3 readings of hh_bandit.h. */
    return (hh_bandit_config_t){
        .theta = 0.29f, /* Table 4.2 */
        .alpha = 0.99f, /* Table 4.2 */
        .beta = 0.01f,  /* Table 4.2 */
        .gamma = 0.9f,  /* Table 4.2 */
        /* §4.4.2: the same score for every heuristic; 1.0, v1's value, a
         * pessimistic prior (hh_bandit.h). */
        .initial_score = 1.0f,
        .initial_jitter = 0.0f,
        .theta_on_previous = false, /* Eq. 4.3 and its prose */
        .ties_random = true,
        .ucb_every_arm = true,      /* UCB1: M at selection */
    };
}

hh_bandit_config_t hh_bandit_v2_config(void)
{
    /* The v2 readings of hh_bandit.h: v3's with Alg. 3 line 8's θ and, for
     * an f in [0, 1], ĥ_0 ~ U[0, 1) (§4.2.1 random values over the
     * objective's whole range). */
    hh_bandit_config_t c = hh_bandit_default_config();
    c.theta_on_previous = true; /* Alg. 3 line 8 */
    c.initial_score = 0.5f;     /* centre of [0, f_max), f_max = 1 */
    c.initial_jitter = 0.5f;    /* half of it: U[0, f_max) */
    return c;
}

hh_bandit_config_t hh_bandit_legacy_config(void)
{
    /* The v1 readings: v3's θ and equal ĥ_0 = 1.0 (v1's value first: 1.0 is
     * the size of the exploration term γ M that a freshly tried heuristic
     * earns in the first intervals, γ √(2 ln 2) = 1.06 at N = 2, n = 1), with
     * ties to the lowest index and M stored into the score of the arm that
     * ran. */
    hh_bandit_config_t c = hh_bandit_default_config();
    c.ties_random = false;
    c.ucb_every_arm = false;
    return c;
}

static float hh_bandit_unit(uint32_t word)
{
    return (float)(word >> 8) * HH_BANDIT_UNIT_SCALE;
}

void hh_bandit_init(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t k,
                    uint32_t random_word)
{
    if (k < 1u) {
        k = 1u;
    }
    if (k > HH_BANDIT_ARMS_MAX) {
        k = (uint8_t)HH_BANDIT_ARMS_MAX;
    }
    b->k = k;
    b->previous = HH_BANDIT_NO_ARM;
    b->ucb_every_arm = cfg->ucb_every_arm;
    b->ties_random = cfg->ties_random;
    b->gamma = cfg->gamma;
    for (uint8_t i = 0; i < HH_BANDIT_ARMS_MAX; ++i) {
        float s = 0.0f;
        if (i < k) {
            s = cfg->initial_score;
            if (cfg->initial_jitter > 0.0f) { /* §4.2.1: random initial scores */
                const uint32_t w = hh_random_mix(random_word + 0x9E3779B9u * (uint32_t)(i + 1u));
                s += cfg->initial_jitter * (2.0f * hh_bandit_unit(w) - 1.0f);
            }
        }
        b->score[i] = s;
        b->uses[i] = 0u;
        for (uint8_t j = 0; j < HH_BANDIT_ARMS_MAX; ++j) {
            b->pair_mean[i][j] = 0.0f;
            b->pair_uses[i][j] = 0u;
        }
    }
}

static uint32_t hh_bandit_total_uses(const hh_bandit_t *b)
{
    uint32_t n = 0u;
    for (uint8_t j = 0; j < b->k; ++j) {
        n += b->uses[j];
    }
    return n;
}

float hh_bandit_ucb(const hh_bandit_t *b, uint8_t i)
{
    if (i >= b->k || b->uses[i] == 0u) {
        return 0.0f; /* never used: Eq. 4.2 is undefined; it is evaluated only after a use */
    }
    const float total = (float)hh_bandit_total_uses(b);
    /* Eq. 4.2: M = sqrt(2 ln Σ_j n_j / n_i), natural log as in UCB1. */
    return sqrtf(2.0f * logf(total) / (float)b->uses[i]);
}

void hh_bandit_update(hh_bandit_t *b, const hh_bandit_config_t *cfg, uint8_t used, float f)
{
    if (used >= b->k || !isfinite(f)) {
        return;
    }
    b->uses[used] += 1u;
    const float m = hh_bandit_ucb(b, used); /* Eq. 4.2, counts after this use */

    /* f^ij: running mean of f over the intervals in which `used` followed j,
     * this one included; no previous heuristic → no pair, term 0. */
    float f_pair = 0.0f;
    const uint8_t j = b->previous;
    if (j < b->k) {
        b->pair_uses[used][j] += 1u;
        const float n = (float)b->pair_uses[used][j];
        b->pair_mean[used][j] += (f - b->pair_mean[used][j]) / n;
        f_pair = b->pair_mean[used][j];
    }

    /* Eq. 4.1: h = α f + β f^ij + γ M (Σ collapsed: f is the interval's
     * value); under ucb_every_arm M is added at selection instead. */
    const float h = cfg->alpha * f + cfg->beta * f_pair + (b->ucb_every_arm ? 0.0f : cfg->gamma * m);
    if (cfg->theta_on_previous) {
        /* Alg. 3 line 8: ĥ_t = θ ĥ_{t-1} + (1 - θ) h_t (v2). */
        b->score[used] = cfg->theta * b->score[used] + (1.0f - cfg->theta) * h;
    } else {
        /* Eq. 4.3: ĥ_t = θ h_t + (1 - θ) ĥ_{t-1} (v1, v3). */
        b->score[used] = cfg->theta * h + (1.0f - cfg->theta) * b->score[used];
    }
    b->previous = used;
}

/* Eq. 4.4: H_c = argmax Ĥ. A tie goes to one of the tied arms drawn
 * uniformly from random_word under ties_random (v2, v3), else to the
 * lowest index (v1). NaN scores never win. */
static uint8_t hh_bandit_greedy(const hh_bandit_t *b, uint32_t random_word)
{
    uint8_t best = 0u;
    float best_v = hh_bandit_value(b, 0u);
    uint8_t ties = 1u;
    for (uint8_t i = 1; i < b->k; ++i) {
        const float v = hh_bandit_value(b, i);
        if (v > best_v || isnan(best_v)) {
            best = i;
            best_v = v;
            ties = 1u;
        } else if (v == best_v) {
            ties++;
        }
    }
    if (!b->ties_random || ties < 2u) {
        return best;
    }
    uint8_t nth = hh_random_select(random_word, ties); /* which of the tied arms */
    for (uint8_t i = best; i < b->k; ++i) {
        if (hh_bandit_value(b, i) == best_v) {
            if (nth == 0u) {
                return i;
            }
            nth--;
        }
    }
    return best;
}

/* Eq. 4.5: p_i = ĥ^i / Σ ĥ. Probabilities need ĥ ≥ 0, so a negative (or
 * non-finite) score is clipped to weight 0; if no score is positive the
 * wheel is empty and the draw is uniform (SR). */
static uint8_t hh_bandit_roulette(const hh_bandit_t *b, uint32_t random_word)
{
    float w[HH_BANDIT_ARMS_MAX];
    float total = 0.0f;
    uint8_t last_positive = 0u;
    for (uint8_t i = 0; i < b->k; ++i) {
        const float s = hh_bandit_value(b, i);
        w[i] = (isfinite(s) && s > 0.0f) ? s : 0.0f;
        if (w[i] > 0.0f) {
            last_positive = i;
        }
        total += w[i];
    }
    if (!(total > 0.0f) || !isfinite(total)) {
        return hh_random_select(random_word, b->k);
    }
    const float r = hh_bandit_unit(random_word) * total;
    float acc = 0.0f;
    for (uint8_t i = 0; i < b->k; ++i) {
        acc += w[i];
        if (w[i] > 0.0f && r < acc) {
            return i;
        }
    }
    return last_positive; /* float rounding left r ≥ the last partial sum */
}

uint8_t hh_bandit_select(const hh_bandit_t *b, hh_select_t sel, uint32_t random_word)
{
    switch (sel) {
    case HH_SELECT_GR:
        return hh_bandit_greedy(b, random_word);
    case HH_SELECT_RW:
        return hh_bandit_roulette(b, random_word);
    case HH_SELECT_SR:
    case HH_SELECT_COUNT:
    default:
        return hh_random_select(random_word, b->k); /* §4.2.4 Simple Random */
    }
}

float hh_bandit_value(const hh_bandit_t *b, uint8_t i)
{
    if (i >= b->k) {
        return 0.0f;
    }
    if (!b->ucb_every_arm) {
        return b->score[i];
    }
    if (b->uses[i] == 0u) {
        return HH_BANDIT_UNTRIED_VALUE; /* UCB1: every heuristic once first */
    }
    return b->score[i] + b->gamma * hh_bandit_ucb(b, i); /* Eq. 4.2 for every arm, now */
}

void hh_bandit_values(const hh_bandit_t *b, float out[HH_BANDIT_ARMS_MAX])
{
    for (uint8_t i = 0; i < HH_BANDIT_ARMS_MAX; ++i) {
        out[i] = hh_bandit_value(b, i);
    }
}

float hh_bandit_score(const hh_bandit_t *b, uint8_t i)
{
    return i < b->k ? b->score[i] : 0.0f;
}

const float *hh_bandit_scores(const hh_bandit_t *b)
{
    return b->score;
}

uint32_t hh_bandit_uses(const hh_bandit_t *b, uint8_t i)
{
    return i < b->k ? b->uses[i] : 0u;
}

float hh_bandit_pair(const hh_bandit_t *b, uint8_t i, uint8_t j)
{
    return (i < b->k && j < b->k) ? b->pair_mean[i][j] : 0.0f;
}

uint8_t hh_bandit_count(const hh_bandit_t *b)
{
    return b->k;
}

bool hh_bandit_ties_random(const hh_bandit_t *b)
{
    return b->ties_random;
}

void hh_bandit_set_score(hh_bandit_t *b, uint8_t i, float score)
{
    if (i < b->k && isfinite(score)) {
        b->score[i] = score;
    }
}
