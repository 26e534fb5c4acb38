/* Tests for firmware/behaviours/action.c: the 14 bins of Eq. 5.2 and their
 * values, the primitive executing the action in its context through the
 * registry (twist, Alg. 4 and 5 flags, gripper only when it changes
 * something), and that it is no heuristic a set or fixed:NAME may name. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/action.h"
#include "behaviours/heuristic.h"
#include "behaviours/heuristic_set.h"
#include "bhv_test.h"
#include "hal_fake.h"

typedef struct fixture {
    hal_fake_t fake;
    bhv_config_t cfg;
    diff_drive_config_t drive;
    target_reaching_config_t reach;
    neighbours_t nb;
    sense_t s;
    bhv_test_ctx_t t;
    bhv_state_t st;
} fixture_t;

static void setup(fixture_t *f)
{
    memset(f, 0, sizeof *f);
    hal_fake_init(&f->fake);
    f->cfg = bhv_default_config();
    f->drive = diff_drive_default_config();
    f->reach = target_reaching_default_config();
    neighbours_init(&f->nb);
    sense_read(&f->fake.hal, &f->s);
    f->t = (bhv_test_ctx_t){ &f->fake.hal, &f->s, &f->nb, &f->drive, &f->cfg, &f->reach, NULL };
    assert_true(bhv_test_enter(&f->st, BHV_ACTION, &f->t));
}

/* One registry step of the primitive with `action` in its context. */
static bhv_output_t step_with(fixture_t *f, uint8_t action)
{
    bhv_ctx_t c = bhv_test_ctx(&f->t, f->st.id);
    c.action = action;
    bhv_output_t out;
    bhv_step(&f->st, &f->cfg, &c, &out);
    return out;
}

static void test_fourteen_bins_span_the_ranges_of_eq_5_2(void **state)
{
    (void)state;
    assert_int_equal(ACTION_COUNT, 14);
    assert_true(ACTION_COUNT <= 16); /* the Q-score row, the table's k */
    const action_config_t cfg = action_default_config();
    const float vmax = 0.5f, wmax = 0.66f; /* Table 3.1 */
    bool seen[ACTION_V_BIN_COUNT][ACTION_OMEGA_BIN_COUNT] = { { false } };
    for (uint8_t a = 0; a < ACTION_COUNT; ++a) {
        action_cmd_t c;
        assert_true(action_decode(&cfg, a, &c));
        assert_non_null(action_name(a));
        for (uint8_t b = 0; b < a; ++b) {
            assert_string_not_equal(action_name(a), action_name(b));
        }
        int vi = -1, wi = -1;
        const float vs[ACTION_V_BIN_COUNT] = { 0.0f, 0.5f * vmax, vmax, -0.5f * vmax };
        const float ws[ACTION_OMEGA_BIN_COUNT] = { 0.0f, wmax, -wmax };
        for (int i = 0; i < (int)ACTION_V_BIN_COUNT; ++i) {
            vi = c.twist.v_mps == vs[i] ? i : vi;
        }
        for (int i = 0; i < (int)ACTION_OMEGA_BIN_COUNT; ++i) {
            wi = c.twist.omega_radps == ws[i] ? i : wi;
        }
        assert_true(vi >= 0 && wi >= 0); /* every value is a bin */
        if (a < ACTION_CONNECT) {
            assert_int_equal(c.gripper, BHV_GRIPPER_KEEP);
            assert_false(seen[vi][wi]); /* the 12 motion bins are the product, once each */
            seen[vi][wi] = true;
        } else {
            assert_true(c.twist.v_mps == 0.0f && c.twist.omega_radps == 0.0f); /* stand to connect or let go */
        }
    }
    action_cmd_t c;
    assert_true(action_decode(&cfg, ACTION_CONNECT, &c) && c.gripper == BHV_GRIPPER_CONNECT);
    assert_true(action_decode(&cfg, ACTION_RELEASE, &c) && c.gripper == BHV_GRIPPER_RELEASE);
    assert_true(action_decode(&cfg, ACTION_FULL_LEFT, &c));
    assert_true(c.twist.v_mps == vmax && c.twist.omega_radps == wmax);
    assert_true(action_decode(&cfg, ACTION_BACK_RIGHT, &c));
    assert_true(c.twist.v_mps == -0.25f && c.twist.omega_radps == -wmax);
    assert_string_equal(action_name(ACTION_STOP), "stop");
    assert_string_equal(action_name(ACTION_HALF_RIGHT), "half_right");
    /* Out of range: false, and the stop action's command. */
    assert_false(action_decode(&cfg, ACTION_COUNT, &c));
    assert_true(c.twist.v_mps == 0.0f && c.twist.omega_radps == 0.0f && c.gripper == BHV_GRIPPER_KEEP);
    assert_null(action_name(ACTION_COUNT));
}

