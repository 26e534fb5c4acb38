/* Tests for firmware/hh/hh_advice.c: Eq. 5.7's ask probability by hand and
 * its frequency over many words; Eq. 5.8 and 5.9 on a hand-made table; the
 * request window; the choice over answers (the best-valued answer, ε-greedy
 * as Alg. 12 line 18) and without answers (the table's own). Built against
 * firmware/hh alone (the domain barrier). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "hh_advice.h"
#include "rng_for_tests.h"

#define K4 4u

static float g_q[HH_QTABLE_VALUES(K4)];
static uint16_t g_visits[HH_QTABLE_STATES];

static void init_table(hh_qtable_t *t, float epsilon)
{
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon0 = epsilon;
    assert_true(hh_qtable_init(t, &c, K4, g_q, HH_QTABLE_VALUES(K4), g_visits, HH_QTABLE_STATES));
}

static void test_default_config_is_the_stated_reading(void **state)
{
    (void)state;
    const hh_advice_config_t c = hh_advice_default_config();
    assert_true(c.v == 0.5f && c.threshold == 1.0f);
    assert_int_equal(c.reply_window_ms, 150);
}

static void test_eq_5_7_by_hand(void **state)
{
    (void)state;
    const hh_advice_config_t c = hh_advice_default_config();
    assert_true(hh_advice_ask_probability(&c, 0u) == 1.0f); /* never observed: always (Alg. 12 line 4) */
    assert_true(fabsf(hh_advice_ask_probability(&c, 1u) - 1.0f / 1.5f) < 1e-6f);
    assert_true(fabsf(hh_advice_ask_probability(&c, 4u) - 1.0f / 2.25f) < 1e-6f);   /* 1.5^-2 */
    assert_true(fabsf(hh_advice_ask_probability(&c, 16u) - powf(1.5f, -4.0f)) < 1e-6f);
    assert_true(hh_advice_ask_probability(&c, 145u) < 0.01f);
    hh_advice_config_t big = c;
    big.v = 2.0f;
    assert_true(fabsf(hh_advice_ask_probability(&big, 9u) - 1.0f / 27.0f) < 1e-6f); /* 3^-3 */
    /* A state never observed asks whatever the word. */
    assert_true(hh_advice_should_ask(&c, 0u, 0xFFFFFFFFu));
}

static void test_ask_frequency_follows_eq_5_7(void **state)
{
    (void)state;
    const hh_advice_config_t c = hh_advice_default_config();
    const uint16_t visits[] = { 1u, 4u, 25u, 100u };
    uint32_t rng = 2024u;
    for (size_t i = 0; i < sizeof visits / sizeof visits[0]; ++i) {
        const unsigned n = 40000u;
        unsigned asked = 0u;
        for (unsigned k = 0; k < n; ++k) {
            asked += hh_advice_should_ask(&c, visits[i], xorshift32(&rng)) ? 1u : 0u;
        }
        assert_binomial(asked, n, pow(1.5, -sqrt((double)visits[i])));
    }
}

static void test_eq_5_8_and_5_9_on_a_hand_table(void **state)
{
    (void)state;
    hh_qtable_t t;
    init_table(&t, 0.0f);
    const hh_advice_config_t c = hh_advice_default_config();
    /* State 7: Q = 2, 5, 3.5, 4 → I = 5 − 2 = 3 > 1: answers. */
    const float row7[K4] = { 2.0f, 5.0f, 3.5f, 4.0f };
    for (uint8_t h = 0; h < K4; ++h) {
        assert_true(hh_qtable_set(&t, 7u, h, row7[h]));
    }
    assert_true(fabsf(hh_advice_importance(&t, 7u) - 3.0f) < 1e-6f);
    assert_true(hh_advice_answers(&c, &t, 7u));
    /* State 8: Q = 1, 1.5, 1.2, 1.9 → I = 0.9 ≤ 1: silent. */
    const float row8[K4] = { 1.0f, 1.5f, 1.2f, 1.9f };
    for (uint8_t h = 0; h < K4; ++h) {
        assert_true(hh_qtable_set(&t, 8u, h, row8[h]));
    }
    assert_true(fabsf(hh_advice_importance(&t, 8u) - 0.9f) < 1e-6f);
    assert_false(hh_advice_answers(&c, &t, 8u));
    /* A state never updated: I = 0, never answered. */
    assert_true(hh_advice_importance(&t, 9u) == 0.0f);
    assert_false(hh_advice_answers(&c, &t, 9u));
    assert_true(hh_advice_importance(&t, HH_QTABLE_STATES) == 0.0f);
}

