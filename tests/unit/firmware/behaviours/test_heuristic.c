/* Tests for firmware/behaviours/heuristic.c: names, ids, dispatch, exit. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/heuristic.h"
#include "hal_fake.h"

static void test_names_follow_table_7_1_numbering(void **state)
{
    (void)state;
    assert_string_equal(bhv_name(BHV_BRIDGING_H), "bridging_h"); /* H0 */
    assert_string_equal(bhv_name(BHV_EXPLORING), "exploring");   /* H2 */
    assert_string_equal(bhv_name(BHV_NEIGHBOURHOOD), "neighbourhood"); /* H7 */
    assert_string_equal(bhv_name(BHV_BRIDGING_V), "bridging_v"); /* H8 */
    assert_int_equal(BHV_EXPLORING, 2);
    assert_int_equal(BHV_COUNT, 9);
    assert_null(bhv_name(BHV_COUNT));
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        assert_int_equal(bhv_from_name(bhv_name((bhv_id_t)i)), i);
    }
    assert_int_equal(bhv_from_name("teleporting"), BHV_COUNT);
}

static void test_enter_refuses_unimplemented_and_keeps_state(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_enter(&st, BHV_EXPLORING, &ctx));
    assert_false(bhv_enter(&st, BHV_COUNT, &ctx));
    assert_int_equal(st.id, BHV_EXPLORING);
    assert_false(bhv_implemented(BHV_COUNT));
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        assert_true(bhv_implemented((bhv_id_t)i)); /* Table 7.1's nine */
    }
    assert_true(bhv_implemented(BHV_FLOCKING));
    assert_true(bhv_enter(&st, BHV_FLOCKING, &ctx));
    bhv_output_t out;
    bhv_step(&st, &ctx, &out);
    assert_true(out.beacon); /* teammates need our position */
}

static void test_step_routes_to_exploring_with_avoidance_on(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) s.dirt[i] = 1.0f;
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_enter(&st, BHV_EXPLORING, &ctx));
    bhv_output_t out;
    bhv_step(&st, &ctx, &out);
    assert_float_equal(out.cmd.v_mps, cfg.exploring.v_exp_mps, 0.0f);
    assert_true(out.avoid_collisions);
    assert_true(out.avoid_gaps);
    assert_false(bhv_locked(&st));
}

static void test_exit_releases_the_gripper(void **state)
{
    (void)state;
    hal_fake_t f;
    hal_fake_init(&f);
    f.gripper = HAL_GRIPPER_CONNECTED;
    const bhv_config_t cfg = bhv_default_config();
    const diff_drive_config_t drive = diff_drive_default_config();
    sense_t s = { 0 };
    s.gripper = HAL_GRIPPER_CONNECTED;
    const neighbours_t none = { .count = 0u, .replaced = 0u };
    const target_reaching_config_t reach = target_reaching_default_config();
    const bhv_ctx_t ctx = { &f.hal, &s, &none, &drive, &cfg, &reach, NULL };
    bhv_state_t st;
    assert_true(bhv_enter(&st, BHV_EXPLORING, &ctx));
    bhv_exit(&st, &ctx);
    assert_int_equal(f.disconnect_calls, 1);
    assert_int_equal(f.gripper, HAL_GRIPPER_OPEN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_follow_table_7_1_numbering),
        cmocka_unit_test(test_enter_refuses_unimplemented_and_keeps_state),
        cmocka_unit_test(test_step_routes_to_exploring_with_avoidance_on),
        cmocka_unit_test(test_exit_releases_the_gripper),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
