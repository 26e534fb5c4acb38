/* Tests for firmware/motion/target_reaching.c against Eq. 3.3 by hand
 * (V_multi 10, Ω_multi 6, V_max 0.5, Ω_max 0.66, thresholds 0.02). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "motion/target_reaching.h"

#define EPS 1e-5f

static void test_default_config_is_table_3_1(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    assert_float_equal(cfg.v_multi, 10.0f, EPS);
    assert_float_equal(cfg.omega_multi, 6.0f, EPS);
}

static void test_far_target_ahead_gives_v_max_and_no_turn(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    /* d_forward·V_multi = 10 ≥ V_max; θ = 0 < θ_threshold */
    const body_twist_t t = target_reaching_twist(&cfg, &drive, 1.0f, 0.0f, 0.0f);
    assert_float_equal(t.v_mps, 0.5f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, EPS);
}

static void test_near_target_slows_in_proportion(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    /* d_forward = 0.03 → v = 0.3; θ = 0.05 → ω = 0.3 */
    const body_twist_t t = target_reaching_twist(&cfg, &drive, 0.03f, 0.0f, 0.05f);
    assert_float_equal(t.v_mps, 0.3f, EPS);
    assert_float_equal(t.omega_radps, 0.3f, EPS);
}

static void test_off_axis_target_uses_forward_component(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    /* (0.03, 0.04): d_error 0.05, θ_error 0.927295, d_forward 0.03 → v 0.3;
     * θ_target = θ_error: 6·0.927 ≥ Ω_max → 0.66 */
    const body_twist_t t = target_reaching_point(&cfg, &drive, 0.03f, 0.04f);
    assert_float_equal(t.v_mps, 0.3f, EPS);
    assert_float_equal(t.omega_radps, 0.66f, EPS);
}

static void test_negative_heading_error_turns_clockwise(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    const body_twist_t t = target_reaching_twist(&cfg, &drive, 1.0f, 0.0f, -0.05f);
    assert_float_equal(t.omega_radps, -0.3f, EPS);
    const body_twist_t big = target_reaching_twist(&cfg, &drive, 1.0f, 0.0f, -2.0f);
    assert_float_equal(big.omega_radps, -0.66f, EPS);
}

static void test_inside_thresholds_stops(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    const body_twist_t t = target_reaching_twist(&cfg, &drive, 0.01f, 0.01f, 0.01f);
    assert_float_equal(t.v_mps, 0.0f, EPS);
    assert_float_equal(t.omega_radps, 0.0f, EPS);
    assert_true(target_reached(&cfg, 0.01f, 0.01f, 0.01f));
    assert_false(target_reached(&cfg, 0.03f, 0.0f, 0.0f));
    assert_false(target_reached(&cfg, 0.0f, 0.0f, 0.03f));
}

static void test_target_behind_reverses_up_to_v_max(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    /* d_forward = −0.03 → v = −0.3; far behind → −V_max */
    assert_float_equal(target_reaching_twist(&cfg, &drive, -0.03f, 0.0f, 0.0f).v_mps, -0.3f, EPS);
    assert_float_equal(target_reaching_twist(&cfg, &drive, -1.0f, 0.0f, 0.0f).v_mps, -0.5f, EPS);
}

static void test_turn_on_the_spot_until_within_tolerance_or_timed_out(void **state)
{
    (void)state;
    const target_reaching_config_t cfg = target_reaching_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    body_twist_t cmd = { .v_mps = 9.0f, .omega_radps = 9.0f };
    /* 1 rad to go, CCW: Eq. 3.3 with no distance, Ω_max (6 × 1 > 0.66). */
    assert_true(target_reaching_turn(&cfg, &drive, 0.0f, 1.0f, 0.05f, 1000u, 0u, 8000u, &cmd));
    assert_float_equal(cmd.v_mps, 0.0f, 1e-6f);
    assert_float_equal(cmd.omega_radps, 0.66f, 1e-6f);
    /* Across ±π the short way: 3.0 → −3.0 is 0.283 rad CCW, and back CW. */
    assert_true(target_reaching_turn(&cfg, &drive, 3.0f, -3.0f, 0.05f, 1000u, 0u, 8000u, &cmd));
    assert_true(cmd.omega_radps > 0.0f);
    assert_true(target_reaching_turn(&cfg, &drive, -3.0f, 3.0f, 0.05f, 1000u, 0u, 8000u, &cmd));
    assert_true(cmd.omega_radps < 0.0f);
    /* Within tolerance: over, *cmd untouched. */
    cmd = (body_twist_t){ .v_mps = 9.0f, .omega_radps = 9.0f };
    assert_false(target_reaching_turn(&cfg, &drive, 0.0f, 0.04f, 0.05f, 1000u, 0u, 8000u, &cmd));
    assert_float_equal(cmd.v_mps, 9.0f, 0.0f);
    /* Timed out (also across the clock's wrap). */
    assert_false(target_reaching_turn(&cfg, &drive, 0.0f, 1.0f, 0.05f, 8000u, 0u, 8000u, &cmd));
    assert_true(target_reaching_turn(&cfg, &drive, 0.0f, 1.0f, 0.05f, 100u, 0xFFFFFF00u, 8000u, &cmd));
    assert_false(target_reaching_turn(&cfg, &drive, 0.0f, 1.0f, 0.05f, 8000u, 0xFFFFFF00u, 8000u, &cmd));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_turn_on_the_spot_until_within_tolerance_or_timed_out),
        cmocka_unit_test(test_default_config_is_table_3_1),
        cmocka_unit_test(test_far_target_ahead_gives_v_max_and_no_turn),
        cmocka_unit_test(test_near_target_slows_in_proportion),
        cmocka_unit_test(test_off_axis_target_uses_forward_component),
        cmocka_unit_test(test_negative_heading_error_turns_clockwise),
        cmocka_unit_test(test_inside_thresholds_stops),
        cmocka_unit_test(test_target_behind_reverses_up_to_v_max),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
