/* Tests for firmware/motion/kinematics.c against Eq. 3.1, 3.2 by hand. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "motion/kinematics.h"

#define EPS 1e-5f

static void test_default_config_is_table_3_1(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    assert_float_equal(cfg.wheel_base_m, 0.4f, EPS);
    assert_float_equal(cfg.wheel_radius_m, 0.167f, EPS);
    assert_float_equal(cfg.v_max_mps, 0.5f, EPS);
    assert_float_equal(cfg.omega_max_radps, 0.66f, EPS);
}

static void test_straight_line_drives_both_wheels_at_v_over_r(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    /* (2·0.5 ± 0) / (2·0.167) = 2.994012 rad/s */
    const wheel_speeds_t w = diff_drive_wheels_from_twist(&cfg, (body_twist_t){ 0.5f, 0.0f });
    assert_float_equal(w.left_radps, 2.994012f, EPS);
    assert_float_equal(w.right_radps, 2.994012f, EPS);
}

static void test_left_turn_speeds_up_the_right_wheel(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    /* v = 0.2, ω = 0.5: ωL = 0.2; right = 0.6/0.334, left = 0.2/0.334 */
    const wheel_speeds_t w = diff_drive_wheels_from_twist(&cfg, (body_twist_t){ 0.2f, 0.5f });
    assert_float_equal(w.right_radps, 1.796407f, EPS);
    assert_float_equal(w.left_radps, 0.598802f, EPS);
}

static void test_turn_on_the_spot_gives_opposite_wheels(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    /* v = 0, ω = −0.66: ωL = −0.264; right = −0.264/0.334 */
    const wheel_speeds_t w = diff_drive_wheels_from_twist(&cfg, (body_twist_t){ 0.0f, -0.66f });
    assert_float_equal(w.right_radps, -0.790419f, EPS);
    assert_float_equal(w.left_radps, 0.790419f, EPS);
}

static void test_twist_from_wheels_inverts_eq_3_1_and_3_2(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    const body_twist_t t = diff_drive_twist_from_wheels(&cfg, (wheel_speeds_t){ 0.598802f, 1.796407f });
    assert_float_equal(t.v_mps, 0.2f, EPS);
    assert_float_equal(t.omega_radps, 0.5f, EPS);

    const body_twist_t back = diff_drive_twist_from_wheels(
        &cfg, diff_drive_wheels_from_twist(&cfg, (body_twist_t){ -0.31f, 0.27f }));
    assert_float_equal(back.v_mps, -0.31f, EPS);
    assert_float_equal(back.omega_radps, 0.27f, EPS);
}

static void test_saturate_clamps_to_v_max_and_omega_max(void **state)
{
    (void)state;
    const diff_drive_config_t cfg = diff_drive_default_config();
    const body_twist_t hi = diff_drive_saturate(&cfg, (body_twist_t){ 0.8f, -1.0f });
    assert_float_equal(hi.v_mps, 0.5f, EPS);
    assert_float_equal(hi.omega_radps, -0.66f, EPS);
    const body_twist_t lo = diff_drive_saturate(&cfg, (body_twist_t){ -2.0f, 3.0f });
    assert_float_equal(lo.v_mps, -0.5f, EPS);
    assert_float_equal(lo.omega_radps, 0.66f, EPS);
    const body_twist_t in = diff_drive_saturate(&cfg, (body_twist_t){ 0.1f, 0.2f });
    assert_float_equal(in.v_mps, 0.1f, EPS);
    assert_float_equal(in.omega_radps, 0.2f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_is_table_3_1),
        cmocka_unit_test(test_straight_line_drives_both_wheels_at_v_over_r),
        cmocka_unit_test(test_left_turn_speeds_up_the_right_wheel),
        cmocka_unit_test(test_turn_on_the_spot_gives_opposite_wheels),
        cmocka_unit_test(test_twist_from_wheels_inverts_eq_3_1_and_3_2),
        cmocka_unit_test(test_saturate_clamps_to_v_max_and_omega_max),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
