/* Tests for firmware/controller/dqn.c: the DQN controller over heuristics
 * through the seam on the fake HAL — it needs the platform's model storage
 * and refuses advising; with ε = 0 it chooses what a known blob's network
 * ranks first in s'; every iteration learnt from is answered as a
 * transition (s, h, r_u, s', stretch 1, the model's sequence); a locked
 * heuristic is held with no transition and its stretch is reported once,
 * with the stretch's mean reward; a corrupted blob leaves the previous
 * model choosing. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "controller/controller.h"
#include "dqn_test_model.h"
#include "hal_fake.h"
#include "radio_port.h"

typedef struct bot {
    hal_fake_t fake;
    ctrl_t c;
    ctrl_q_config_t cfg;
    bhv_set_t set;
    sense_t sense;
    neighbours_t nb;
    ctrl_answer_t last;
    bhv_id_t running;
    char text[CTRL_DQN_TEXT_MAX];
} bot_t;

static uint32_t g_model[CTRL_DQN_STORAGE_WORDS];
static uint8_t g_blob[CTRL_DQN_BLOB_MAX];
static bot_t g_bot;

static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    return HAL_OK; /* alone: nothing to hear it */
}

static ctrl_env_t env_of(bot_t *b, bool with_storage)
{
    ctrl_env_t env = { .hal = &b->fake.hal,
                       .radio = { .owner = b, .send = port_send, .receive = radio_port_receive_owner },
                       .heuristic = BHV_COUNT,
                       .set = &b->set,
                       .q = &b->cfg,
                       .sense = &b->sense,
                       .neighbours = &b->nb,
                       .gap_age_ms = UINT32_MAX };
    if (with_storage) {
        env.storage.model = g_model;
        env.storage.model_words = CTRL_DQN_STORAGE_WORDS;
    }
    return env;
}

static void setup(float epsilon)
{
    bot_t *b = &g_bot;
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->fake.robot_id = 2u;
    b->fake.random_seed = 77u;
    b->cfg = ctrl_q_default_config();
    b->cfg.teaming = false;
    b->cfg.table.epsilon0 = epsilon;
    b->cfg.table.epsilon_min = 0.0f;
    b->set = bhv_set_table_7_2();
    assert_true(ctrl_q_set_text(&b->set, b->text, sizeof b->text));
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    assert_true(ctrl_init(&b->c, ROBOT_CTRL_DQN, &env, &b->running));
    assert_true(bhv_set_index_of(&b->set, b->running) >= 0);
}

