/* Tests for firmware/behaviours/collision_avoidance.c: Alg. 4 and the
 * §4.3 multipliers, by hand with K_rise 1, K_ω 10, R_avoid 0.46 m. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/collision_avoidance.h"
#include "util/fw_math.h"

#define EPS 1e-4f

static void test_default_config_is_table_4_2(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    assert_float_equal(cfg.k_rise, 1.0f, EPS);
    assert_float_equal(cfg.k_omega, 10.0f, EPS);
    assert_float_equal(cfg.r_avoid_m, 0.46f, EPS);
}

static void test_nearest_picks_the_highest_proximity_ahead(void **state)
{
    (void)state;
    float ir[HAL_IR_COUNT] = { 0 };
    ir[2] = 0.5f;
    ir[10] = 0.2f;
    ir[6] = 0.9f; /* behind: ignored when driving forward */
    const obstacle_t ob = collision_avoidance_nearest(ir, true);
    assert_true(ob.seen);
    assert_float_equal(ob.distance_m, 0.265f, EPS); /* (1 − 0.5)·0.53 */
    assert_float_equal(ob.bearing_rad, FW_PI / 3.0f, EPS); /* sensor 2 at 60° */
}

static void test_nearest_ignores_sensors_abeam(void **state)
{
    (void)state;
    float ir[HAL_IR_COUNT] = { 0 };
    ir[3] = 0.99f; /* 90°: touching the wall alongside */
    ir[9] = 0.99f; /* 270° */
    assert_false(collision_avoidance_nearest(ir, true).seen);
    assert_false(collision_avoidance_nearest(ir, false).seen);
}

static void test_nearest_any_looks_all_around(void **state)
{
    (void)state;
    float ir[HAL_IR_COUNT] = { 0 };
    ir[6] = 0.5f; /* straight behind */
    ir[3] = 0.4f;
    const obstacle_t ob = collision_avoidance_nearest_any(ir);
    assert_true(ob.seen);
    assert_float_equal(ob.bearing_rad, FW_PI, EPS);
    assert_float_equal(ob.distance_m, 0.265f, EPS);
}

static void test_reversing_looks_behind_and_wraps_bearings_negative(void **state)
{
    (void)state;
    float ir[HAL_IR_COUNT] = { 0 };
    ir[7] = 0.6f; /* 210° CCW = −150° */
    ir[0] = 0.9f; /* ahead: ignored when reversing */
    const obstacle_t ob = collision_avoidance_nearest(ir, false);
    assert_float_equal(ob.bearing_rad, -2.617994f, EPS);
    assert_float_equal(ob.distance_m, 0.212f, EPS);
}

static void test_nothing_in_range_is_not_seen(void **state)
{
    (void)state;
    const float ir[HAL_IR_COUNT] = { 0 };
    const obstacle_t ob = collision_avoidance_nearest(ir, true);
    assert_false(ob.seen);
    assert_float_equal(ob.distance_m, HAL_IR_RANGE_M, EPS);
}

static void test_v_multi_follows_the_exponential_rise(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    assert_float_equal(collision_avoidance_v_multi(&cfg, 0.0f), 0.0f, EPS);
    assert_float_equal(collision_avoidance_v_multi(&cfg, 0.265f), 0.437906f, EPS);
    assert_float_equal(collision_avoidance_v_multi(&cfg, 0.46f), 0.632121f, EPS); /* 1 − 1/e */
}

