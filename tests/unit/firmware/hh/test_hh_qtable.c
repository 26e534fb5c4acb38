/* Tests for firmware/hh/hh_qtable.c: Table 5.2 defaults, Eq. 5.6 by hand,
 * the ε schedule by hand under both readings, restored progress, ε-greedy
 * and tie frequencies within a few σ, N(s) saturation, bad inputs ignored,
 * a chain MDP whose optimum is computed by value iteration, and a problem
 * at the domain's scale. Built against firmware/hh alone: no HAL or behaviour header is
 * reachable (the domain barrier, DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <string.h>

#include "hh_qtable.h"
#include "rng_for_tests.h"

#define K8 8u

/* The tests' storage: big, so static (the firmware's rule is the caller's
 * storage; a test is the caller). One table at a time. */
static float g_q[HH_QTABLE_VALUES(HH_QTABLE_HEURISTICS_MAX)];
static uint16_t g_visits[HH_QTABLE_STATES];

static void init_table(hh_qtable_t *t, const hh_qtable_config_t *cfg, uint8_t k)
{
    assert_true(hh_qtable_init(t, cfg, k, g_q, HH_QTABLE_VALUES(k), g_visits, HH_QTABLE_STATES));
}

static void test_default_config_is_table_5_2_with_the_stated_readings(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    assert_true(c.alpha == 0.01f && c.gamma == 0.7f && c.epsilon0 == 0.5f);
    assert_true(c.epsilon_decay == 0.2f && c.epsilon_period == 200u);
    assert_int_equal(c.decay, HH_QTABLE_DECAY_MULTIPLICATIVE);
    assert_true(c.epsilon_min == 0.0f && c.q_initial == 0.0f);
}

static void test_a_table_of_8_heuristics_takes_278528_bytes(void **state)
{
    (void)state;
    /* 2^13 states × 8 float Q + 2^13 uint16 N(s) = 262144 + 16384 B. */
    assert_int_equal(HH_QTABLE_STATES, 8192);
    assert_int_equal(HH_QTABLE_BYTES(8), 278528);
    assert_int_equal(HH_QTABLE_VALUES(8) * sizeof(float) + sizeof g_visits, 278528);
}

static void test_init_fills_the_callers_storage(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.q_initial = 2.5f;
    memset(g_visits, 0xAB, sizeof g_visits);
    hh_qtable_t t;
    init_table(&t, &c, 5u);
    assert_int_equal(hh_qtable_count(&t), 5);
    for (size_t i = 0; i < HH_QTABLE_VALUES(5); ++i) {
        assert_true(g_q[i] == 2.5f);
    }
    for (size_t s = 0; s < HH_QTABLE_STATES; ++s) {
        assert_int_equal(g_visits[s], 0);
    }
    assert_true(hh_qtable_epsilon(&t) == 0.5f);
    assert_int_equal(hh_qtable_iterations(&t), 0);
}

static void test_init_rejects_bad_heuristic_counts_storage_and_configs(void **state)
{
    (void)state;
    const hh_qtable_config_t good = hh_qtable_default_config();
    hh_qtable_t t;
    const size_t n8 = HH_QTABLE_VALUES(8);
    assert_false(hh_qtable_init(&t, &good, 0u, g_q, n8, g_visits, HH_QTABLE_STATES));
    assert_false(hh_qtable_init(&t, &good, 17u, g_q, sizeof g_q / sizeof g_q[0], g_visits,
                                HH_QTABLE_STATES));
    assert_false(hh_qtable_init(&t, &good, 8u, g_q, n8 - 1u, g_visits, HH_QTABLE_STATES));
    assert_false(hh_qtable_init(&t, &good, 8u, g_q, n8, g_visits, HH_QTABLE_STATES - 1u));
    assert_false(hh_qtable_init(&t, &good, 8u, NULL, n8, g_visits, HH_QTABLE_STATES));
    assert_false(hh_qtable_init(&t, &good, 8u, g_q, n8, NULL, HH_QTABLE_STATES));
    hh_qtable_config_t c = good;
    c.alpha = 0.0f;
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));
    c = good;
    c.gamma = 1.0f; /* infinite horizon: Q would be unbounded */
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));
    c = good;
    c.epsilon0 = NAN;
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));
    c = good;
    c.epsilon_period = 0u;
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));
    c = good;
    c.epsilon_min = 0.6f; /* above ε0 */
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));
    c = good;
    c.q_initial = INFINITY;
    assert_false(hh_qtable_init(&t, &c, 8u, g_q, n8, g_visits, HH_QTABLE_STATES));

    /* A failed table does nothing. */
    assert_int_equal(hh_qtable_count(&t), 0);
    assert_false(hh_qtable_update(&t, 0u, 0u, 1.0f, 0u));
    assert_int_equal(hh_qtable_select(&t, 0u, 12345u), 0);
    assert_true(hh_qtable_q(&t, 0u, 0u) == 0.0f);
    assert_int_equal(hh_qtable_visits(&t, 0u), 0);
}

