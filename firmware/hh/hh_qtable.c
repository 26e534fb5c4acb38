/* The tabular Q-learner over heuristics: Eq. 5.6, Alg. 11 lines 4-8, the
 * ε schedule of Table 5.2 (readings in hh_qtable.h). */
#include "hh_qtable.h"

#include <math.h>

#include "hh_random.h"

_Static_assert(HH_QTABLE_BYTES(8) == 278528u, "2^13 states x 8 heuristics: 272 KiB");

#define HH_QTABLE_UNIT_SCALE (1.0f / 16777216.0f) /* 2^-24: top 24 bits → [0, 1) */

hh_qtable_config_t hh_qtable_default_config(void)
{
    return (hh_qtable_config_t){
        .alpha = 0.01f,           /* Table 5.2: learning rate */
        .gamma = 0.7f,            /* Table 5.2: discount factor */
        .epsilon0 = 0.5f,         /* Table 5.2: initial exploration factor */
        .epsilon_decay = 0.2f,    /* Table 5.2: "0.2 per 200 iteration" */
        .epsilon_period = 200u,   /* Table 5.2 */
        .decay = HH_QTABLE_DECAY_MULTIPLICATIVE, /* a rate: hh_qtable.h */
        .epsilon_min = 0.0f,      /* not in the thesis: no floor */
        .q_initial = 0.0f,        /* Alg. 11 line 2 gives no value */
    };
}

static bool in_unit(float x)
{
    return x >= 0.0f && x <= 1.0f; /* false for NaN */
}

static bool config_valid(const hh_qtable_config_t *c)
{
    return c->alpha > 0.0f && c->alpha <= 1.0f && c->gamma >= 0.0f && c->gamma < 1.0f &&
           in_unit(c->epsilon0) && in_unit(c->epsilon_decay) && c->epsilon_period >= 1u &&
           (unsigned)c->decay < (unsigned)HH_QTABLE_DECAY_COUNT && in_unit(c->epsilon_min) &&
           c->epsilon_min <= c->epsilon0 && isfinite(c->q_initial);
}

bool hh_qtable_init(hh_qtable_t *t, const hh_qtable_config_t *cfg, uint8_t k, float *q,
                    size_t q_len, uint16_t *visits, size_t visits_len)
{
    t->k = 0u;
    t->q = q;
    t->visits = visits;
    t->cfg = *cfg;
    t->iterations = 0u;
    t->epsilon = cfg->epsilon0;
    if (k < 1u || k > HH_QTABLE_HEURISTICS_MAX || q == NULL || visits == NULL ||
        q_len < HH_QTABLE_VALUES(k) || visits_len < HH_QTABLE_STATES || !config_valid(cfg)) {
        return false;
    }
    t->k = k;
    for (size_t i = 0; i < HH_QTABLE_VALUES(k); ++i) {
        q[i] = cfg->q_initial;
    }
    for (size_t s = 0; s < HH_QTABLE_STATES; ++s) {
        visits[s] = 0u;
    }
    return true;
}

static const float *row(const hh_qtable_t *t, uint16_t s)
{
    return &t->q[(size_t)s * t->k];
}

float hh_qtable_max(const hh_qtable_t *t, uint16_t s)
{
    if (t->k == 0u || s >= HH_QTABLE_STATES) {
        return 0.0f;
    }
    const float *q = row(t, s);
    float best = q[0];
    for (uint8_t h = 1; h < t->k; ++h) {
        if (q[h] > best) {
            best = q[h];
        }
    }
    return best;
}

uint8_t hh_qtable_greedy(const hh_qtable_t *t, uint16_t s, uint32_t random_word)
{
    if (t->k == 0u || s >= HH_QTABLE_STATES) {
        return 0u;
    }
    const float *q = row(t, s);
    const float best = hh_qtable_max(t, s);
    uint8_t ties = 0u;
    for (uint8_t h = 0; h < t->k; ++h) {
        ties = (uint8_t)(ties + (q[h] == best ? 1u : 0u));
    }
    /* Which of the tied heuristics, uniformly; Q is always finite, so ties ≥ 1. */
    uint8_t nth = hh_random_select(random_word, ties);
    for (uint8_t h = 0; h < t->k; ++h) {
        if (q[h] == best) {
            if (nth == 0u) {
                return h;
            }
            nth--;
        }
    }
    return 0u; /* not reached */
}

