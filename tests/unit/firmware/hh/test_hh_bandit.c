/* Tests for firmware/hh/hh_bandit.c: Eq. 4.1-4.3 scores by hand, Eq. 4.4 and
 * 4.5 selection, Table 4.2 defaults, and a non-robot 4-armed bandit solved by
 * the same learner. Built against firmware/hh alone: no HAL or behaviour
 * header is reachable (the domain barrier, DESIGN.md invariant 1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>

#include "hh_bandit.h"
#include "rng_for_tests.h"


/* The tests from here to test_every_arm_ucb_... compute the v1 readings'
 * figures by hand (Eq. 4.3's θ on h, M stored, ĥ_0 = 1, index ties), so they
 * run on hh_bandit_legacy_config; the v2 and v3 readings have their own
 * tests below. */
static void test_default_config_is_table_4_2_with_the_v3_readings(void **state)
{
    (void)state;
    const hh_bandit_config_t d = hh_bandit_default_config();
    assert_true(d.theta == 0.29f && d.alpha == 0.99f && d.beta == 0.01f && d.gamma == 0.9f);
    assert_false(d.theta_on_previous); /* Eq. 4.3 */
    assert_true(d.ties_random && d.ucb_every_arm);
    assert_true(d.initial_score == 1.0f && d.initial_jitter == 0.0f); /* §4.4.2: the same score */
}

static void test_v2_config_is_table_4_2_with_the_v2_readings(void **state)
{
    (void)state;
    const hh_bandit_config_t d = hh_bandit_v2_config();
    assert_true(d.theta == 0.29f && d.alpha == 0.99f && d.beta == 0.01f && d.gamma == 0.9f);
    assert_true(d.theta_on_previous && d.ties_random && d.ucb_every_arm);
    assert_true(d.initial_score - d.initial_jitter == 0.0f); /* ĥ_0 ~ U[0, 1) */
    assert_true(d.initial_score + d.initial_jitter == 1.0f);
}

static void test_legacy_config_is_table_4_2_with_the_v1_readings(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    assert_false(c.theta_on_previous || c.ties_random || c.ucb_every_arm);
    assert_true(c.theta == 0.29f);
    assert_true(c.alpha == 0.99f);
    assert_true(c.beta == 0.01f);
    assert_true(c.gamma == 0.9f);
    assert_true(c.initial_score > 0.0f); /* RW needs positive initial scores */
    assert_true(c.initial_jitter == 0.0f); /* §4.4.2: the same score for all */
}

static void test_init_gives_every_arm_the_same_score_and_no_uses(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 5, 0x1234u);
    assert_int_equal(hh_bandit_count(&b), 5);
    for (uint8_t i = 0; i < 5; ++i) {
        assert_true(hh_bandit_score(&b, i) == c.initial_score);
        assert_int_equal(hh_bandit_uses(&b, i), 0);
        assert_true(hh_bandit_ucb(&b, i) == 0.0f);
    }
    hh_bandit_init(&b, &c, 40, 0u);
    assert_int_equal(hh_bandit_count(&b), HH_BANDIT_ARMS_MAX);
    hh_bandit_init(&b, &c, 0, 0u);
    assert_int_equal(hh_bandit_count(&b), 1);
}

static void test_init_jitter_stays_within_bounds_and_follows_the_word(void **state)
{
    (void)state;
    hh_bandit_config_t c = hh_bandit_legacy_config();
    c.initial_jitter = 0.25f;
    hh_bandit_t a, b, other;
    hh_bandit_init(&a, &c, 8, 77u);
    hh_bandit_init(&b, &c, 8, 77u);
    hh_bandit_init(&other, &c, 8, 78u);
    int distinct = 0, differs = 0;
    for (uint8_t i = 0; i < 8; ++i) {
        const float s = hh_bandit_score(&a, i);
        assert_true(s >= c.initial_score - c.initial_jitter);
        assert_true(s <= c.initial_score + c.initial_jitter);
        assert_true(s == hh_bandit_score(&b, i)); /* same word, same scores */
        distinct += (i > 0 && s != hh_bandit_score(&a, 0));
        differs += (s != hh_bandit_score(&other, i));
    }
    assert_true(distinct > 0);
    assert_true(differs > 0);
}