static void test_eq_5_6_updates_by_hand(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, K8);
    const double a = 0.01, g = 0.7;

    /* From Q = 0 into a fresh state: Q = α r. */
    assert_true(hh_qtable_update(&t, 10u, 3u, 2.0f, 11u));
    double q10 = a * 2.0;
    assert_float_equal(hh_qtable_q(&t, 10u, 3u), q10, 1e-7);

    /* Into itself: the max over s' = s includes the Q just learnt. */
    assert_true(hh_qtable_update(&t, 10u, 3u, 1.0f, 10u));
    q10 = (1.0 - a) * q10 + a * (1.0 + g * q10);
    assert_float_equal(hh_qtable_q(&t, 10u, 3u), q10, 1e-7); /* 0.02994 */

    /* Bootstrapping from a state whose best heuristic is worth 2: Q(20, ·)
     * = {0.5, 2, -1, ...}; from Q = 1 with r = 0: 0.99 + 0.01·1.4 = 1.004. */
    assert_true(hh_qtable_set(&t, 20u, 0u, 0.5f));
    assert_true(hh_qtable_set(&t, 20u, 4u, 2.0f));
    assert_true(hh_qtable_set(&t, 20u, 7u, -1.0f));
    assert_true(hh_qtable_set(&t, 30u, 1u, 1.0f));
    assert_true(hh_qtable_update(&t, 30u, 1u, 0.0f, 20u));
    assert_float_equal(hh_qtable_q(&t, 30u, 1u), 1.004, 1e-6);
    assert_float_equal(hh_qtable_max(&t, 20u), 2.0f, 0.0f);

    /* A negative reward pulls Q down: 0.99·1.004 + 0.01·(−3 + 0.7·2). */
    assert_true(hh_qtable_update(&t, 30u, 1u, -3.0f, 20u));
    assert_float_equal(hh_qtable_q(&t, 30u, 1u), 0.99 * 1.004 + 0.01 * (-3.0 + 1.4), 1e-6);

    /* Only the pair that ran moved. */
    assert_true(hh_qtable_q(&t, 30u, 0u) == 0.0f && hh_qtable_q(&t, 10u, 2u) == 0.0f);
    assert_int_equal(hh_qtable_iterations(&t), 4);
}

/* n iterations that only move the count (and so ε). */
static void run_updates(hh_qtable_t *t, unsigned n)
{
    for (unsigned i = 0; i < n; ++i) {
        assert_true(hh_qtable_update(t, 1u, 0u, 1.0f, 2u));
    }
}

static void test_epsilon_falls_by_a_fifth_after_every_200_iterations(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, K8);
    /* 0.5 for iterations 0-199, 0.4 for 200-399, 0.32, 0.256, 0.2048 ... */
    double expected = 0.5;
    for (unsigned period = 0; period < 74u; ++period) { /* to 14800, past §5.5.1's 14700 */
        assert_float_equal(hh_qtable_epsilon(&t), expected, 1e-5 * expected); /* ≤ 74 float roundings */
        run_updates(&t, 199u);
        assert_float_equal(hh_qtable_epsilon(&t), expected, 1e-5 * expected); /* not yet */
        run_updates(&t, 1u);
        expected *= 0.8;
    }
    assert_float_equal(hh_qtable_epsilon(&t), 0.5 * pow(0.8, 74.0), 1e-5 * 0.5 * pow(0.8, 74.0));
    assert_true(hh_qtable_epsilon(&t) > 0.0f); /* no floor needed in a run */
}

