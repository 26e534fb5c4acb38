/* Importance advising (see hh/hh_advice.h). */
#include "hh_advice.h"

#include <math.h>
#include <stddef.h>

#include "hh_random.h"

/* 2^-24: a word's top 24 bits as a uniform number in [0, 1). */
#define HH_ADVICE_UNIT_SCALE (1.0f / 16777216.0f)

hh_advice_config_t hh_advice_default_config(void)
{
    const hh_advice_config_t cfg = {
        .v = 0.5f,              /* not in the thesis (hh_advice.h) */
        .threshold = 1.0f,      /* not in the thesis (hh_advice.h) */
        .reply_window_ms = 150u, /* three control ticks */
    };
    return cfg;
}

float hh_advice_ask_probability(const hh_advice_config_t *cfg, uint16_t visits)
{
    if (visits == 0u) {
        return 1.0f; /* Alg. 12 line 4: a state never observed */
    }
    return powf(1.0f + cfg->v, -sqrtf((float)visits)); /* Eq. 5.7 */
}

static float unit_of(uint32_t word) { return (float)(word >> 8) * HH_ADVICE_UNIT_SCALE; }

bool hh_advice_should_ask(const hh_advice_config_t *cfg, uint16_t visits, uint32_t random_word)
{
    if (visits == 0u) {
        return true;
    }
    return unit_of(random_word) < hh_advice_ask_probability(cfg, visits); /* Alg. 12 line 8 */
}

float hh_advice_importance(const hh_qtable_t *t, uint16_t s)
{
    const uint8_t k = hh_qtable_count(t);
    if (k == 0u || s >= HH_QTABLE_STATES) {
        return 0.0f;
    }
    float hi = hh_qtable_q(t, s, 0u);
    float lo = hi;
    for (uint8_t h = 1; h < k; ++h) {
        const float q = hh_qtable_q(t, s, h);
        hi = q > hi ? q : hi;
        lo = q < lo ? q : lo;
    }
    return hi - lo; /* Eq. 5.8 */
}

bool hh_advice_answers(const hh_advice_config_t *cfg, const hh_qtable_t *t, uint16_t s)
{
    return hh_advice_importance(t, s) > cfg->threshold; /* Eq. 5.9 */
}

void hh_advice_open(hh_advice_request_t *r, const hh_advice_config_t *cfg, uint16_t s, uint32_t now_ms)
{
    *r = (hh_advice_request_t){ .open = true,
                                .state = s,
                                .deadline_ms = now_ms + cfg->reply_window_ms,
                                .answers = 0u,
                                .best = 0u,
                                .best_value = 0.0f,
                                .best_ties = 0u };
}

bool hh_advice_offer(hh_advice_request_t *r, uint16_t s, const float *row, uint8_t k, uint8_t k_self,
                     uint32_t now_ms, uint32_t random_word)
{
    if (!r->open || s != r->state || (int32_t)(now_ms - r->deadline_ms) > 0 || k == 0u || k != k_self) {
        return false;
    }
    for (uint8_t h = 0; h < k; ++h) {
        if (!isfinite(row[h])) {
            return false;
        }
    }
    /* π_i(s): the adviser's argmax, ties at random. */
    float value = row[0];
    for (uint8_t h = 1; h < k; ++h) {
        value = row[h] > value ? row[h] : value;
    }
    uint8_t ties = 0u;
    for (uint8_t h = 0; h < k; ++h) {
        ties = (uint8_t)(ties + (row[h] == value ? 1u : 0u));
    }
    uint8_t nth = hh_random_select(random_word, ties);
    uint8_t pi = 0u;
    for (uint8_t h = 0; h < k; ++h) {
        if (row[h] == value && nth-- == 0u) {
            pi = h;
            break;
        }
    }
    /* Keep the answer of largest value; among equal values each answer is
     * kept with equal probability (reservoir sampling of size one). */
    const uint32_t coin = hh_random_mix(random_word);
    if (r->answers == 0u || value > r->best_value) {
        r->best = pi;
        r->best_value = value;
        r->best_ties = 1u;
    } else if (value == r->best_value) {
        r->best_ties++;
        if (hh_random_select(coin, r->best_ties) == 0u) {
            r->best = pi;
        }
    }
    r->answers++;
    return true;
}

bool hh_advice_due(const hh_advice_request_t *r, uint32_t now_ms)
{
    return r->open && (int32_t)(now_ms - r->deadline_ms) >= 0;
}

uint8_t hh_advice_choose(hh_advice_request_t *r, const hh_qtable_t *t, uint32_t random_word, bool *advised)
{
    r->open = false;
    if (r->answers == 0u) {
        *advised = false;
        return hh_qtable_select(t, r->state, random_word); /* Alg. 12 line 20 */
    }
    *advised = true;
    const uint8_t k = hh_qtable_count(t);
    if (k == 0u) {
        return 0u;
    }
    /* Alg. 12 line 18: ε-greedy on Π_a, the ε coin as Alg. 11's. */
    if (unit_of(random_word) < hh_qtable_epsilon(t)) {
        return hh_random_select(hh_random_mix(random_word), k);
    }
    return r->best;
}