/* By hand, Table 4.2 (θ .29, α .99, β .01, γ .9), ĥ_0 = 1, k = 3:
 * 1. arm 0, f = 0.5: n = (1,0,0), N = 1, M = √(2 ln 1 / 1) = 0; no previous
 *    heuristic, f^ij term 0. h = .99·.5 = .495;
 *    ĥ0 = .29·.495 + .71·1 = 0.85355.
 * 2. arm 1 after 0, f = 1: N = 2, n1 = 1, M = √(2 ln 2) = 1.1774100;
 *    f^10 = mean{1} = 1. h = .99 + .01 + .9·1.1774100 = 2.0596690;
 *    ĥ1 = .29·2.0596690 + .71 = 1.3073040.
 * 3. arm 1 after 1, f = 0: N = 3, n1 = 2, M = √(2 ln 3 / 2) = 1.0481471;
 *    f^11 = 0. h = .9·1.0481471 = 0.9433324;
 *    ĥ1 = .29·0.9433324 + .71·1.3073040 = 1.2017522.
 * 4. arm 0 after 1, f = 2: N = 4, n0 = 2, M = √(2 ln 4 / 2) = 1.1774100;
 *    f^01 = 2. h = 1.98 + .02 + 1.0596690 = 3.0596690;
 *    ĥ0 = .29·3.0596690 + .71·0.85355 = 1.4933245.
 * 5. arm 1 after 0, f = 3: f^10 = mean{1, 3} = 2. */
static void test_scores_follow_eq_4_1_to_4_3_by_hand(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 3, 0u);

    hh_bandit_update(&b, &c, 0, 0.5f);
    assert_float_equal(hh_bandit_score(&b, 0), 0.85355f, 1e-5f);
    assert_true(hh_bandit_score(&b, 1) == 1.0f); /* unused arms keep their score */
    assert_true(hh_bandit_score(&b, 2) == 1.0f);

    hh_bandit_update(&b, &c, 1, 1.0f);
    assert_float_equal(hh_bandit_ucb(&b, 1), 1.1774100f, 1e-5f);
    assert_float_equal(hh_bandit_pair(&b, 1, 0), 1.0f, 1e-6f);
    assert_float_equal(hh_bandit_score(&b, 1), 1.3073040f, 1e-5f);
    assert_float_equal(hh_bandit_score(&b, 0), 0.85355f, 1e-5f);

    hh_bandit_update(&b, &c, 1, 0.0f);
    assert_float_equal(hh_bandit_score(&b, 1), 1.2017522f, 1e-5f);

    hh_bandit_update(&b, &c, 0, 2.0f);
    assert_float_equal(hh_bandit_pair(&b, 0, 1), 2.0f, 1e-6f);
    assert_float_equal(hh_bandit_score(&b, 0), 1.4933245f, 1e-5f);
    assert_int_equal(hh_bandit_uses(&b, 0), 2);
    assert_int_equal(hh_bandit_uses(&b, 1), 2);

    hh_bandit_update(&b, &c, 1, 3.0f);
    assert_float_equal(hh_bandit_pair(&b, 1, 0), 2.0f, 1e-6f);
}

static void test_update_ignores_bad_index_and_non_finite_reward(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 3, 0u);
    hh_bandit_update(&b, &c, 3, 1.0f);
    hh_bandit_update(&b, &c, 0, NAN);
    hh_bandit_update(&b, &c, 1, INFINITY);
    for (uint8_t i = 0; i < 3; ++i) {
        assert_int_equal(hh_bandit_uses(&b, i), 0);
        assert_true(hh_bandit_score(&b, i) == 1.0f);
    }
}

static void test_gr_picks_argmax_with_ties_to_lowest_index(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 4, 0u);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 0); /* all equal */
    hh_bandit_set_score(&b, 0, 0.5f);
    hh_bandit_set_score(&b, 1, 2.0f);
    hh_bandit_set_score(&b, 2, 2.0f);
    hh_bandit_set_score(&b, 3, 1.0f);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0xFFFFFFFFu), 1);
    hh_bandit_set_score(&b, 3, 7.0f);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 3);
}