static void test_subtractive_reading_reaches_zero_at_iteration_600(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.decay = HH_QTABLE_DECAY_SUBTRACTIVE;
    hh_qtable_t t;
    init_table(&t, &c, K8);
    const float expected[] = { 0.5f, 0.3f, 0.1f, 0.0f, 0.0f };
    for (unsigned p = 0; p < 5u; ++p) {
        assert_float_equal(hh_qtable_epsilon(&t), expected[p], 1e-6);
        run_updates(&t, 200u);
    }
    /* With a floor, ε stops there. */
    c.epsilon_min = 0.05f;
    init_table(&t, &c, K8);
    run_updates(&t, 600u);
    assert_true(hh_qtable_epsilon(&t) == 0.05f);
}

static void test_a_floor_holds_the_multiplicative_schedule(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon_min = 0.3f;
    hh_qtable_t t;
    init_table(&t, &c, K8);
    run_updates(&t, 400u); /* 0.5 → 0.4 → 0.32 */
    assert_float_equal(hh_qtable_epsilon(&t), 0.32f, 1e-6);
    run_updates(&t, 200u); /* 0.256 < 0.3 */
    assert_true(hh_qtable_epsilon(&t) == 0.3f);
}

/* Counts of select() over n words in state s. */
static void count_selections(const hh_qtable_t *t, uint16_t s, unsigned n, uint32_t seed,
                             unsigned counts[HH_QTABLE_HEURISTICS_MAX])
{
    memset(counts, 0, HH_QTABLE_HEURISTICS_MAX * sizeof counts[0]);
    for (unsigned i = 0; i < n; ++i) {
        counts[hh_qtable_select(t, s, xorshift32(&seed))]++;
    }
}

static void test_restored_progress_continues_the_epsilon_schedule(void **state)
{
    (void)state;
    /* A learner that ran 650 iterations, and a fresh one told where it
     * stopped: both decay next at iteration 800, to the same ε. */
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, K8);
    for (unsigned i = 0; i < 650u; ++i) {
        assert_true(hh_qtable_update(&t, 0u, 0u, 0.0f, 0u));
    }
    const float eps650 = hh_qtable_epsilon(&t); /* 0.5·0.8^3 */
    assert_true(hh_qtable_init(&t, &c, K8, g_q, HH_QTABLE_VALUES(K8), g_visits, HH_QTABLE_STATES));
    assert_true(hh_qtable_restore_progress(&t, eps650, 650u));
    assert_true(hh_qtable_epsilon(&t) == eps650);
    assert_int_equal(hh_qtable_iterations(&t), 650);
    for (unsigned i = 650u; i < 799u; ++i) {
        assert_true(hh_qtable_update(&t, 0u, 0u, 0.0f, 0u));
    }
    assert_true(hh_qtable_epsilon(&t) == eps650);
    assert_true(hh_qtable_update(&t, 0u, 0u, 0.0f, 0u));
    assert_true(hh_qtable_epsilon(&t) == eps650 * (1.0f - c.epsilon_decay));
}

static void test_restore_progress_refuses_an_epsilon_out_of_range(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon_min = 0.1f;
    hh_qtable_t t;
    init_table(&t, &c, K8);
    const float nan = (float)NAN;
    const float bad[] = { 0.05f, -1.0f, 1.5f, nan, (float)INFINITY };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
        assert_false(hh_qtable_restore_progress(&t, bad[i], 7u));
        assert_true(hh_qtable_epsilon(&t) == 0.5f);
        assert_int_equal(hh_qtable_iterations(&t), 0);
    }
    assert_true(hh_qtable_restore_progress(&t, 0.1f, 7u)); /* the floor itself */
    assert_true(hh_qtable_restore_progress(&t, 1.0f, 7u));
    hh_qtable_t dead;
    assert_false(hh_qtable_init(&dead, &c, 0u, g_q, HH_QTABLE_VALUES(K8), g_visits, HH_QTABLE_STATES));
    assert_false(hh_qtable_restore_progress(&dead, 0.5f, 7u));
}

