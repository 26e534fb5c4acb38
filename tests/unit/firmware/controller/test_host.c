/* Tests for firmware/controller/host.c: the host controller through the
 * seam on the fake HAL — it starts on the host's choice (or choice 0), it
 * switches when the host's choice changes and not while locked, ignores an
 * index out of range, reports each interval as an iteration with Table
 * 5.1's states and Eq. 5.3's r_u of the choice that ran, and the actions
 * form drives the action primitive with the chosen bin. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "hal_fake.h"
#include "radio_port.h"
#include "behaviours/action.h"
#include "controller/controller.h"

typedef struct bot {
    hal_fake_t fake;
    ctrl_t c;
    ctrl_q_config_t cfg;
    bhv_set_t set;
    sense_t sense;
    neighbours_t nb;
    ctrl_answer_t last;
    bhv_id_t running;
    uint8_t action;
} bot_t;

static bot_t g_bot;

static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    fail_msg("the host controller sends nothing");
    return HAL_ERR_INVALID;
}

static ctrl_env_t env_of(bot_t *b)
{
    const ctrl_env_t env = { .hal = &b->fake.hal,
                             .radio = { .owner = b, .send = port_send, .receive = radio_port_receive_owner },
                             .heuristic = BHV_COUNT,
                             .set = &b->set,
                             .q = &b->cfg,
                             .sense = &b->sense,
                             .neighbours = &b->nb };
    return env;
}

static void apply(bot_t *b)
{
    if (b->last.act) {
        b->action = b->last.action;
    }
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

static void setup(robot_controller_t kind, int32_t first_choice)
{
    bot_t *b = &g_bot;
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->fake.robot_id = 3u;
    b->fake.host_choice = first_choice;
    b->cfg = ctrl_q_default_config();
    b->set = bhv_set_table_7_2();
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b);
    assert_true(ctrl_init(&b->c, kind, &env, &b->running));
    b->action = ACTION_COUNT;
}

static void step(bool locked)
{
    bot_t *b = &g_bot;
    memset(&b->last, 0, sizeof b->last);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b);
    ctrl_step(&b->c, &env, locked, b->fake.now_ms, &b->last);
    apply(b);
}

static void interval_end(bhv_id_t ran, float f_mps)
{
    bot_t *b = &g_bot;
    memset(&b->last, 0, sizeof b->last);
    b->fake.now_ms += 1000u;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b);
    ctrl_interval_end(&b->c, &env, ran, f_mps, false, b->fake.now_ms, &b->last);
    apply(b);
}

static void test_it_needs_a_set_and_the_q_configuration_and_takes_no_table(void **state)
{
    (void)state;
    setup(ROBOT_CTRL_HOST, HAL_HOST_CHOICE_NONE);
    bot_t *b = &g_bot;
    ctrl_env_t env = env_of(b);
    assert_true(ctrl_valid(ROBOT_CTRL_HOST, &env));         /* no storage given */
    assert_true(ctrl_valid(ROBOT_CTRL_HOST_ACTIONS, &env));
    env.q = NULL;
    assert_false(ctrl_valid(ROBOT_CTRL_HOST, &env));
    assert_false(ctrl_valid(ROBOT_CTRL_HOST_ACTIONS, &env));
    env = env_of(b);
    b->set.count = 0u;
    assert_false(ctrl_valid(ROBOT_CTRL_HOST, &env));
    assert_string_equal(ctrl_name(ROBOT_CTRL_HOST), "host");
    assert_string_equal(ctrl_name(ROBOT_CTRL_HOST_ACTIONS), "host:actions");
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_HOST), 1000u);
    assert_true(ctrl_beacons(ROBOT_CTRL_HOST));
}

static void test_it_starts_on_the_hosts_choice_or_the_first_of_the_set(void **state)
{
    (void)state;
    setup(ROBOT_CTRL_HOST, HAL_HOST_CHOICE_NONE);
    assert_int_equal(g_bot.running, g_bot.set.ids[0]);
    setup(ROBOT_CTRL_HOST, 5);
    assert_int_equal(g_bot.running, g_bot.set.ids[5]);
    assert_int_not_equal(g_bot.set.ids[5], g_bot.set.ids[0]);
}