static void test_rw_selection_frequency_follows_eq_4_5(void **state)
{
    (void)state;
    /* ĥ = (1, 2, 3, 0, -1): p = (1/6, 2/6, 3/6, 0, 0), the negative clipped. */
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 5, 0u);
    const float s[5] = { 1.0f, 2.0f, 3.0f, 0.0f, -1.0f };
    for (uint8_t i = 0; i < 5; ++i) {
        hh_bandit_set_score(&b, i, s[i]);
    }
    enum { DRAWS = 60000 };
    unsigned counts[5] = { 0 };
    uint32_t seed = 2463534242u;
    for (int n = 0; n < DRAWS; ++n) {
        counts[hh_bandit_select(&b, HH_SELECT_RW, xorshift32(&seed))]++;
    }
    assert_binomial(counts[0], DRAWS, 1.0 / 6.0);
    assert_binomial(counts[1], DRAWS, 2.0 / 6.0);
    assert_binomial(counts[2], DRAWS, 3.0 / 6.0);
    assert_int_equal(counts[3], 0);
    assert_int_equal(counts[4], 0);
    /* The wheel's edges: word 0 → first positive arm, all ones → last one. */
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_RW, 0u), 0);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_RW, 0xFFFFFFFFu), 2);
}

static void test_rw_without_positive_scores_is_uniform(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 3, 0u);
    hh_bandit_set_score(&b, 0, -1.0f);
    hh_bandit_set_score(&b, 1, 0.0f);
    hh_bandit_set_score(&b, 2, -2.0f);
    enum { DRAWS = 30000 };
    unsigned counts[3] = { 0 };
    uint32_t seed = 99u;
    for (int n = 0; n < DRAWS; ++n) {
        counts[hh_bandit_select(&b, HH_SELECT_RW, xorshift32(&seed))]++;
    }
    for (int i = 0; i < 3; ++i) {
        assert_binomial(counts[i], DRAWS, 1.0 / 3.0);
    }
}

static void test_sr_is_uniform_whatever_the_scores(void **state)
{
    (void)state;
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 4, 0u);
    hh_bandit_set_score(&b, 2, 100.0f);
    enum { DRAWS = 40000 };
    unsigned counts[4] = { 0 };
    uint32_t seed = 7u;
    for (int n = 0; n < DRAWS; ++n) {
        counts[hh_bandit_select(&b, HH_SELECT_SR, xorshift32(&seed))]++;
    }
    for (int i = 0; i < 4; ++i) {
        assert_binomial(counts[i], DRAWS, 0.25);
    }
}

/* A problem with no robot in it: 4 arms paying Gaussian rewards of mean
 * (0.2, 0.4, 0.6, 1.0), sd 0.1. Run `steps` pulls with `sel`, count how often
 * the best arm (3) is chosen in the second half. */
static double best_arm_share(hh_select_t sel, uint32_t seed, int steps)
{
    static const double mean[4] = { 0.2, 0.4, 0.6, 1.0 };
    const hh_bandit_config_t c = hh_bandit_legacy_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 4, xorshift32(&seed));
    int best = 0;
    for (int t = 0; t < steps; ++t) {
        const uint8_t arm = hh_bandit_select(&b, sel, xorshift32(&seed));
        const double f = mean[arm] + 0.1 * normal01(&seed);
        hh_bandit_update(&b, &c, arm, (float)f);
        best += (t >= steps / 2 && arm == 3);
    }
    return (double)best / (double)(steps - steps / 2);
}

