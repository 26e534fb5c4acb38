/* Tests for firmware/behaviours/exploring.c: Alg. 6 with scripted noise. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/exploring.h"
#include "bhv_test.h"
#include "hal_fake.h"
#include "util/fw_math.h"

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
    const target_reaching_config_t reach = target_reaching_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    st.omega_radps = 0.3f;
    const sense_t s = dirt_all(1.0f); /* total 4 ≥ T_dirt */
    const body_twist_t t = exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s);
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
    const target_reaching_config_t reach = target_reaching_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    const sense_t s = dirt_all(0.5f); /* total 2 < T_dirt */
    assert_float_equal(exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s).omega_radps, 0.45f, EPS);
    assert_float_equal(exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s).omega_radps, 0.35f, EPS);
    /* 0.35 + 0.45 = 0.8, held at Ω_max */
    assert_float_equal(exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s).omega_radps, 0.66f, EPS);
}

/* unit u of fw_random_range(−π/2, π/2): u = word / 2^32 */
#define UNIT_HALF 0x80000000u      /* 0: straight back */
#define UNIT_QUARTER 0x40000000u   /* −π/4 */
#define UNIT_TOP 0xFD000000u       /* ≈ +1.52 rad */

static void test_blocked_turns_on_the_spot_straight_back_then_walks_on(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const exploring_config_t cfg = exploring_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    const target_reaching_config_t reach = target_reaching_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    st.omega_radps = 0.66f; /* curling at Ω_max when it stalled */
    sense_t s = dirt_all(1.0f);
    s.heading_rad = 0.5f;
    s.now_ms = 1000u;
    const uint32_t word = UNIT_HALF;
    hal_fake_script_random(&f, &word, 1u);
    exploring_blocked(&st, &cfg, bhv_test_rng(&f.hal), &s);
    assert_int_equal(f.random_calls, 1); /* the first draw was free */
    assert_true(st.turning);
    assert_float_equal(st.target_heading_rad, 0.5f + FW_PI - FW_TWO_PI, EPS);
    s.now_ms += 50u;
    const body_twist_t turn = exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s);
    assert_float_equal(turn.v_mps, 0.0f, 0.0f); /* on the spot */
    assert_true(fw_absf(turn.omega_radps) > 0.5f);
    s.heading_rad = st.target_heading_rad; /* turned */
    s.now_ms += 50u;
    const body_twist_t walk = exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s);
    assert_false(st.turning);
    assert_float_equal(walk.v_mps, cfg.v_exp_mps, EPS); /* Alg. 6 again, ω reset */
    assert_float_equal(walk.omega_radps, 0.0f, 0.0f);
}

static void test_blocked_turn_is_cut_short_at_its_timeout(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const exploring_config_t cfg = exploring_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    const target_reaching_config_t reach = target_reaching_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    sense_t s = dirt_all(1.0f);
    exploring_blocked(&st, &cfg, bhv_test_rng(&f.hal), &s);
    s.now_ms = cfg.turn_timeout_ms - 50u; /* held: the heading never changes */
    assert_float_equal(exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s).v_mps, 0.0f, 0.0f);
    s.now_ms = cfg.turn_timeout_ms;
    assert_float_equal(exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s).v_mps, cfg.v_exp_mps, EPS);
    assert_false(st.turning);
}

static void test_blocked_redraws_a_heading_ir_sees_blocked(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const exploring_config_t cfg = exploring_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    sense_t s = dirt_all(1.0f);
    s.ir[6] = 0.9f; /* 5 cm straight behind */
    const uint32_t words[2] = { UNIT_HALF, UNIT_QUARTER };
    hal_fake_script_random(&f, words, 2u);
    exploring_blocked(&st, &cfg, bhv_test_rng(&f.hal), &s);
    assert_int_equal(f.random_calls, 2);
    assert_float_equal(st.target_heading_rad, FW_PI - FW_HALF_PI / 2.0f, EPS); /* back, −π/4 */
}

static void test_blocked_rules_out_headings_towards_a_gap_seen_in_the_window(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const exploring_config_t cfg = exploring_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    const target_reaching_config_t reach = target_reaching_default_config();
    exploring_state_t st;
    exploring_enter(&st);
    sense_t s = dirt_all(1.0f);
    s.gap[HAL_GAP_FRONT] = true; /* facing heading 0: the gap lies that way */
    exploring_step(&st, &cfg, &reach, &drive, bhv_test_rng(&f.hal), &s);
    s.gap[HAL_GAP_FRONT] = false;
    s.heading_rad = FW_HALF_PI; /* Alg. 5 turned it; then it stalled */
    s.now_ms = cfg.gap_memory_ms;
    const uint32_t words[2] = { UNIT_TOP, UNIT_QUARTER };
    hal_fake_script_random(&f, words, 2u);
    exploring_blocked(&st, &cfg, bhv_test_rng(&f.hal), &s);
    assert_int_equal(f.random_calls, 2); /* ≈ heading 0, back into the gap: drawn again */
    assert_float_equal(st.target_heading_rad, -3.0f * FW_PI / 4.0f, EPS);

    s.now_ms = cfg.gap_memory_ms + 1u; /* seen too long ago: no longer ruled out */
    hal_fake_script_random(&f, words, 1u);
    const unsigned before = f.random_calls;
    exploring_blocked(&st, &cfg, bhv_test_rng(&f.hal), &s);
    assert_int_equal(f.random_calls, before + 1u);
    assert_true(fw_absf(st.target_heading_rad) < 0.1f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_noise_range_is_alg_6),
        cmocka_unit_test(test_over_dirt_it_runs_straight_and_draws_nothing),
        cmocka_unit_test(test_over_clean_surface_noise_accumulates_into_omega),
        cmocka_unit_test(test_blocked_turns_on_the_spot_straight_back_then_walks_on),
        cmocka_unit_test(test_blocked_turn_is_cut_short_at_its_timeout),
        cmocka_unit_test(test_blocked_redraws_a_heading_ir_sees_blocked),
        cmocka_unit_test(test_blocked_rules_out_headings_towards_a_gap_seen_in_the_window),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