static void test_it_switches_when_the_host_chooses_anew_but_not_while_locked(void **state)
{
    (void)state;
    setup(ROBOT_CTRL_HOST, 0);
    bot_t *b = &g_bot;
    step(false);
    assert_false(b->last.apply); /* the same choice: nothing to do */
    b->fake.host_choice = 2;
    step(true); /* an organism over a gap keeps its heuristic */
    assert_false(b->last.apply);
    assert_int_equal(b->running, b->set.ids[0]);
    step(false);
    assert_true(b->last.apply);
    assert_int_equal(b->running, b->set.ids[2]);
    b->fake.host_choice = 99; /* out of range: kept */
    step(false);
    assert_false(b->last.apply);
    assert_int_equal(b->running, b->set.ids[2]);
    b->fake.host_choice = HAL_HOST_CHOICE_NONE;
    step(false);
    assert_false(b->last.apply);
    assert_int_equal(ctrl_counters_of(&b->c).decisions, 1);
    assert_int_equal(b->fake.sent_count, 0);
}

/* r_u = f / 0.01 m/s (percent units, Eq. 5.3); s' is Table 5.1's bits now. */
static void test_each_interval_is_reported_with_its_states_and_eq_5_3_reward(void **state)
{
    (void)state;
    setup(ROBOT_CTRL_HOST, 1);
    bot_t *b = &g_bot;
    step(false);
    const uint16_t s0 = b->c.state.host.state;
    b->fake.dirt[HAL_DIRT_FRONT] = 0.9f;
    interval_end(b->set.ids[1], 0.07f);
    assert_true(b->last.iterated);
    const ctrl_iteration_t *it = &b->last.iteration;
    assert_false(it->actions);
    assert_int_equal(it->iteration, 0);
    assert_int_equal(it->state, s0);
    assert_int_equal(it->next_state, s0 | (1u << Q_STATE_DIRT_FRONT));
    assert_int_equal(it->heuristic, 1);
    assert_true(fabsf(it->r_u - 7.0f) < 1e-4f && it->r == it->r_u);
    assert_true(fabsf(it->r_u - 0.07f) > 1.0f); /* percent units, not m/s */
    assert_false(b->last.apply); /* the next choice is the host's */
    interval_end(b->set.ids[1], 0.0f);
    assert_int_equal(b->last.iteration.iteration, 1);
    assert_int_equal(b->last.iteration.state, s0 | (1u << Q_STATE_DIRT_FRONT));
    interval_end(BHV_ACTION, 0.0f); /* something else ran */
    assert_int_equal(b->last.iteration.heuristic, CTRL_HOST_RAN_NONE);
}

static void test_the_actions_form_drives_the_primitive_with_the_chosen_bin(void **state)
{
    (void)state;
    setup(ROBOT_CTRL_HOST_ACTIONS, 4);
    bot_t *b = &g_bot;
    assert_int_equal(b->running, BHV_ACTION);
    step(false);
    assert_true(b->last.act && b->last.apply && b->last.next == BHV_ACTION);
    assert_int_equal(b->action, 4);
    step(false);
    assert_false(b->last.act); /* named once */
    b->fake.host_choice = ACTION_COUNT - 1;
    step(false);
    assert_true(b->last.act);
    assert_int_equal(b->action, ACTION_COUNT - 1);
    b->fake.host_choice = ACTION_COUNT; /* out of range */
    step(false);
    assert_false(b->last.act);
    interval_end(BHV_ACTION, 0.02f);
    assert_true(b->last.iterated && b->last.iteration.actions);
    assert_int_equal(b->last.iteration.heuristic, ACTION_COUNT - 1);
    assert_true(fabsf(b->last.iteration.r_u - 2.0f) < 1e-4f);
    assert_int_equal(ctrl_counters_of(&b->c).decisions, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_it_needs_a_set_and_the_q_configuration_and_takes_no_table),
        cmocka_unit_test(test_it_starts_on_the_hosts_choice_or_the_first_of_the_set),
        cmocka_unit_test(test_it_switches_when_the_host_chooses_anew_but_not_while_locked),
        cmocka_unit_test(test_each_interval_is_reported_with_its_states_and_eq_5_3_reward),
        cmocka_unit_test(test_the_actions_form_drives_the_primitive_with_the_chosen_bin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