static void test_learner_solves_a_gaussian_four_armed_bandit(void **state)
{
    (void)state;
    /* 10 seeds × 1000 pulls; uniform choice would give the best arm 25 %.
     * Measured at this commit: GR 0.992 mean (0.920 worst seed), RW 0.377.
     * GR must pick the best arm in ≥ 85 % of the late pulls on average and
     * ≥ 70 % on every seed. RW keeps exploring by design (p ∝ ĥ, Eq. 4.5,
     * and every ĥ carries an exploration term γ M of order 1 next to f ≤ 1),
     * so it is asked to beat uniform clearly: ≥ 32 %, about 8 σ of the
     * 5000-pull share above 25 %. */
    double gr = 0.0, rw = 0.0, gr_min = 1.0;
    for (uint32_t s = 1; s <= 10; ++s) {
        const double g = best_arm_share(HH_SELECT_GR, 1000u + s, 1000);
        gr += g / 10.0;
        gr_min = g < gr_min ? g : gr_min;
        rw += best_arm_share(HH_SELECT_RW, 2000u + s, 1000) / 10.0;
    }
    print_message("best-arm share in pulls 500-999: GR mean %.3f (min %.3f), RW mean %.3f\n",
                  gr, gr_min, rw);
    assert_true(gr >= 0.85);
    assert_true(gr_min >= 0.70);
    assert_true(rw >= 0.32);
}

static void test_every_arm_ucb_tries_each_heuristic_first_and_adds_m_at_selection(void **state)
{
    (void)state;
    hh_bandit_config_t cfg = hh_bandit_legacy_config();
    cfg.ucb_every_arm = true;
    hh_bandit_t b;
    hh_bandit_init(&b, &cfg, 3u, 0u);
    /* Untried arms go first, in index order under GR. */
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 0u);
    hh_bandit_update(&b, &cfg, 0u, 0.5f);
    /* Stored score without M: ĥ0 = .29·(.99·.5) + .71·1 = 0.85355 — the
     * same as the default reading's first update, where M = 0. */
    assert_float_equal(hh_bandit_score(&b, 0u), 0.85355f, 1e-5f);
    assert_float_equal(hh_bandit_value(&b, 1u), HH_BANDIT_UNTRIED_VALUE, 0.0f);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 1u);
    hh_bandit_update(&b, &cfg, 1u, 0.2f);
    /* Arm 1 after arm 0: f^10 = .2; ĥ1 = .29·(.99·.2 + .01·.2) + .71 =
     * 0.768. Its value adds γ·√(2 ln 2 / 1) = 0.9·1.17741 = 1.05967. */
    assert_float_equal(hh_bandit_score(&b, 1u), 0.768f, 1e-5f);
    assert_float_equal(hh_bandit_value(&b, 1u), 0.768f + 1.05967f, 1e-4f);
    assert_float_equal(hh_bandit_value(&b, 0u), 0.85355f + 1.05967f, 1e-4f);
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 2u); /* still untried */
    hh_bandit_update(&b, &cfg, 2u, 0.1f);
    /* All tried: GR takes the best value, arm 0 (its M equals arm 1's). */
    assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, 0u), 0u);
    float row[HH_BANDIT_ARMS_MAX];
    hh_bandit_values(&b, row);
    for (uint8_t i = 0; i < 3u; ++i) {
        assert_float_equal(row[i], hh_bandit_value(&b, i), 0.0f);
    }
    /* The default reading's values are its scores. */
    hh_bandit_config_t d = hh_bandit_legacy_config();
    hh_bandit_t c;
    hh_bandit_init(&c, &d, 3u, 0u);
    hh_bandit_update(&c, &d, 1u, 0.5f);
    assert_float_equal(hh_bandit_value(&c, 1u), hh_bandit_score(&c, 1u), 0.0f);
    assert_float_equal(hh_bandit_value(&c, 0u), 1.0f, 0.0f);
}

/* ---- A bandit at the domain's scale ------------------------------------
 * Nine arms that pay like the single-heuristic baseline on `obstacles`
 * (docs/baseline/tables/area_per_interval.csv: team units per 40 s interval
 * over 5 robots; one unit is 2.98 m², one robot's maximum, so a robot's
 * share is mean_units / 5, the fraction of its maximum rate), in Table 7.1's
 * order. Noise: per-interval sd 30 % of the mean, clipped at 0 (the tables
 * give only the run-to-run sd of the 50-interval team mean, 1-50 % of the
 * mean, which understates one robot's interval-to-interval spread). The
 * robot's f is these fractions times the controller's scale: 1 under v1
 * (f / V_max), 50 under v2 (D_t in percent, controller/mab.h). */