/* Each action's twist is the output, with Alg. 5 on and Alg. 4 on exactly
 * while the robot moves; no beacon, no LED, no control message. */
static void test_the_primitive_drives_the_action_in_its_context(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    const action_config_t cfg = action_default_config();
    for (uint8_t a = 0; a < ACTION_COUNT; ++a) {
        action_cmd_t c;
        assert_true(action_decode(&cfg, a, &c));
        const bhv_output_t out = step_with(&f, a);
        assert_true(out.cmd.v_mps == c.twist.v_mps && out.cmd.omega_radps == c.twist.omega_radps);
        assert_true(out.avoid_gaps);
        assert_int_equal(out.avoid_collisions, c.twist.v_mps != 0.0f);
        assert_false(out.beacon);
        assert_false(out.led_set);
        assert_false(out.send_control);
        assert_int_equal(f.st.u.action.action, a);
    }
    /* The action changes with the context alone: the primitive keeps no plan. */
    bhv_output_t out = step_with(&f, ACTION_FULL);
    assert_true(out.cmd.v_mps == 0.5f && out.cmd.omega_radps == 0.0f);
    out = step_with(&f, ACTION_SPIN_LEFT);
    assert_true(out.cmd.v_mps == 0.0f && out.cmd.omega_radps == 0.66f);
    /* A value out of range stands still. */
    out = step_with(&f, 200u);
    assert_true(out.cmd.v_mps == 0.0f && out.cmd.omega_radps == 0.0f && out.gripper == BHV_GRIPPER_KEEP);
    assert_int_equal(f.st.u.action.action, ACTION_STOP);
}

/* Connect latches while the gripper is open, release lets go while it is
 * connected; the motion actions keep a connection. */
static void test_the_gripper_is_asked_only_what_changes_it(void **state)
{
    (void)state;
    fixture_t f;
    setup(&f);
    f.s.gripper = HAL_GRIPPER_OPEN;
    assert_int_equal(step_with(&f, ACTION_CONNECT).gripper, BHV_GRIPPER_CONNECT);
    assert_int_equal(step_with(&f, ACTION_RELEASE).gripper, BHV_GRIPPER_KEEP);
    f.s.gripper = HAL_GRIPPER_CONNECTED;
    assert_int_equal(step_with(&f, ACTION_CONNECT).gripper, BHV_GRIPPER_KEEP);
    for (uint8_t a = 0; a < ACTION_CONNECT; ++a) {
        assert_int_equal(step_with(&f, a).gripper, BHV_GRIPPER_KEEP);
    }
    assert_int_equal(step_with(&f, ACTION_RELEASE).gripper, BHV_GRIPPER_RELEASE);
    /* Left (a console switch), it lets go of its partner as every behaviour does. */
    bhv_output_t out;
    const bhv_ctx_t c = bhv_test_ctx(&f.t, f.st.id);
    bhv_exit(&f.st, &f.cfg, &c, &out);
    assert_int_equal(out.gripper, BHV_GRIPPER_RELEASE);
}

static void test_the_primitive_is_no_heuristic(void **state)
{
    (void)state;
    assert_string_equal(bhv_name(BHV_ACTION), "action");
    assert_true(bhv_implemented(BHV_ACTION));
    assert_false(bhv_heuristic(BHV_ACTION));
    assert_true(bhv_heuristic(BHV_EXPLORING));
    assert_false(bhv_cooperative(BHV_ACTION)); /* no teams over actions */
    const bhv_ops_t *ops = bhv_ops_of(BHV_ACTION);
    assert_true((ops->flags & BHV_FLAG_STALL_WATCH) == 0u); /* the heuristics' recovery is not the learner's */
    assert_true((ops->flags & BHV_FLAG_BEACON) == 0u);
    bhv_set_t set = bhv_set_table_7_1();
    assert_false(bhv_set_parse("exploring,action", &set));
    assert_false(bhv_set_parse("action", &set));
    assert_int_equal(set.count, 9); /* untouched */
    const bhv_set_t tables[3] = { bhv_set_table_7_1(), bhv_set_table_7_2(), bhv_set_repository_5() };
    for (unsigned k = 0; k < 3u; ++k) {
        assert_int_equal(bhv_set_index_of(&tables[k], BHV_ACTION), -1);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fourteen_bins_span_the_ranges_of_eq_5_2),
        cmocka_unit_test(test_the_primitive_drives_the_action_in_its_context),
        cmocka_unit_test(test_the_gripper_is_asked_only_what_changes_it),
        cmocka_unit_test(test_the_primitive_is_no_heuristic),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