static void test_epsilon_greedy_frequencies_follow_alg_11(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, K8);
    assert_true(hh_qtable_set(&t, 77u, 5u, 1.0f)); /* the one best heuristic */
    const unsigned n = 80000u;
    unsigned counts[HH_QTABLE_HEURISTICS_MAX];

    /* ε = 0.5: best 1 − ε + ε/k = 0.5625, every other ε/k = 0.0625. */
    count_selections(&t, 77u, n, 2024u, counts);
    for (uint8_t h = 0; h < K8; ++h) {
        assert_binomial(counts[h], n, h == 5u ? 0.5625 : 0.0625);
    }
    /* After 400 iterations elsewhere, ε = 0.32: best 0.72, others 0.04. */
    for (unsigned i = 0; i < 400u; ++i) {
        assert_true(hh_qtable_update(&t, 1u, 0u, 0.0f, 1u));
    }
    assert_float_equal(hh_qtable_epsilon(&t), 0.32f, 1e-6);
    count_selections(&t, 77u, n, 99u, counts);
    for (uint8_t h = 0; h < K8; ++h) {
        assert_binomial(counts[h], n, h == 5u ? 0.68 + 0.04 : 0.04);
    }
}

static void test_epsilon_zero_is_always_greedy(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon0 = 0.0f;
    hh_qtable_t t;
    init_table(&t, &c, K8);
    assert_true(hh_qtable_set(&t, 3u, 6u, 0.001f));
    unsigned counts[HH_QTABLE_HEURISTICS_MAX];
    count_selections(&t, 3u, 20000u, 7u, counts);
    assert_int_equal(counts[6], 20000);
}

static void test_greedy_ties_are_broken_uniformly_never_by_index(void **state)
{
    (void)state;
    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon0 = 0.0f;
    hh_qtable_t t;
    init_table(&t, &c, K8);
    /* Q(9, ·) = 1 except heuristics 1, 4 and 6 at 2: each 1/3. */
    for (uint8_t h = 0; h < K8; ++h) {
        assert_true(hh_qtable_set(&t, 9u, h, (h == 1u || h == 4u || h == 6u) ? 2.0f : 1.0f));
    }
    const unsigned n = 60000u;
    unsigned counts[HH_QTABLE_HEURISTICS_MAX];
    count_selections(&t, 9u, n, 31337u, counts);
    for (uint8_t h = 0; h < K8; ++h) {
        if (h == 1u || h == 4u || h == 6u) {
            assert_binomial(counts[h], n, 1.0 / 3.0);
        } else {
            assert_int_equal(counts[h], 0);
        }
    }
    /* A state never seen: all 8 tie at q_initial, each 1/8 (a lowest-index
     * rule would give heuristic 0 every time). */
    count_selections(&t, 4000u, n, 5u, counts);
    for (uint8_t h = 0; h < K8; ++h) {
        assert_binomial(counts[h], n, 1.0 / 8.0);
    }
}

static void test_visits_count_updates_from_a_state_and_saturate(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, K8);
    for (unsigned i = 0; i < 3u; ++i) {
        assert_true(hh_qtable_update(&t, 8191u, (uint8_t)i, 1.0f, 0u));
    }
    assert_int_equal(hh_qtable_visits(&t, 8191u), 3);
    assert_int_equal(hh_qtable_visits(&t, 0u), 0); /* s' is not a visit */
    for (unsigned i = 0; i < 70000u; ++i) {
        assert_true(hh_qtable_update(&t, 8191u, 0u, 1.0f, 0u));
    }
    assert_int_equal(hh_qtable_visits(&t, 8191u), HH_QTABLE_VISITS_MAX);
    assert_int_equal(hh_qtable_iterations(&t), 70003); /* learning goes on */
}