#define DOMAIN_ARMS 9u
#define DOMAIN_PULLS 50u            /* the chapter's 50 intervals */
#define DOMAIN_LATE_FROM 25u        /* usage counted over pulls 26-50 */
#define DOMAIN_REPS 200u
#define DOMAIN_NOISE_FRACTION 0.3
static const double domain_rate[DOMAIN_ARMS] = {
    0.1001516 / 5.0, /* bridging_h */
    0.7957770 / 5.0, /* sweeping */
    0.8016901 / 5.0, /* exploring */
    0.3267955 / 5.0, /* flocking */
    1.6619686 / 5.0, /* circling: the best */
    0.9685790 / 5.0, /* raster_h */
    1.0021893 / 5.0, /* raster_v: third */
    1.3568688 / 5.0, /* neighbourhood: second */
    0.0500770 / 5.0, /* bridging_v */
};
enum { DOMAIN_BEST = 4, DOMAIN_SECOND = 7, DOMAIN_THIRD = 6 };

typedef struct domain_share {
    double best, top3, bridging;          /* mean shares of pulls 26-50 */
    double per_heuristic[DOMAIN_ARMS];    /* share of all pulls, by heuristic */
} domain_share_t;

/* reps runs of 50 pulls; arm position p holds heuristic order[p]. */
static domain_share_t domain_run(const hh_bandit_config_t *c, hh_select_t sel, double scale,
                                 const uint8_t order[DOMAIN_ARMS], uint32_t seed)
{
    domain_share_t out = { 0 };
    uint32_t rng = seed;
    for (unsigned r = 0; r < DOMAIN_REPS; ++r) {
        hh_bandit_t b;
        hh_bandit_init(&b, c, (uint8_t)DOMAIN_ARMS, xorshift32(&rng));
        uint8_t arm = hh_bandit_select(&b, sel, xorshift32(&rng));
        unsigned late[DOMAIN_ARMS] = { 0 };
        for (unsigned t = 0; t < DOMAIN_PULLS; ++t) {
            const uint8_t h = order[arm];
            const double mean = domain_rate[h] * scale;
            double f = mean + DOMAIN_NOISE_FRACTION * mean * normal01(&rng);
            f = f > 0.0 ? f : 0.0;
            out.per_heuristic[h] += 1.0 / (double)(DOMAIN_REPS * DOMAIN_PULLS);
            if (t >= DOMAIN_LATE_FROM) {
                late[h]++;
            }
            hh_bandit_update(&b, c, arm, (float)f);
            arm = hh_bandit_select(&b, sel, xorshift32(&rng));
        }
        const double n = (double)(DOMAIN_PULLS - DOMAIN_LATE_FROM) * (double)DOMAIN_REPS;
        out.best += late[DOMAIN_BEST] / n;
        out.top3 += (late[DOMAIN_BEST] + late[DOMAIN_SECOND] + late[DOMAIN_THIRD]) / n;
        out.bridging += (late[0] + late[8]) / n;
    }
    return out;
}

static const uint8_t domain_identity[DOMAIN_ARMS] = { 0, 1, 2, 3, 4, 5, 6, 7, 8 };
static const uint8_t domain_reversed[DOMAIN_ARMS] = { 8, 7, 6, 5, 4, 3, 2, 1, 0 };

/* The v2 readings as controller/mab.c sets them for f in percent. */
static hh_bandit_config_t domain_v2(void)
{
    hh_bandit_config_t c = hh_bandit_v2_config();
    c.initial_score = 25.0f; /* ĥ_0 ~ U[0, 50): f_max = 0.5 m/s · 100 % */
    c.initial_jitter = 25.0f;
    return c;
}

