/* Tests for firmware/robot/reward.c: Eq. 3.4 by hand. */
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_interval_is_table_4_2),
        cmocka_unit_test(test_f_is_distance_times_dirt_over_time),
        cmocka_unit_test(test_gps_jump_is_not_travel),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
