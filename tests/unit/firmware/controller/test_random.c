/* Tests for firmware/controller/random.c: Simple Random (§4.5.3) through the
 * seam — each choice is one draw from the HAL's random source mapped onto
 * the set, made at init and at unlocked interval ends only. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include "controller/controller.h"
#include "hal_fake.h"
#include "hh/hh_random.h"

static hal_status_t no_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    fail_msg("the random controller sent a message");
    return HAL_ERR_INVALID;
}

static ctrl_env_t env_for(hal_fake_t *fake, const bhv_set_t *set)
{
    const ctrl_env_t env = { .hal = &fake->hal,
                             .radio = { .owner = NULL, .send = no_send },
                             .heuristic = BHV_COUNT, /* not the random controller's */
                             .set = set,
                             .mab = NULL };
    return env;
}

static void test_random_draws_each_choice_from_the_set_with_the_hal_source(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const uint32_t words[] = { 0x00000000u, 0xFFFFFFFFu, 0x9E3779B9u, 0x12345678u };
    assert_true(hal_fake_script_random(&fake, words, 4u));
    const bhv_set_t set = bhv_set_table_7_1();
    const ctrl_env_t env = env_for(&fake, &set);
    ctrl_t c;
    bhv_id_t first = BHV_COUNT;
    assert_true(ctrl_init(&c, ROBOT_CTRL_RANDOM, &env, &first));
    assert_int_equal(fake.random_calls, 1u);
    assert_int_equal(first, set.ids[hh_random_select(words[0], set.count)]);
    for (unsigned i = 1u; i < 4u; ++i) {
        ctrl_answer_t a;
        ctrl_interval_end(&c, &env, first, 0.3f, false, 40000u * i, &a);
        assert_true(a.apply);
        assert_false(a.decided);
        assert_int_equal(a.next, set.ids[hh_random_select(words[i], set.count)]);
        assert_int_equal(fake.random_calls, i + 1u);
    }
    assert_int_equal(ctrl_counters_of(&c).decisions, 3u);
}

static void test_random_keeps_a_locked_heuristic_and_never_switches_mid_interval(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    const bhv_set_t set = bhv_set_repository_5();
    const ctrl_env_t env = env_for(&fake, &set);
    ctrl_t c;
    bhv_id_t first = BHV_COUNT;
    assert_true(ctrl_init(&c, ROBOT_CTRL_RANDOM, &env, &first));
    for (uint32_t t = 50u; t < 40000u; t += 50u) {
        ctrl_answer_t a;
        ctrl_step(&c, &env, false, t, &a);
        assert_false(a.apply);
    }
    ctrl_answer_t a;
    ctrl_interval_end(&c, &env, first, 0.3f, true, 40000u, &a); /* an organism over a gap */
    assert_false(a.apply);
    assert_int_equal(fake.random_calls, 1u); /* the first choice only */
    assert_int_equal(ctrl_counters_of(&c).decisions, 0u);
}

static void test_random_refuses_an_empty_or_unimplemented_set(void **state)
{
    (void)state;
    hal_fake_t fake;
    hal_fake_init(&fake);
    bhv_set_t set = bhv_set_table_7_1();
    const ctrl_env_t env = env_for(&fake, &set);
    assert_true(ctrl_valid(ROBOT_CTRL_RANDOM, &env));
    set.ids[3] = BHV_COUNT;
    assert_false(ctrl_valid(ROBOT_CTRL_RANDOM, &env));
    set = bhv_set_table_7_1();
    set.count = 0u;
    ctrl_t c;
    bhv_id_t first = BHV_COUNT;
    assert_false(ctrl_init(&c, ROBOT_CTRL_RANDOM, &env, &first));
    assert_int_equal(fake.random_calls, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_draws_each_choice_from_the_set_with_the_hal_source),
        cmocka_unit_test(test_random_keeps_a_locked_heuristic_and_never_switches_mid_interval),
        cmocka_unit_test(test_random_refuses_an_empty_or_unimplemented_set),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