static void test_new_readings_concentrate_usage_within_50_pulls_and_old_do_not(void **state)
{
    (void)state;
    const hh_bandit_config_t v1 = hh_bandit_legacy_config();
    const hh_bandit_config_t v2 = domain_v2();
    const domain_share_t rw1 = domain_run(&v1, HH_SELECT_RW, 1.0, domain_identity, 11u);
    const domain_share_t rw2 = domain_run(&v2, HH_SELECT_RW, 50.0, domain_identity, 11u);
    const domain_share_t gr1 = domain_run(&v1, HH_SELECT_GR, 1.0, domain_identity, 12u);
    const domain_share_t gr2 = domain_run(&v2, HH_SELECT_GR, 50.0, domain_identity, 12u);
    const hh_bandit_config_t v3 = hh_bandit_default_config(); /* ĥ_0 = 1 in percent units */
    const domain_share_t rw3 = domain_run(&v3, HH_SELECT_RW, 50.0, domain_identity, 11u);
    const domain_share_t gr3 = domain_run(&v3, HH_SELECT_GR, 50.0, domain_identity, 12u);
    print_message("pulls 26-50, mean of %u runs (uniform: best 0.111, top-3 0.333, bridging 0.222)\n",
                  DOMAIN_REPS);
    print_message("RW v1: best %.3f top-3 %.3f bridging %.3f | v2: best %.3f top-3 %.3f bridging %.3f\n",
                  rw1.best, rw1.top3, rw1.bridging, rw2.best, rw2.top3, rw2.bridging);
    print_message("GR v1: best %.3f top-3 %.3f bridging %.3f | v2: best %.3f top-3 %.3f bridging %.3f\n",
                  gr1.best, gr1.top3, gr1.bridging, gr2.best, gr2.top3, gr2.bridging);
    print_message("v3: RW best %.3f top-3 %.3f bridging %.3f | GR best %.3f top-3 %.3f bridging %.3f\n",
                  rw3.best, rw3.top3, rw3.bridging, gr3.best, gr3.top3, gr3.bridging);
    /* RW: p ∝ ĥ (Eq. 4.5) caps the best arm's share near its share of Σ f
     * (0.33 / 1.40 = 24 %, top three 57 %); the v2 readings must get most of
     * the way there within 50 pulls, v1 must not (it stays near uniform). */
    assert_true(rw2.best >= 0.17);
    assert_true(rw2.top3 >= 0.45);
    assert_true(rw2.bridging <= 0.12);
    assert_true(rw1.best < 0.14);
    assert_true(rw1.top3 < 0.40);
    assert_true(rw1.bridging > 0.18);
    /* GR exploits; v2's top three take most late pulls. (v1's GR happens to
     * reach the best arm often in this order: see the permutation test.) */
    assert_true(gr2.top3 >= 0.75);
    assert_true(gr2.bridging <= 0.05);
    assert_true(gr1.top3 < 0.70);
    /* v3 (the default) as well as v2 on both methods. */
    assert_true(rw3.best >= 0.17);
    assert_true(rw3.top3 >= 0.45);
    assert_true(rw3.bridging <= 0.12);
    assert_true(gr3.top3 >= 0.75);
    assert_true(gr3.bridging <= 0.05);
}

/* The same rewards per heuristic, the repository in reverse order: under v2 and
 * usage per heuristic stays put (within 4 points, a few σ of 200 runs);
 * under v1 it moves with the order (ĥ_0 all 1.0, ties to the lowest index,
 * M = 0 on the first update: GR walks the repository in index order). */
