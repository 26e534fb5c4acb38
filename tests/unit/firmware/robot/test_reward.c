/* Tests for firmware/robot/reward.c: Eq. 3.4 by hand, and the credit of a
 * heuristic that started within an interval. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "robot/reward.h"

static sense_t at(uint32_t t_ms, float x, float dirt_each)
{
    sense_t s = { 0 };
    s.now_ms = t_ms;
    s.position.x_m = x;
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        s.dirt[i] = dirt_each;
    }
    return s;
}

static void test_default_interval_is_table_4_2(void **state)
{
    (void)state;
    const reward_config_t cfg = reward_default_config();
    assert_int_equal(cfg.interval_ms, 40000u);
    assert_float_equal(cfg.cleaned_m2_per_m, 0.149f, 1e-6f);
}

static void test_f_is_distance_times_dirt_over_time(void **state)
{
    (void)state;
    reward_config_t cfg = reward_default_config();
    cfg.interval_ms = 1000u;
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done;
    /* 0.2 m at D = 0.5, then 0.3 m at D = 1.0: Σ L·D = 0.1 + 0.3 = 0.4 m */
    assert_false(reward_update(&r, &cfg, &(sense_t){ 0 }, &done));
    sense_t s1 = at(500u, 0.2f, 0.5f);
    assert_false(reward_update(&r, &cfg, &s1, &done));
    sense_t s2 = at(1000u, 0.5f, 1.0f);
    assert_true(reward_update(&r, &cfg, &s2, &done));
    assert_int_equal(done.interval, 0);
    assert_float_equal(done.f_mps, 0.4f, 1e-5f);          /* 0.4 m / 1 s */
    assert_float_equal(done.cleaned_m2, 0.4f * 0.149f, 1e-5f);
    assert_int_equal(r.interval, 1);
    assert_float_equal(r.sum_ld_m, 0.0f, 0.0f);
}

static void test_gps_jump_is_not_travel(void **state)
{
    (void)state;
    const reward_config_t cfg = reward_default_config();
    reward_t r;
    reward_init(&r, 0u);
    reward_interval_t done;
    sense_t s0 = at(0u, 0.0f, 1.0f);
    sense_t s1 = at(50u, 3.0f, 1.0f);
    reward_update(&r, &cfg, &s0, &done);
    reward_update(&r, &cfg, &s1, &done);
    assert_float_equal(r.sum_ld_m, 0.0f, 0.0f);
}

/* One interval of T = 10 s at 0.5 m/s over fully dirty ground except for
 * `still_from_ms`..`still_to_ms`, with a switch reported at `switch_ms`
 * (0: none); returns the closed interval. */
static reward_interval_t run_interval(reward_t *r, const reward_config_t *cfg, uint32_t switch_ms,
                                      uint32_t still_from_ms, uint32_t still_to_ms)
{
    reward_interval_t done = { 0 };
    float x_m = 0.0f;
    reward_init(r, 0u);
    for (uint32_t t_ms = 0u; t_ms <= cfg->interval_ms; t_ms += 50u) {
        if (t_ms > 0u && (t_ms <= still_from_ms || t_ms > still_to_ms)) {
            x_m += 0.025f;
        }
        if (switch_ms != 0u && t_ms == switch_ms) {
            reward_heuristic_switched(r, t_ms);
        }
        const sense_t s = at(t_ms, x_m, 1.0f);
        if (reward_update(r, cfg, &s, &done)) {
            break;
        }
    }
    return done;
}

static void test_a_heuristic_started_mid_interval_is_credited_with_its_own_part(void **state)
{
    (void)state;
    reward_config_t cfg = reward_default_config();
    cfg.interval_ms = 10000u;
    reward_t r;
    /* Still for the first 3 s (the previous heuristic's), then 0.5 m/s:
     * the interval's f is 0.35 m/s, the one that started at 3 s earned
     * 0.5 m/s over its 7 s. */
    const reward_interval_t done = run_interval(&r, &cfg, 3000u, 0u, 3000u);
    assert_float_equal(done.f_mps, 0.35f, 1e-4f);
    assert_float_equal(done.credited_f_mps, 0.5f, 1e-4f);
    /* Eq. by hand, as the credit reads it: (f·T − Σ L·D at 3 s) / 7 s. */
    const float want = (done.f_mps * 10000.0f * 0.001f - 0.0f) / (7000.0f * 0.001f);
    assert_float_equal(done.credited_f_mps, want, 0.0f);
    /* The next interval starts credited to the one running. */
    assert_int_equal(r.credit_start_ms, 0u);
    assert_float_equal(r.credit_start_ld_m, 0.0f, 0.0f);
}

static void test_a_heuristic_that_ran_too_little_gets_the_whole_interval(void **state)
{
    (void)state;
    reward_config_t cfg = reward_default_config();
    cfg.interval_ms = 10000u;
    reward_t r;
    /* Switched 1 s before the end: under credit_min_ms (5 s). */
    const reward_interval_t late = run_interval(&r, &cfg, 9000u, 0u, 3000u);
    assert_true(10000u - 9000u < cfg.credit_min_ms);
    assert_float_equal(late.credited_f_mps, late.f_mps, 0.0f);
    /* No switch: the whole interval's f. */
    const reward_interval_t whole = run_interval(&r, &cfg, 0u, 0u, 3000u);
    assert_float_equal(whole.credited_f_mps, whole.f_mps, 0.0f);
    /* One that stood still all of its part (from 3 s) earns nothing,
     * although the interval's f does not. */
    const reward_interval_t idle = run_interval(&r, &cfg, 3000u, 2950u, 10000u);
    assert_true(idle.f_mps > 0.1f);
    assert_float_equal(idle.credited_f_mps, 0.0f, 1e-5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_interval_is_table_4_2),
        cmocka_unit_test(test_f_is_distance_times_dirt_over_time),
        cmocka_unit_test(test_gps_jump_is_not_travel),
        cmocka_unit_test(test_a_heuristic_started_mid_interval_is_credited_with_its_own_part),
        cmocka_unit_test(test_a_heuristic_that_ran_too_little_gets_the_whole_interval),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
