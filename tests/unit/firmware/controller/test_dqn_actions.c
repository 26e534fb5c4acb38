/* Tests for firmware/controller/dqn_actions.c: the DQN controller over
 * actions through the seam on the fake HAL — it needs model storage and
 * refuses advising; it runs the action primitive and names its first
 * action at the first step; with ε = 0 it drives the action a known blob
 * (14 outputs, target CTRL_DQN_ACTIONS_TARGET) ranks first; each interval
 * the primitive ran is a transition (actions = 1, r = r_u, stretch 1); an
 * interval it did not run is none. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "behaviours/action.h"
#include "controller/controller.h"
#include "dqn_test_model.h"
#include "hal_fake.h"
#include "radio_port.h"

static uint32_t g_model[CTRL_DQN_STORAGE_WORDS];
static uint8_t g_blob[CTRL_DQN_BLOB_MAX];
static hal_fake_t g_fake;
static ctrl_t g_c;
static ctrl_q_config_t g_cfg;
static bhv_set_t g_set;
static sense_t g_sense;
static neighbours_t g_nb;
static ctrl_answer_t g_last;

static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    fail_msg("the controller over actions sends nothing");
    return HAL_ERR_INVALID;
}

static ctrl_env_t env_of(bool with_storage)
{
    sense_read(&g_fake.hal, &g_sense);
    ctrl_env_t env = { .hal = &g_fake.hal,
                       .radio = { .owner = &g_fake, .send = port_send, .receive = radio_port_receive_owner },
                       .heuristic = BHV_COUNT,
                       .set = &g_set,
                       .q = &g_cfg,
                       .sense = &g_sense,
                       .neighbours = &g_nb };
    if (with_storage) {
        env.storage.model = g_model;
        env.storage.model_words = CTRL_DQN_STORAGE_WORDS;
    }
    return env;
}

static void setup(float epsilon)
{
    hal_fake_init(&g_fake);
    g_fake.robot_id = 9u;
    g_cfg = ctrl_q_default_config();
    g_cfg.table.epsilon0 = epsilon;
    g_set = bhv_set_table_7_2();
    neighbours_init(&g_nb);
    const ctrl_env_t env = env_of(true);
    bhv_id_t first;
    assert_true(ctrl_init(&g_c, ROBOT_CTRL_DQN_ACTIONS, &env, &first));
    assert_int_equal(first, BHV_ACTION);
}

static void step(void)
{
    g_fake.now_ms += 50u;
    const ctrl_env_t env = env_of(true);
    ctrl_step(&g_c, &env, false, g_fake.now_ms, &g_last);
}

static void test_it_needs_model_storage_and_refuses_advising(void **state)
{
    (void)state;
    setup(0.5f);
    ctrl_env_t env = env_of(false);
    assert_false(ctrl_valid(ROBOT_CTRL_DQN_ACTIONS, &env));
    env = env_of(true);
    assert_true(ctrl_valid(ROBOT_CTRL_DQN_ACTIONS, &env));
    g_cfg.advising = true;
    assert_false(ctrl_valid(ROBOT_CTRL_DQN_ACTIONS, &env));
    assert_string_equal(ctrl_name(ROBOT_CTRL_DQN_ACTIONS), "dqn:actions");
}

static void test_it_drives_the_known_networks_first_action(void **state)
{
    (void)state;
    setup(0.0f);
    step();
    assert_true(g_last.act && g_last.apply);
    assert_int_equal(g_last.next, BHV_ACTION);
    const size_t len = dqn_test_blob((uint8_t)ACTION_COUNT, NN_BLOB_TARGET_ACTIONS, CTRL_DQN_ACTIONS_TARGET, 1u,
                                     false, g_blob, sizeof g_blob);
    assert_true(dqn_test_send(&g_fake, 9u, 1u, g_blob, len) > 0u);
    step();
    step();
    const nn_model_t *m = &g_c.state.dqn_actions.learner.model;
    for (unsigned st = 0; st < NN_BLOB_STATUS_COUNT; ++st) {
        if (m->rejected_by[st] != 0u) {
            print_message("rejected: %s\n", nn_blob_status_str((nn_blob_status_t)st));
        }
    }
    assert_int_equal(nn_model_sequence(m), 1);
    for (unsigned p = 0; p < 16u; ++p) {
        for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
            g_fake.dirt[i] = ((p >> i) & 1u) ? 0.9f : 0.0f;
        }
        g_fake.now_ms += 1000u;
        const ctrl_env_t env = env_of(true);
        const uint16_t s_next = ctrl_q_observe(&env);
        ctrl_interval_end(&g_c, &env, BHV_ACTION, 0.1f, false, g_fake.now_ms, &g_last);
        assert_true(g_last.act && g_last.transition && g_last.iterated);
        assert_true(g_last.iteration.actions);
        assert_int_equal(g_last.iteration.stretch, 1);
        assert_int_equal(g_last.model_sequence, 1);
        assert_int_equal(g_last.action, dqn_test_expected(s_next, (uint8_t)ACTION_COUNT));
    }
}

static void test_an_interval_the_primitive_did_not_run_is_no_transition(void **state)
{
    (void)state;
    setup(0.5f);
    step();
    g_fake.now_ms += 1000u;
    const ctrl_env_t env = env_of(true);
    ctrl_interval_end(&g_c, &env, BHV_EXPLORING, 0.1f, false, g_fake.now_ms, &g_last);
    assert_false(g_last.transition);
    assert_false(g_last.iterated);
    assert_true(g_last.act); /* the next action is still chosen */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_it_needs_model_storage_and_refuses_advising),
        cmocka_unit_test(test_it_drives_the_known_networks_first_action),
        cmocka_unit_test(test_an_interval_the_primitive_did_not_run_is_no_transition),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