static void test_omega_multi_steers_the_obstacle_abeam(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    /* θ (clockwise) = 30°: 10·(π/2 − π/6) = 10.471976, a left turn */
    assert_float_equal(collision_avoidance_omega_multi(&cfg, FW_PI / 6.0f), 10.471976f, EPS);
    /* θ = −30°: 10·(−π/2 + π/6), a right turn */
    assert_float_equal(collision_avoidance_omega_multi(&cfg, -FW_PI / 6.0f), -10.471976f, EPS);
    /* abeam on either side: no turn */
    assert_float_equal(collision_avoidance_omega_multi(&cfg, FW_HALF_PI), 0.0f, EPS);
    assert_float_equal(collision_avoidance_omega_multi(&cfg, -FW_HALF_PI), 0.0f, EPS);
    /* θ = 0 falls in the "otherwise" case: −10·π/2 */
    assert_float_equal(collision_avoidance_omega_multi(&cfg, 0.0f), -15.707963f, EPS);
    /* θ = π is "otherwise" too: 10·(−π/2 − π) */
    assert_float_equal(collision_avoidance_omega_multi(&cfg, FW_PI), -47.123890f, 1e-3f);
}

static void test_obstacle_ahead_right_slows_and_turns_left(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    float ir[HAL_IR_COUNT] = { 0 };
    ir[11] = 0.7f; /* bearing 330° = 30° to the right; d = 0.159 m */
    const obstacle_t ob = collision_avoidance_nearest(ir, true);
    const body_twist_t out = collision_avoidance_apply(&cfg, &drive, &ob, (body_twist_t){ 0.5f, 0.0f });
    assert_float_equal(out.v_mps, 0.5f * 0.292241f, EPS); /* v·(1 − e^(−0.159/0.46)) */
    assert_float_equal(out.omega_radps, 0.66f, EPS);      /* +10.47 saturated at Ω_max */
}

static void test_obstacle_beyond_r_avoid_leaves_command_alone(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    float ir[HAL_IR_COUNT] = { 0 };
    ir[0] = 0.05f; /* d = 0.5035 m > R_avoid */
    const obstacle_t ob = collision_avoidance_nearest(ir, true);
    assert_true(ob.seen);
    const body_twist_t out = collision_avoidance_apply(&cfg, &drive, &ob, (body_twist_t){ 0.4f, 0.1f });
    assert_float_equal(out.v_mps, 0.4f, EPS);
    assert_float_equal(out.omega_radps, 0.1f, EPS);
}

static void test_obstacle_at_60_degrees_left_turns_right_less_hard(void **state)
{
    (void)state;
    const collision_avoidance_config_t cfg = collision_avoidance_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    float ir[HAL_IR_COUNT] = { 0 };
    ir[2] = 0.5f; /* 60° left (θ_cw = −60°), d = 0.265 */
    const obstacle_t ob = collision_avoidance_nearest(ir, true);
    /* ω_multi = 10·(−π/2 + π/3) = −5.235988; 0.2 − 5.236 saturates at −Ω_max */
    const body_twist_t out = collision_avoidance_apply(&cfg, &drive, &ob, (body_twist_t){ 0.5f, 0.2f });
    assert_float_equal(out.v_mps, 0.5f * 0.437906f, EPS);
    assert_float_equal(out.omega_radps, -0.66f, EPS);
    assert_float_equal(collision_avoidance_omega_multi(&cfg, -FW_PI / 3.0f), -5.235988f, EPS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_config_is_table_4_2),
        cmocka_unit_test(test_nearest_picks_the_highest_proximity_ahead),
        cmocka_unit_test(test_nearest_ignores_sensors_abeam),
        cmocka_unit_test(test_reversing_looks_behind_and_wraps_bearings_negative),
        cmocka_unit_test(test_nearest_any_looks_all_around),
        cmocka_unit_test(test_nothing_in_range_is_not_seen),
        cmocka_unit_test(test_v_multi_follows_the_exponential_rise),
        cmocka_unit_test(test_omega_multi_steers_the_obstacle_abeam),
        cmocka_unit_test(test_obstacle_ahead_right_slows_and_turns_left),
        cmocka_unit_test(test_obstacle_beyond_r_avoid_leaves_command_alone),
        cmocka_unit_test(test_obstacle_at_60_degrees_left_turns_right_less_hard),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