uint8_t hh_qtable_select(const hh_qtable_t *t, uint16_t s, uint32_t random_word)
{
    if (t->k == 0u) {
        return 0u;
    }
    uint32_t index_word = 0u;
    const bool explore = hh_qtable_explores(t->epsilon, random_word, &index_word);
    if (s >= HH_QTABLE_STATES || explore) {
        return hh_random_select(index_word, t->k); /* Alg. 11 line 7 */
    }
    return hh_qtable_greedy(t, s, index_word);     /* Alg. 11 line 5 */
}

/* Table 5.2's schedule: after every epsilon_period-th iteration. */
static void decay_epsilon(hh_qtable_t *t)
{
    t->epsilon = hh_qtable_epsilon_after(&t->cfg, t->epsilon, t->iterations);
}

float hh_qtable_epsilon_after(const hh_qtable_config_t *c, float epsilon, uint32_t iterations)
{
    if (c->epsilon_period == 0u || iterations % c->epsilon_period != 0u) {
        return epsilon;
    }
    float e = c->decay == HH_QTABLE_DECAY_SUBTRACTIVE ? epsilon - c->epsilon_decay
                                                      : epsilon * (1.0f - c->epsilon_decay);
    return e > c->epsilon_min ? e : c->epsilon_min;
}

bool hh_qtable_explores(float epsilon, uint32_t random_word, uint32_t *index_word)
{
    const float u = (float)(random_word >> 8) * HH_QTABLE_UNIT_SCALE;
    *index_word = hh_random_mix(random_word); /* independent of u's bits */
    return u < epsilon;
}

bool hh_qtable_update(hh_qtable_t *t, uint16_t s, uint8_t h, float r, uint16_t s_next)
{
    if (h >= t->k || s >= HH_QTABLE_STATES || s_next >= HH_QTABLE_STATES || !isfinite(r)) {
        return false;
    }
    float *q = &t->q[(size_t)s * t->k + h];
    const float alpha = t->cfg.alpha;
    /* Eq. 5.6 */
    const float updated = (1.0f - alpha) * *q + alpha * (r + t->cfg.gamma * hh_qtable_max(t, s_next));
    if (!isfinite(updated)) {
        return false;
    }
    *q = updated;
    if (t->visits[s] < HH_QTABLE_VISITS_MAX) {
        t->visits[s]++;
    }
    if (t->iterations < UINT32_MAX) {
        t->iterations++;
        decay_epsilon(t);
    }
    return true;
}

bool hh_qtable_set(hh_qtable_t *t, uint16_t s, uint8_t h, float value)
{
    if (h >= t->k || s >= HH_QTABLE_STATES || !isfinite(value)) {
        return false;
    }
    t->q[(size_t)s * t->k + h] = value;
    return true;
}

bool hh_qtable_restore_progress(hh_qtable_t *t, float epsilon, uint32_t iterations)
{
    if (t->k == 0u || !in_unit(epsilon) || epsilon < t->cfg.epsilon_min) {
        return false;
    }
    t->epsilon = epsilon;
    t->iterations = iterations;
    return true;
}

float hh_qtable_q(const hh_qtable_t *t, uint16_t s, uint8_t h)
{
    return (h < t->k && s < HH_QTABLE_STATES) ? row(t, s)[h] : 0.0f;
}

uint16_t hh_qtable_visits(const hh_qtable_t *t, uint16_t s)
{
    return (t->k != 0u && s < HH_QTABLE_STATES) ? t->visits[s] : 0u;
}

float hh_qtable_epsilon(const hh_qtable_t *t)
{
    return t->epsilon;
}

uint32_t hh_qtable_iterations(const hh_qtable_t *t)
{
    return t->iterations;
}

uint8_t hh_qtable_count(const hh_qtable_t *t)
{
    return t->k;
}