static void test_permuting_the_arm_order_does_not_move_usage(void **state)
{
    (void)state;
    const hh_bandit_config_t v1 = hh_bandit_legacy_config();
    const hh_bandit_config_t now[2] = { domain_v2(), hh_bandit_default_config() };
    const hh_select_t sels[2] = { HH_SELECT_GR, HH_SELECT_RW };
    for (unsigned v = 0; v < 2u; ++v) {
        for (unsigned s = 0; s < 2u; ++s) {
            const domain_share_t a = domain_run(&now[v], sels[s], 50.0, domain_identity, 21u);
            const domain_share_t b = domain_run(&now[v], sels[s], 50.0, domain_reversed, 22u);
            double worst = 0.0;
            for (unsigned h = 0; h < DOMAIN_ARMS; ++h) {
                const double d = fabs(a.per_heuristic[h] - b.per_heuristic[h]);
                worst = d > worst ? d : worst;
            }
            print_message("%s v%u: largest usage change on reversing the order %.3f\n",
                          s == 0u ? "GR" : "RW", v + 2u, worst);
            assert_true(worst <= 0.04);
        }
    }
    const domain_share_t a = domain_run(&v1, HH_SELECT_GR, 1.0, domain_identity, 21u);
    const domain_share_t b = domain_run(&v1, HH_SELECT_GR, 1.0, domain_reversed, 22u);
    double worst = 0.0;
    for (unsigned h = 0; h < DOMAIN_ARMS; ++h) {
        const double d = fabs(a.per_heuristic[h] - b.per_heuristic[h]);
        worst = d > worst ? d : worst;
    }
    print_message("GR v1: largest usage change on reversing the order %.3f\n", worst);
    assert_true(worst > 0.10); /* the test tells the readings apart */
}

/* v2's and v3's GR takes each tied arm about equally often; v1's the lowest index. */
static void test_gr_breaks_ties_uniformly_at_random(void **state)
{
    (void)state;
    hh_bandit_config_t c = hh_bandit_default_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 9u, 5u);
    /* Fresh under ucb_every_arm: all nine untried, all tied. */
    unsigned count[9] = { 0 };
    uint32_t rng = 31u;
    const unsigned n = 9000u;
    for (unsigned i = 0; i < n; ++i) {
        count[hh_bandit_select(&b, HH_SELECT_GR, xorshift32(&rng))]++;
    }
    for (unsigned i = 0; i < 9u; ++i) {
        assert_binomial(count[i], n, 1.0 / 9.0);
    }
    /* Tried arms with equal values: 2, 5 and 7 tie at the top. */
    c.ucb_every_arm = false;
    hh_bandit_init(&b, &c, 9u, 5u);
    for (uint8_t i = 0; i < 9u; ++i) {
        hh_bandit_set_score(&b, i, (i == 2u || i == 5u || i == 7u) ? 3.0f : 1.0f);
    }
    unsigned tied[9] = { 0 };
    for (unsigned i = 0; i < n; ++i) {
        tied[hh_bandit_select(&b, HH_SELECT_GR, xorshift32(&rng))]++;
    }
    assert_int_equal(tied[2] + tied[5] + tied[7], n);
    assert_binomial(tied[2], n, 1.0 / 3.0);
    assert_binomial(tied[5], n, 1.0 / 3.0);
    assert_binomial(tied[7], n, 1.0 / 3.0);
    /* v1: the lowest index, whatever the word. */
    c.ties_random = false;
    hh_bandit_init(&b, &c, 9u, 5u);
    for (uint8_t i = 0; i < 9u; ++i) {
        hh_bandit_set_score(&b, i, (i == 2u || i == 5u || i == 7u) ? 3.0f : 1.0f);
    }
    for (unsigned i = 0; i < 100u; ++i) {
        assert_int_equal(hh_bandit_select(&b, HH_SELECT_GR, xorshift32(&rng)), 2u);
    }
}

/* Alg. 3 line 8 by hand: ĥ = θ ĥ_prev + (1-θ)(α f + β f^ij), M at selection. */
static void test_v2_scores_follow_alg_3_line_8_by_hand(void **state)
{
    (void)state;
    hh_bandit_config_t c = hh_bandit_v2_config();
    c.initial_jitter = 0.0f; /* a known ĥ_0 = 0.5 */
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 3u, 0u);
    hh_bandit_update(&b, &c, 1u, 0.8f);
    /* No previous heuristic: ĥ1 = .29·.5 + .71·(.99·.8) = 0.70732. */
    assert_float_equal(hh_bandit_score(&b, 1u), 0.70732f, 1e-5f);
    hh_bandit_update(&b, &c, 2u, 0.4f);
    /* After arm 1: f^21 = .4; ĥ2 = .29·.5 + .71·(.99·.4 + .01·.4) = 0.429. */
    assert_float_equal(hh_bandit_score(&b, 2u), 0.429f, 1e-5f);
    /* The value adds γ M with today's counts: √(2 ln 2 / 1). */
    assert_float_equal(hh_bandit_value(&b, 2u), 0.429f + 0.9f * sqrtf(2.0f * logf(2.0f)), 1e-5f);
    assert_float_equal(hh_bandit_value(&b, 0u), HH_BANDIT_UNTRIED_VALUE, 0.0f);
}