static void test_bad_inputs_are_ignored(void **state)
{
    (void)state;
    const hh_qtable_config_t c = hh_qtable_default_config();
    hh_qtable_t t;
    init_table(&t, &c, 6u);
    assert_true(hh_qtable_set(&t, 2u, 1u, FLT_MAX));
    static float q_before[HH_QTABLE_VALUES(6)];
    memcpy(q_before, g_q, sizeof q_before);
    const hh_qtable_t t_before = t;

    assert_false(hh_qtable_update(&t, HH_QTABLE_STATES, 0u, 1.0f, 0u)); /* s ≥ 2^13 */
    assert_false(hh_qtable_update(&t, 0xFFFFu, 0u, 1.0f, 0u));
    assert_false(hh_qtable_update(&t, 0u, 0u, 1.0f, HH_QTABLE_STATES)); /* s' ≥ 2^13 */
    assert_false(hh_qtable_update(&t, 0u, 6u, 1.0f, 0u));               /* h ≥ k */
    assert_false(hh_qtable_update(&t, 0u, 0xFFu, 1.0f, 0u));
    assert_false(hh_qtable_update(&t, 0u, 0u, NAN, 0u));
    assert_false(hh_qtable_update(&t, 0u, 0u, INFINITY, 0u));
    assert_false(hh_qtable_update(&t, 0u, 0u, -INFINITY, 0u));
    assert_false(hh_qtable_update(&t, 0u, 0u, FLT_MAX, 2u)); /* r + γ max Q overflows */
    assert_false(hh_qtable_set(&t, 0u, 0u, NAN));
    assert_false(hh_qtable_set(&t, HH_QTABLE_STATES, 0u, 1.0f));
    assert_false(hh_qtable_set(&t, 0u, 6u, 1.0f));

    assert_memory_equal(g_q, q_before, sizeof q_before);
    for (size_t s = 0; s < HH_QTABLE_STATES; ++s) {
        assert_int_equal(g_visits[s], 0);
    }
    assert_int_equal(t.iterations, t_before.iterations);
    assert_true(t.epsilon == t_before.epsilon);
    assert_true(hh_qtable_q(&t, HH_QTABLE_STATES, 0u) == 0.0f && hh_qtable_q(&t, 0u, 6u) == 0.0f);
    assert_int_equal(hh_qtable_visits(&t, HH_QTABLE_STATES), 0);
    /* Selecting in an unknown state still names a heuristic in range. */
    uint32_t seed = 3u;
    for (unsigned i = 0; i < 1000u; ++i) {
        assert_true(hh_qtable_select(&t, 0xFFFFu, xorshift32(&seed)) < 6u);
    }
}

/* ---- A chain MDP, solved -------------------------------------------------
 * States 0..3 in a row. Heuristic 0 steps left (at 0 it stays and earns
 * 0.05), 1 steps right (from 3 it earns 1 and goes back to 0), 2 stays and
 * earns 0.02. The optimum, by value iteration with γ = 0.7, steps right
 * everywhere although at state 0 "left" pays now and "right" pays only four
 * steps later: a learner without Eq. 5.6's bootstrap would not find it. */
#define CHAIN_N 4u
#define CHAIN_K 3u

static void chain_step(unsigned s, unsigned h, unsigned *next, double *r)
{
    *r = 0.0;
    if (h == 0u) {
        *next = s == 0u ? 0u : s - 1u;
        *r = s == 0u ? 0.05 : 0.0;
    } else if (h == 1u) {
        *next = s + 1u < CHAIN_N ? s + 1u : 0u;
        *r = s + 1u < CHAIN_N ? 0.0 : 1.0;
    } else {
        *next = s;
        *r = 0.02;
    }
}

static void chain_value_iteration(double q[CHAIN_N][CHAIN_K], double gamma)
{
    memset(q, 0, sizeof(double) * CHAIN_N * CHAIN_K);
    for (int sweep = 0; sweep < 500; ++sweep) {
        for (unsigned s = 0; s < CHAIN_N; ++s) {
            for (unsigned h = 0; h < CHAIN_K; ++h) {
                unsigned nx;
                double r;
                chain_step(s, h, &nx, &r);
                double best = q[nx][0];
                for (unsigned b = 1; b < CHAIN_K; ++b) {
                    best = fmax(best, q[nx][b]);
                }
                q[s][h] = r + gamma * best;
            }
        }
    }
}

static void test_a_chain_mdp_is_solved_with_table_5_2_alpha_and_gamma(void **state)
{
    (void)state;
    double q_star[CHAIN_N][CHAIN_K];
    chain_value_iteration(q_star, 0.7);
    assert_true(q_star[0][1] > q_star[0][0] && q_star[0][0] > q_star[0][2]); /* not myopic */

    hh_qtable_config_t c = hh_qtable_default_config();
    c.epsilon_decay = 0.0f; /* a constant ε = 0.5 keeps every pair in use */
    hh_qtable_t t;
    init_table(&t, &c, CHAIN_K);
    uint32_t seed = 42u;
    unsigned s = 0u;
    for (unsigned i = 0; i < 200000u; ++i) {
        const uint8_t h = hh_qtable_select(&t, (uint16_t)s, xorshift32(&seed));
        unsigned nx;
        double r;
        chain_step(s, h, &nx, &r);
        assert_true(hh_qtable_update(&t, (uint16_t)s, h, (float)r, (uint16_t)nx));
        s = nx;
    }
    for (unsigned st = 0; st < CHAIN_N; ++st) {
        assert_int_equal(hh_qtable_greedy(&t, (uint16_t)st, 0u), 1); /* right, everywhere */
        for (unsigned h = 0; h < CHAIN_K; ++h) {
            assert_float_equal(hh_qtable_q(&t, (uint16_t)st, (uint8_t)h), q_star[st][h], 0.01);
        }
    }
}