static void step(void)
{
    bot_t *b = &g_bot;
    b->fake.now_ms += 50u;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    ctrl_step(&b->c, &env, false, b->fake.now_ms, &b->last);
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

static void interval_end(float f_mps, bool locked)
{
    bot_t *b = &g_bot;
    b->fake.now_ms += 1000u;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    ctrl_interval_end(&b->c, &env, b->running, f_mps, locked, b->fake.now_ms, &b->last);
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

static void send_model(uint32_t seq, bool corrupt)
{
    bot_t *b = &g_bot;
    const size_t len = dqn_test_blob(b->set.count, NN_BLOB_TARGET_HEURISTICS, b->text, seq, false, g_blob, sizeof g_blob);
    assert_true(len > 64u && len <= sizeof g_blob);
    if (corrupt) {
        g_blob[len / 2u] ^= 1u; /* a byte flipped in transit: the CRC no longer matches */
    }
    assert_true(dqn_test_send(&b->fake, 2u, seq, g_blob, len) > 0u);
    step(); /* offered */
    step(); /* committed */
}

static uint16_t observed(void)
{
    bot_t *b = &g_bot;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    return ctrl_q_observe(&env);
}

static void test_it_needs_model_storage_and_refuses_advising(void **state)
{
    (void)state;
    setup(0.5f);
    bot_t *b = &g_bot;
    ctrl_env_t env = env_of(b, false);
    assert_false(ctrl_valid(ROBOT_CTRL_DQN, &env));
    env = env_of(b, true);
    assert_true(ctrl_valid(ROBOT_CTRL_DQN, &env));
    env.storage.model_words--;
    assert_false(ctrl_valid(ROBOT_CTRL_DQN, &env));
    env = env_of(b, true);
    b->cfg.advising = true; /* §5.3 is over a Q table */
    assert_false(ctrl_valid(ROBOT_CTRL_DQN, &env));
    assert_string_equal(ctrl_name(ROBOT_CTRL_DQN), "dqn");
    assert_int_equal(ctrl_iteration_ms(ROBOT_CTRL_DQN), 1000);
}

/* Sensor pictures that give different Table 5.1 states. */
static void picture(unsigned p)
{
    bot_t *b = &g_bot;
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        b->fake.dirt[i] = ((p >> i) & 1u) ? 0.9f : 0.0f;
    }
    for (unsigned i = 0; i < HAL_IR_COUNT; ++i) {
        b->fake.ir[i] = ((p >> 4) & 1u) && i < 3u ? 0.9f : 0.0f;
    }
    b->fake.gap[HAL_GAP_FRONT] = ((p >> 5) & 1u) != 0u;
}

static void test_with_epsilon_0_it_chooses_the_known_networks_first_heuristic(void **state)
{
    (void)state;
    setup(0.0f);
    bot_t *b = &g_bot;
    send_model(1u, false);
    bool distinct[BHV_SET_MAX] = { false };
    unsigned kinds = 0u;
    for (unsigned p = 0; p < 64u; ++p) {
        picture(p);
        const uint16_t s_next = observed();
        interval_end(10.0f, false);
        assert_true(b->last.iterated && b->last.apply);
        const uint8_t want = dqn_test_expected(s_next, b->set.count);
        assert_int_equal(b->last.iteration.next_state, s_next);
        assert_int_equal(b->last.iteration.chosen, want);
        assert_int_equal(b->last.next, b->set.ids[want]);
        if (!distinct[want]) {
            distinct[want] = true;
            kinds++;
        }
    }
    assert_true(kinds >= 2u); /* the pictures reach states the network ranks differently */
    assert_int_equal(b->c.state.dqn.learner.counters.random_choices, 1); /* only the first, before the model */
}

static void test_each_iteration_learnt_is_answered_as_a_transition(void **state)
{
    (void)state;
    setup(0.5f);
    bot_t *b = &g_bot;
    const uint16_t s = b->c.state.dqn.q.state;
    const int h = bhv_set_index_of(&b->set, b->running);
    interval_end(0.2f, false);
    assert_true(b->last.iterated && b->last.transition);
    assert_int_equal(b->last.iteration.state, s);
    assert_int_equal(b->last.iteration.heuristic, h);
    assert_float_equal(b->last.iteration.r, 0.2f / b->cfg.reward_scale_mps, 1e-4f);
    assert_int_equal(b->last.iteration.stretch, 1);
    assert_int_equal(b->last.model_sequence, 0); /* no model yet */
    send_model(5u, false);
    interval_end(0.1f, false);
    assert_true(b->last.transition);
    assert_int_equal(b->last.model_sequence, 5);
}

static void test_a_held_stretch_is_one_transition_with_its_mean_reward(void **state)
{
    (void)state;
    setup(0.5f);
    bot_t *b = &g_bot;
    interval_end(0.1f, false);
    const bhv_id_t held = b->running;
    interval_end(0.1f, true);
    assert_true(b->last.iterated && !b->last.transition && b->last.iteration.locked);
    assert_int_equal(b->running, held);
    interval_end(0.3f, true);
    assert_false(b->last.transition);
    interval_end(0.2f, false); /* released: the stretch of three ends */
    assert_true(b->last.transition);
    assert_int_equal(b->last.iteration.stretch, 3);
    assert_float_equal(b->last.iteration.r, 0.2f / b->cfg.reward_scale_mps, 1e-3f);
    assert_int_equal(b->c.state.dqn.learner.iterations, 1u + 3u);
}

static void test_a_corrupted_blob_leaves_the_previous_model_choosing(void **state)
{
    (void)state;
    setup(0.0f);
    bot_t *b = &g_bot;
    send_model(1u, false);
    send_model(2u, true);
    const nn_model_t *m = &b->c.state.dqn.learner.model;
    assert_int_equal(m->rejected_by[NN_BLOB_ERR_CRC], 1);
    assert_int_equal(nn_model_sequence(m), 1);
    picture(0x13u);
    const uint16_t s_next = observed();
    interval_end(0.1f, false);
    assert_int_equal(b->last.iteration.chosen, dqn_test_expected(s_next, b->set.count));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_it_needs_model_storage_and_refuses_advising),
        cmocka_unit_test(test_with_epsilon_0_it_chooses_the_known_networks_first_heuristic),
        cmocka_unit_test(test_each_iteration_learnt_is_answered_as_a_transition),
        cmocka_unit_test(test_a_held_stretch_is_one_transition_with_its_mean_reward),
        cmocka_unit_test(test_a_corrupted_blob_leaves_the_previous_model_choosing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