static void test_the_choice_is_the_best_valued_answers_heuristic(void **state)
{
    (void)state;
    hh_qtable_t t;
    init_table(&t, 0.0f); /* ε = 0: greedy over the answers */
    const hh_advice_config_t c = hh_advice_default_config();
    hh_advice_request_t r;
    hh_advice_open(&r, &c, 42u, 1000u);
    const float a1[K4] = { 1.0f, 3.0f, 2.0f, 0.0f }; /* advises 1, value 3 */
    const float a2[K4] = { 6.0f, 0.0f, 0.0f, 0.0f }; /* advises 0, value 6 */
    const float a3[K4] = { 0.0f, 0.0f, 4.0f, 0.0f }; /* advises 2, value 4 */
    assert_true(hh_advice_offer(&r, 42u, a1, K4, K4, 1010u, 1u));
    assert_true(hh_advice_offer(&r, 42u, a2, K4, K4, 1050u, 2u));
    assert_true(hh_advice_offer(&r, 42u, a3, K4, K4, 1150u, 3u)); /* the window's last ms */
    assert_false(hh_advice_offer(&r, 42u, a3, K4, K4, 1151u, 3u)); /* after it */
    assert_false(hh_advice_offer(&r, 43u, a3, K4, K4, 1100u, 3u)); /* another state */
    assert_false(hh_advice_offer(&r, 42u, a3, 3u, K4, 1100u, 3u)); /* another set's row */
    const float bad[K4] = { NAN, 0.0f, 0.0f, 0.0f };
    assert_false(hh_advice_offer(&r, 42u, bad, K4, K4, 1100u, 3u));
    assert_int_equal(r.answers, 3);
    assert_false(hh_advice_due(&r, 1149u));
    assert_true(hh_advice_due(&r, 1150u));
    bool advised = false;
    assert_int_equal(hh_advice_choose(&r, &t, 0xFFFFFFFFu, &advised), 0);
    assert_true(advised);
    assert_false(r.open);
}

static void test_with_answers_epsilon_explores_over_the_whole_set(void **state)
{
    (void)state;
    hh_qtable_t t;
    init_table(&t, 0.5f);
    const hh_advice_config_t c = hh_advice_default_config();
    const float a[K4] = { 0.0f, 0.0f, 0.0f, 9.0f }; /* advises 3 */
    uint32_t rng = 31u;
    unsigned counts[K4] = { 0u, 0u, 0u, 0u };
    const unsigned n = 20000u;
    for (unsigned i = 0; i < n; ++i) {
        hh_advice_request_t r;
        hh_advice_open(&r, &c, 5u, 0u);
        assert_true(hh_advice_offer(&r, 5u, a, K4, K4, 10u, xorshift32(&rng)));
        bool advised = false;
        counts[hh_advice_choose(&r, &t, xorshift32(&rng), &advised)]++;
        assert_true(advised);
    }
    /* ε = 0.5: heuristic 3 with 0.5 + 0.5/4, each other with 0.5/4. */
    assert_binomial(counts[3], n, 0.625);
    for (uint8_t h = 0; h < 3u; ++h) {
        assert_binomial(counts[h], n, 0.125);
    }
}

static void test_ties_among_answers_are_broken_at_random(void **state)
{
    (void)state;
    hh_qtable_t t;
    init_table(&t, 0.0f);
    const hh_advice_config_t c = hh_advice_default_config();
    const float a0[K4] = { 5.0f, 0.0f, 0.0f, 0.0f };
    const float a2[K4] = { 0.0f, 0.0f, 5.0f, 0.0f };
    uint32_t rng = 77u;
    unsigned zero = 0u;
    const unsigned n = 20000u;
    for (unsigned i = 0; i < n; ++i) {
        hh_advice_request_t r;
        hh_advice_open(&r, &c, 1u, 0u);
        (void)hh_advice_offer(&r, 1u, a0, K4, K4, 0u, xorshift32(&rng));
        (void)hh_advice_offer(&r, 1u, a2, K4, K4, 0u, xorshift32(&rng));
        bool advised = false;
        zero += hh_advice_choose(&r, &t, xorshift32(&rng), &advised) == 0u ? 1u : 0u;
    }
    assert_binomial(zero, n, 0.5);
}

static void test_without_answers_the_choice_is_the_tables_own(void **state)
{
    (void)state;
    hh_qtable_t t;
    init_table(&t, 0.0f);
    assert_true(hh_qtable_set(&t, 11u, 2u, 1.0f)); /* greedy in 11: heuristic 2 */
    const hh_advice_config_t c = hh_advice_default_config();
    hh_advice_request_t r;
    hh_advice_open(&r, &c, 11u, 0u);
    bool advised = true;
    assert_int_equal(hh_advice_choose(&r, &t, 12345u, &advised), 2);
    assert_false(advised);
    /* A closed request takes no more answers. */
    const float a[K4] = { 9.0f, 0.0f, 0.0f, 0.0f };
    assert_false(hh_advice_offer(&r, 11u, a, K4, K4, 10u, 1u));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_is_the_stated_reading),
        cmocka_unit_test(test_eq_5_7_by_hand),
        cmocka_unit_test(test_ask_frequency_follows_eq_5_7),
        cmocka_unit_test(test_eq_5_8_and_5_9_on_a_hand_table),
        cmocka_unit_test(test_the_choice_is_the_best_valued_answers_heuristic),
        cmocka_unit_test(test_with_answers_epsilon_explores_over_the_whole_set),
        cmocka_unit_test(test_ties_among_answers_are_broken_at_random),
        cmocka_unit_test(test_without_answers_the_choice_is_the_tables_own),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