/* ---- The domain's scale --------------------------------------------------
 * 8 heuristics; 40 states at random 13-bit indices, visited with Zipf
 * shares (1/rank, the top state 23 %, the top ten 68 %); a state persists
 * to the next interval with probability 0.7, else the next is drawn from
 * the shares, whatever ran (a swarm's state changes mostly by itself). In
 * each state the 8 heuristics' mean rewards are b·(1 + j/7), j a random
 * permutation of 0..7, b in [0.02, 0.06] m² per 1 s interval (a robot
 * cleans at most 0.0745 m²/s): the best earns twice the worst and the
 * second best 1/7 of b less. Rewards are noisy: ×(1 + 0.3 N(0, 1)), ≥ 0. */
#define DOM_STATES 40u
#define DOM_TOP 10u      /* "most visited": the top ten by share */
#define DOM_STAY 0.7

typedef struct domain {
    uint16_t state[DOM_STATES];
    double share[DOM_STATES];
    double mean[DOM_STATES][K8];
    uint8_t best[DOM_STATES];
} domain_t;

static void domain_make(domain_t *d, uint32_t *rng)
{
    double total = 0.0;
    const uint32_t base = xorshift32(rng);
    for (unsigned i = 0; i < DOM_STATES; ++i) {
        /* distinct indices: an odd stride is a permutation mod 2^13 */
        d->state[i] = (uint16_t)((base + i * 2731u) % HH_QTABLE_STATES);
        d->share[i] = 1.0 / (double)(i + 1u);
        total += d->share[i];
    }
    for (unsigned i = 0; i < DOM_STATES; ++i) {
        d->share[i] /= total;
        const double b = 0.02 + 0.04 * unit01(rng);
        unsigned perm[K8];
        for (unsigned j = 0; j < K8; ++j) {
            perm[j] = j;
        }
        for (unsigned j = K8 - 1u; j > 0u; --j) {
            const unsigned r = xorshift32(rng) % (j + 1u);
            const unsigned tmp = perm[j];
            perm[j] = perm[r];
            perm[r] = tmp;
        }
        for (unsigned h = 0; h < K8; ++h) {
            d->mean[i][h] = b * (1.0 + (double)perm[h] / 7.0);
            if (perm[h] == K8 - 1u) {
                d->best[i] = (uint8_t)h;
            }
        }
    }
}

static unsigned domain_next(const domain_t *d, unsigned cur, uint32_t *rng)
{
    if (unit01(rng) < DOM_STAY) {
        return cur;
    }
    const double x = unit01(rng);
    double acc = 0.0;
    for (unsigned i = 0; i + 1u < DOM_STATES; ++i) {
        acc += d->share[i];
        if (x < acc) {
            return i;
        }
    }
    return DOM_STATES - 1u;
}

typedef struct domain_result {
    unsigned best;           /* top states whose greedy heuristic is the best */
    unsigned first;          /* ... is the first heuristic updated there */
    unsigned states;         /* top states counted */
} domain_result_t;

static domain_result_t domain_run(const hh_qtable_config_t *cfg, unsigned iterations,
                                  uint32_t seed)
{
    domain_t d;
    uint32_t rng = seed;
    domain_make(&d, &rng);
    hh_qtable_t t;
    init_table(&t, cfg, K8);
    uint8_t first[DOM_STATES];
    memset(first, 0xFF, sizeof first);
    unsigned cur = 0u;
    for (unsigned i = 0; i < iterations; ++i) {
        const uint8_t h = hh_qtable_select(&t, d.state[cur], xorshift32(&rng));
        const double r = fmax(0.0, d.mean[cur][h] * (1.0 + 0.3 * normal01(&rng)));
        const unsigned nx = domain_next(&d, cur, &rng);
        assert_true(hh_qtable_update(&t, d.state[cur], h, (float)r, d.state[nx]));
        if (first[cur] == 0xFFu) {
            first[cur] = h;
        }
        cur = nx;
    }
    domain_result_t res = { 0u, 0u, 0u };
    for (unsigned i = 0; i < DOM_TOP; ++i) {
        const uint8_t g = hh_qtable_greedy(&t, d.state[i], xorshift32(&rng));
        res.best += g == d.best[i] ? 1u : 0u;
        res.first += g == first[i] ? 1u : 0u;
        res.states++;
    }
    return res;
}

