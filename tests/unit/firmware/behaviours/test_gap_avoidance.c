/* Tests for firmware/behaviours/gap_avoidance.c (Alg. 5) against the fake
 * HAL, with scripted random words so θ_g is known. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/gap_avoidance.h"
#include "bhv_test.h"
#include "hal_fake.h"
#include "util/fw_math.h"

#define EPS 1e-4f

typedef struct fixture {
    hal_fake_t fake;
    gap_avoidance_t ga;
    gap_avoidance_config_t cfg;
    target_reaching_config_t reach;
    diff_drive_config_t drive;
} fixture_t;

static fixture_t fx;

static int setup(void **state)
{
    (void)state;
    hal_fake_init(&fx.fake);
    gap_avoidance_init(&fx.ga);
    fx.cfg = gap_avoidance_default_config();
    fx.reach = target_reaching_default_config();
    fx.drive = diff_drive_default_config();
    return 0;
}

static bool step(bool front, bool back, float heading, uint32_t now_ms, body_twist_t cmd, body_twist_t *out)
{
    const gap_sensing_t s = { .gap_front = front, .gap_back = back, .heading_rad = heading, .now_ms = now_ms };
    return gap_avoidance_step(&fx.ga, &fx.cfg, &fx.reach, &fx.drive, bhv_test_rng(&fx.fake.hal), &s, cmd, out);
}

static const body_twist_t forward = { 0.5f, 0.1f };

static void test_no_gap_passes_the_command_and_draws_nothing(void **state)
{
    (void)state;
    body_twist_t out;
    assert_false(step(false, false, 0.0f, 0u, forward, &out));
    assert_float_equal(out.v_mps, 0.5f, EPS);
    assert_float_equal(out.omega_radps, 0.1f, EPS);
    assert_int_equal(fx.fake.random_calls, 0);
}

static void test_front_gap_turns_on_the_spot_by_a_random_angle(void **state)
{
    (void)state;
    const uint32_t half = 0x80000000u; /* unit 0.5 → θ_g = π/2 + 0.5·π/2 = 3π/4 */
    hal_fake_script_random(&fx.fake, &half, 1);
    body_twist_t out;
    assert_true(step(true, false, 0.0f, 0u, forward, &out));
    assert_int_equal(fx.ga.phase, GAP_AVOIDANCE_TURNING);
    assert_float_equal(fx.ga.target_heading_rad, 2.356194f, EPS);
    assert_float_equal(out.v_mps, 0.0f, EPS);
    assert_float_equal(out.omega_radps, 0.66f, EPS); /* 6·2.356 saturated */
    assert_int_equal(fx.ga.turns, 1);
}

static void test_turn_ends_and_hands_back_when_front_is_clear(void **state)
{
    (void)state;
    const uint32_t half = 0x80000000u;
    hal_fake_script_random(&fx.fake, &half, 1);
    body_twist_t out;
    assert_true(step(true, false, 0.0f, 0u, forward, &out));
    /* part way: still turning, slower near the end (Eq. 3.3: 6·0.1 = 0.6) */
    assert_true(step(false, false, 2.256194f, 3000u, forward, &out));
    assert_float_equal(out.omega_radps, 0.6f, EPS);
    /* within 0.05 rad of 3π/4, front clear: motors back to the behaviour */
    assert_false(step(false, false, 2.34f, 4000u, forward, &out));
    assert_int_equal(fx.ga.phase, GAP_AVOIDANCE_IDLE);
    assert_float_equal(out.v_mps, 0.5f, EPS);
}

static void test_gap_still_ahead_after_a_turn_draws_another(void **state)
{
    (void)state;
    const uint32_t words[2] = { 0x80000000u, 0u }; /* 3π/4, then π/2 */
    hal_fake_script_random(&fx.fake, words, 2);
    body_twist_t out;
    assert_true(step(true, false, 0.0f, 0u, forward, &out));
    assert_true(step(true, false, 2.34f, 4000u, forward, &out));
    assert_int_equal(fx.ga.turns, 2);
    /* 2.34 + π/2 = 3.910796 → wrapped −2.372389 */
    assert_float_equal(fx.ga.target_heading_rad, -2.372389f, EPS);
    assert_float_equal(out.v_mps, 0.0f, EPS);
}

static void test_back_gap_is_ignored_when_driving_forward(void **state)
{
    (void)state;
    body_twist_t out;
    assert_false(step(false, true, 0.0f, 0u, forward, &out));
    assert_int_equal(fx.ga.turns, 0);
}

static void test_back_gap_triggers_when_reversing(void **state)
{
    (void)state;
    body_twist_t out;
    assert_true(step(false, true, 0.0f, 0u, (body_twist_t){ -0.3f, 0.0f }, &out));
    assert_int_equal(fx.ga.turns, 1);
    assert_float_equal(out.v_mps, 0.0f, EPS);
}

static void test_blocked_turn_times_out(void **state)
{
    (void)state;
    body_twist_t out;
    assert_true(step(true, false, 0.0f, 1000u, forward, &out));
    /* heading never changes (robot wedged); before the timeout it keeps turning */
    assert_true(step(false, false, 0.0f, 1000u + fx.cfg.turn_timeout_ms - 1u, forward, &out));
    assert_false(step(false, false, 0.0f, 1000u + fx.cfg.turn_timeout_ms, forward, &out));
    assert_int_equal(fx.ga.phase, GAP_AVOIDANCE_IDLE);
}

static void test_angles_stay_within_half_pi_and_pi(void **state)
{
    (void)state;
    fx.fake.random_seed = 12345u;
    for (int i = 0; i < 200; ++i) {
        gap_avoidance_init(&fx.ga);
        body_twist_t out;
        assert_true(step(true, false, 0.0f, 0u, forward, &out));
        const float turn = fx.ga.target_heading_rad < 0.0f ? fx.ga.target_heading_rad + FW_TWO_PI
                                                           : fx.ga.target_heading_rad;
        assert_true(turn >= FW_HALF_PI - EPS && turn <= FW_PI + EPS);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup(test_no_gap_passes_the_command_and_draws_nothing, setup),
        cmocka_unit_test_setup(test_front_gap_turns_on_the_spot_by_a_random_angle, setup),
        cmocka_unit_test_setup(test_turn_ends_and_hands_back_when_front_is_clear, setup),
        cmocka_unit_test_setup(test_gap_still_ahead_after_a_turn_draws_another, setup),
        cmocka_unit_test_setup(test_back_gap_is_ignored_when_driving_forward, setup),
        cmocka_unit_test_setup(test_back_gap_triggers_when_reversing, setup),
        cmocka_unit_test_setup(test_blocked_turn_times_out, setup),
        cmocka_unit_test_setup(test_angles_stay_within_half_pi_and_pi, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