/* Eq. 4.3 by hand with v3's equal ĥ_0 = 1: ĥ = θ(α f + β f^ij) + (1-θ) ĥ_prev,
 * M at selection. */
static void test_v3_scores_follow_eq_4_3_by_hand(void **state)
{
    (void)state;
    hh_bandit_config_t c = hh_bandit_default_config();
    hh_bandit_t b;
    hh_bandit_init(&b, &c, 3u, 12345u);
    for (uint8_t i = 0; i < 3u; ++i) {
        assert_float_equal(hh_bandit_score(&b, i), 1.0f, 0.0f); /* whatever the word */
    }
    hh_bandit_update(&b, &c, 1u, 8.0f);
    /* No previous heuristic: ĥ1 = .29·(.99·8) + .71·1 = 3.0068. */
    assert_float_equal(hh_bandit_score(&b, 1u), 3.0068f, 1e-5f);
    hh_bandit_update(&b, &c, 2u, 4.0f);
    /* After arm 1: f^21 = 4; ĥ2 = .29·(.99·4 + .01·4) + .71·1 = 1.87. */
    assert_float_equal(hh_bandit_score(&b, 2u), 1.87f, 1e-5f);
    hh_bandit_update(&b, &c, 1u, 8.0f);
    /* Arm 1 again after 2: f^12 = 8; ĥ1 = .29·(.99·8 + .01·8) + .71·3.0068. */
    assert_float_equal(hh_bandit_score(&b, 1u), 0.29f * 8.0f + 0.71f * 3.0068f, 1e-4f);
    /* Values add γ M with today's counts (3 uses): arm 2 used once. */
    assert_float_equal(hh_bandit_value(&b, 2u), 1.87f + 0.9f * sqrtf(2.0f * logf(3.0f)), 1e-5f);
    assert_float_equal(hh_bandit_value(&b, 0u), HH_BANDIT_UNTRIED_VALUE, 0.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_is_table_4_2_with_the_v3_readings),
        cmocka_unit_test(test_v2_config_is_table_4_2_with_the_v2_readings),
        cmocka_unit_test(test_legacy_config_is_table_4_2_with_the_v1_readings),
        cmocka_unit_test(test_init_gives_every_arm_the_same_score_and_no_uses),
        cmocka_unit_test(test_init_jitter_stays_within_bounds_and_follows_the_word),
        cmocka_unit_test(test_scores_follow_eq_4_1_to_4_3_by_hand),
        cmocka_unit_test(test_update_ignores_bad_index_and_non_finite_reward),
        cmocka_unit_test(test_gr_picks_argmax_with_ties_to_lowest_index),
        cmocka_unit_test(test_rw_selection_frequency_follows_eq_4_5),
        cmocka_unit_test(test_rw_without_positive_scores_is_uniform),
        cmocka_unit_test(test_sr_is_uniform_whatever_the_scores),
        cmocka_unit_test(test_learner_solves_a_gaussian_four_armed_bandit),
        cmocka_unit_test(test_every_arm_ucb_tries_each_heuristic_first_and_adds_m_at_selection),
        cmocka_unit_test(test_v2_scores_follow_alg_3_line_8_by_hand),
        cmocka_unit_test(test_v3_scores_follow_eq_4_3_by_hand),
        cmocka_unit_test(test_gr_breaks_ties_uniformly_at_random),
        cmocka_unit_test(test_new_readings_concentrate_usage_within_50_pulls_and_old_do_not),
        cmocka_unit_test(test_permuting_the_arm_order_does_not_move_usage),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