static void test_domain_scale_learns_the_best_in_most_visited_states(void **state)
{
    (void)state;
    /* Table 5.2 throughout, with an optimistic initial Q: the most a
     * heuristic can be worth, r_max / (1 − γ), r_max = 0.12 m² (twice the
     * largest b), so every heuristic is tried in every state before any is
     * preferred. In 400000 iterations (111 h of 1 s intervals) the greedy
     * heuristic is the best one in at least 8 of the 10 most visited states
     * over 5 swarms (measured: 47 of 50; 41 of 50 after 117607 iterations,
     * 20 of 50 after 14700). */
    hh_qtable_config_t c = hh_qtable_default_config();
    c.q_initial = 0.12f / (1.0f - c.gamma);
    unsigned best = 0u, states = 0u;
    for (uint32_t seed = 1u; seed <= 5u; ++seed) {
        const domain_result_t r = domain_run(&c, 400000u, seed * 7919u);
        best += r.best;
        states += r.states;
    }
    assert_true(best * 10u >= states * 8u);
}

static void test_domain_scale_with_table_5_2_as_given_keeps_the_first_heuristic_tried(void **state)
{
    (void)state;
    /* Table 5.2 as given, Q = 0 at start, for §5.5.1's longest run (14700
     * iterations). Rewards are ≥ 0, so a heuristic once updated in a state
     * has Q > 0 there and the untried ones 0; ε-greedy tries the others
     * rarely (ε sums to 500 explorations over the whole schedule), each try
     * moves their Q by α = 1 % of its target, and the heuristic updated
     * first stays greedy: in at least 6 of 10 of the most visited states
     * (measured 37 of 50 over 5 swarms), the best one in at most 4 of 10
     * (measured 13 of 50; chance is 1 in 8). A property of the thesis's
     * parameters, kept so the controller's choice of initial Q or ε floor
     * is made knowingly (with the optimistic Q of the test above, 14700
     * iterations reach 20 of 50). */
    const hh_qtable_config_t c = hh_qtable_default_config();
    unsigned first = 0u, best = 0u, states = 0u;
    for (uint32_t seed = 1u; seed <= 5u; ++seed) {
        const domain_result_t r = domain_run(&c, 14700u, seed * 7919u);
        first += r.first;
        best += r.best;
        states += r.states;
    }
    assert_true(first * 10u >= states * 6u); /* measured: 37 of 50 */
    assert_true(best * 10u <= states * 4u);  /* measured: 13 of 50 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_is_table_5_2_with_the_stated_readings),
        cmocka_unit_test(test_a_table_of_8_heuristics_takes_278528_bytes),
        cmocka_unit_test(test_init_fills_the_callers_storage),
        cmocka_unit_test(test_init_rejects_bad_heuristic_counts_storage_and_configs),
        cmocka_unit_test(test_eq_5_6_updates_by_hand),
        cmocka_unit_test(test_epsilon_falls_by_a_fifth_after_every_200_iterations),
        cmocka_unit_test(test_subtractive_reading_reaches_zero_at_iteration_600),
        cmocka_unit_test(test_a_floor_holds_the_multiplicative_schedule),
        cmocka_unit_test(test_restored_progress_continues_the_epsilon_schedule),
        cmocka_unit_test(test_restore_progress_refuses_an_epsilon_out_of_range),
        cmocka_unit_test(test_epsilon_greedy_frequencies_follow_alg_11),
        cmocka_unit_test(test_epsilon_zero_is_always_greedy),
        cmocka_unit_test(test_greedy_ties_are_broken_uniformly_never_by_index),
        cmocka_unit_test(test_visits_count_updates_from_a_state_and_saturate),
        cmocka_unit_test(test_bad_inputs_are_ignored),
        cmocka_unit_test(test_a_chain_mdp_is_solved_with_table_5_2_alpha_and_gamma),
        cmocka_unit_test(test_domain_scale_learns_the_best_in_most_visited_states),
        cmocka_unit_test(test_domain_scale_with_table_5_2_as_given_keeps_the_first_heuristic_tried),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
