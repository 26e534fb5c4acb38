/* Adding a heuristic, shown: the test-only Standing heuristic (standing.h)
 * registered by one line (tests/unit/firmware/behaviours/CMakeLists.txt)
 * gets an id after Table 7.1's nine, a name, a configuration and a state in
 * the registry's tables, and runs through the same dispatch and robot as
 * the others. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "behaviours/heuristic.h"
#include "hal_fake.h"
#include "robot/robot.h"

static void test_one_line_registers_id_name_config_and_state(void **state)
{
    (void)state;
    assert_int_equal(BHV_STANDING, BHV_ACTION + 1); /* after the repository's own list */
    assert_int_equal(BHV_COUNT, 12);                 /* and Latching (below) */
    assert_string_equal(bhv_name(BHV_STANDING), "standing");
    assert_int_equal(bhv_from_name("standing"), BHV_STANDING);
    assert_true(bhv_implemented(BHV_STANDING));
    const bhv_config_t cfg = bhv_default_config();
    assert_int_equal(cfg.standing.colour, HAL_LED_BLUE);
    assert_true(sizeof(((bhv_state_t *)NULL)->u) >= sizeof(standing_state_t));
}

static void test_a_robot_runs_it_and_applies_its_led(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_FIXED;
    cfg.heuristic = BHV_STANDING;
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    for (int i = 0; i < 3; ++i) {
        robot_step(&robot);
    }
    assert_int_equal(robot.bhv.id, BHV_STANDING);
    assert_int_equal(robot.bhv.u.standing.ticks, 3);
    assert_int_equal(fake.led, HAL_LED_BLUE);
    const hal_fake_motor_cmd_t *m = hal_fake_last_motor(&fake);
    assert_non_null(m);
    assert_float_equal(m->left_radps, 0.0f, 1e-6f);
    assert_float_equal(m->right_radps, 0.0f, 1e-6f);
}

/* A switch at an interval's end comes after the tick's step: when that step
 * has just connected the gripper, the exit must see it connected (the HAL's
 * state, not the tick's snapshot) and let go. */
static void test_a_switch_at_an_interval_end_releases_a_gripper_connected_that_tick(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    robot_config_t cfg = robot_default_config();
    cfg.controller = ROBOT_CTRL_RANDOM;
    cfg.set = (bhv_set_t){ .ids = { BHV_LATCHING, BHV_STANDING }, .count = 2u };
    const uint32_t words[2] = { 0u, 0xFFFFFFFFu }; /* init: Latching; the interval's end: Standing */
    assert_true(hal_fake_script_random(&fake, words, 2u));
    robot_t robot;
    assert_true(robot_init(&robot, &fake.hal, &cfg));
    assert_int_equal(robot.bhv.id, BHV_LATCHING);
    const uint32_t end_ms = cfg.reward.interval_ms;
    robot.cfg.bhv.latching.connect_at_ms = end_ms; /* connects on the interval's last tick */
    for (uint32_t t = cfg.control_period_ms; t <= end_ms; t += cfg.control_period_ms) {
        fake.now_ms = t;
        robot_step(&robot);
    }
    assert_int_equal(fake.connect_calls, 1);
    assert_int_equal(robot.bhv.id, BHV_STANDING); /* switched in that same tick */
    assert_int_equal(fake.disconnect_calls, 1);
    assert_int_equal(fake.gripper, HAL_GRIPPER_OPEN);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_line_registers_id_name_config_and_state),
        cmocka_unit_test(test_a_robot_runs_it_and_applies_its_led),
        cmocka_unit_test(test_a_switch_at_an_interval_end_releases_a_gripper_connected_that_tick),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
