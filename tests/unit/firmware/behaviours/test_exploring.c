/* Tests for firmware/behaviours/exploring.c: Alg. 6 with scripted noise. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/exploring.h"
#include "hal_fake.h"

#define EPS 1e-5f

static sense_t dirt_all(float d)
{
    sense_t s = { 0 };
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        s.dirt[i] = d;
    }
    return s;
}

static void test_default_noise_range_is_alg_6(void **state)
{
    (void)state;
    const exploring_config_t cfg = exploring_default_config();
    assert_float_equal(cfg.noise_lo_radps, -0.1f, EPS);
    assert_float_equal(cfg.noise_hi_radps, 1.0f, EPS);
    assert_float_equal(cfg.v_exp_mps, 0.5f, EPS);
}

static void test_over_dirt_it_runs_straight_and_draws_nothing(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const exploring_config_t cfg = exploring_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    st.omega_radps = 0.3f;
    const sense_t s = dirt_all(1.0f); /* total 4 ≥ T_dirt */
    const body_twist_t t = exploring_step(&st, &cfg, &drive, &f.hal, &s);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, EPS); /* line 7 resets ω */
    assert_int_equal(f.random_calls, 0);
}

static void test_over_clean_surface_noise_accumulates_into_omega(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    /* unit 0.5 → −0.1 + 0.5·1.1 = 0.45; unit 0 → −0.1 */
    const uint32_t words[3] = { 0x80000000u, 0u, 0x80000000u };
    hal_fake_script_random(&f, words, 3);
    const exploring_config_t cfg = exploring_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    const sense_t s = dirt_all(0.5f); /* total 2 < T_dirt */
    assert_float_equal(exploring_step(&st, &cfg, &drive, &f.hal, &s).omega_radps, 0.45f, EPS);
    assert_float_equal(exploring_step(&st, &cfg, &drive, &f.hal, &s).omega_radps, 0.35f, EPS);
    /* 0.35 + 0.45 = 0.8, held at Ω_max */
    assert_float_equal(exploring_step(&st, &cfg, &drive, &f.hal, &s).omega_radps, 0.66f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_noise_range_is_alg_6),
        cmocka_unit_test(test_over_dirt_it_runs_straight_and_draws_nothing),
        cmocka_unit_test(test_over_clean_surface_noise_accumulates_into_omega),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
