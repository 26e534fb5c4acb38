/* Tests for firmware/controller/fixed.c: the fixed controller through the
 * seam — it starts cfg.heuristic, refuses one that is not implemented, and
 * never switches, draws or sends, whatever the intervals bring. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "controller/controller.h"
#include "hal_fake.h"

static hal_status_t no_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    fail_msg("the fixed controller sent a message");
    return HAL_ERR_INVALID;
}

static ctrl_env_t env_for(hal_fake_t *fake, bhv_id_t heuristic)
{
    const ctrl_env_t env = { .hal = &fake->hal,
                             .radio = { .owner = NULL, .send = no_send },
                             .heuristic = heuristic,
                             .set = NULL, /* not the fixed controller's */
                             .mab = NULL };
    return env;
}

static void test_fixed_starts_its_heuristic_and_refuses_an_unimplemented_one(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    ctrl_t c;
    bhv_id_t first = BHV_COUNT;
    const ctrl_env_t env = env_for(&fake, BHV_CIRCLING);
    assert_true(ctrl_init(&c, ROBOT_CTRL_FIXED, &env, &first));
    assert_int_equal(first, BHV_CIRCLING);
    assert_string_equal(ctrl_name(ROBOT_CTRL_FIXED), "fixed");
    const ctrl_env_t bad = env_for(&fake, BHV_COUNT);
    assert_false(ctrl_valid(ROBOT_CTRL_FIXED, &bad));
    assert_false(ctrl_init(&c, ROBOT_CTRL_FIXED, &bad, &first));
}

static void test_fixed_never_switches_draws_or_sends(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    ctrl_t c;
    bhv_id_t first = BHV_COUNT;
    const ctrl_env_t env = env_for(&fake, BHV_EXPLORING);
    assert_true(ctrl_init(&c, ROBOT_CTRL_FIXED, &env, &first));
    for (uint32_t i = 1u; i <= 50u; ++i) { /* 50 intervals, locked or not, good or bad */
        ctrl_answer_t a;
        ctrl_step(&c, &env, (i % 2u) == 0u, i * 40000u, &a);
        assert_false(a.apply);
        assert_false(a.decided);
        ctrl_interval_end(&c, &env, BHV_EXPLORING, (float)i * 0.01f, (i % 3u) == 0u, i * 40000u, &a);
        assert_false(a.apply);
        assert_false(a.decided);
    }
    assert_int_equal(fake.random_calls, 0u);
    assert_int_equal(fake.sent_count, 0u);
    assert_int_equal(ctrl_counters_of(&c).decisions, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fixed_starts_its_heuristic_and_refuses_an_unimplemented_one),
        cmocka_unit_test(test_fixed_never_switches_draws_or_sends),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
