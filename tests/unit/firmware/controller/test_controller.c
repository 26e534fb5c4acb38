/* Tests for firmware/controller/controller.c: the seam's dispatch — every
 * kind in CTRL_LIST has a complete ops table and a name, a kind outside the
 * list is refused at init (and by ctrl_valid / ctrl_ops), and the shared
 * set check bounds a learner's set. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "controller/controller.h"
#include "hal_fake.h"

static hal_status_t no_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    return HAL_ERR_INVALID;
}

static void test_every_listed_controller_has_a_complete_ops_table(void **state)
{
    (void)state;
    const char *const names[] = { "fixed", "random", "mab", "q", "q:actions", "dqn", "dqn:actions", "host", "host:actions" }; /* DESIGN.md's controller table, and the host's */
    assert_int_equal(ROBOT_CTRL_COUNT, sizeof names / sizeof names[0]);
    for (int k = 0; k < (int)ROBOT_CTRL_COUNT; ++k) {
        const ctrl_ops_t *ops = ctrl_ops_for((robot_controller_t)k);
        assert_non_null(ops);
        assert_non_null(ops->valid);
        assert_non_null(ops->init);
        assert_non_null(ops->step);
        assert_non_null(ops->interval_end);
        assert_non_null(ops->counters);
        assert_string_equal(ops->name, names[k]);
        assert_string_equal(ctrl_name((robot_controller_t)k), names[k]);
    }
    /* §5.5.1: the Q learners iterate every second; the others at the robot's T. */
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_Q), 1000);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_Q_ACTIONS), 1000);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_HOST), 1000); /* a host learner's step, as q's */
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_HOST_ACTIONS), 1000);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_DQN), 1000); /* §6.2 keeps §5.5.1's second */
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_DQN_ACTIONS), 1000);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_MAB), 0);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_FIXED), 0);
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_COUNT), 0);
}

static void test_an_unknown_controller_kind_is_refused_at_init(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const bhv_set_t set = bhv_set_table_7_1();
    const ctrl_mab_config_t mab = ctrl_mab_default_config();
    const ctrl_env_t env = { .hal = &fake.hal,
                             .radio = { .owner = NULL, .send = no_send },
                             .heuristic = BHV_EXPLORING,
                             .set = &set,
                             .mab = &mab };
    ctrl_t c;
    memset(&c, 0, sizeof c);
    bhv_id_t first = BHV_COUNT;
    const robot_controller_t unknown[] = { ROBOT_CTRL_COUNT, (robot_controller_t)(ROBOT_CTRL_COUNT + 7),
                                           (robot_controller_t)-1 };
    for (unsigned i = 0; i < sizeof unknown / sizeof unknown[0]; ++i) {
        assert_null(ctrl_ops_for(unknown[i]));
        assert_null(ctrl_name(unknown[i]));
        assert_false(ctrl_valid(unknown[i], &env));
        assert_false(ctrl_init(&c, unknown[i], &env, &first));
    }
    assert_int_equal(first, BHV_COUNT);        /* nothing chosen */
    assert_int_equal(fake.random_calls, 0u);   /* nothing drawn */
    /* The same environment is fine for a listed kind. */
    assert_true(ctrl_init(&c, ROBOT_CTRL_FIXED, &env, &first));
    assert_int_equal(c.kind, ROBOT_CTRL_FIXED);
    assert_int_equal(first, BHV_EXPLORING);
}

static void test_a_learners_set_is_bounded_and_implemented(void **state)
{
    (void)state;
    bhv_set_t set = bhv_set_table_7_1();
    assert_true(ctrl_set_valid(&set));
    set.count = 0u;
    assert_false(ctrl_set_valid(&set));
    set.count = BHV_SET_MAX + 1u;
    assert_false(ctrl_set_valid(&set));
    set = bhv_set_table_7_1();
    set.ids[8] = BHV_COUNT;
    assert_false(ctrl_set_valid(&set));
    set.ids[8] = BHV_ACTION; /* implemented, but no heuristic */
    assert_false(ctrl_set_valid(&set));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_listed_controller_has_a_complete_ops_table),
        cmocka_unit_test(test_an_unknown_controller_kind_is_refused_at_init),
        cmocka_unit_test(test_a_learners_set_is_bounded_and_implemented),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
