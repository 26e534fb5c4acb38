/* Tests for firmware/controller/q_actions.c: the Q controller over actions
 * (Alg. 10) through the seam on the fake HAL — it needs a table for 14
 * actions and refuses advising; it runs the action primitive and names its
 * first action at the first step; each iteration updates Q(s, a) of the
 * action that ran with Eq. 5.5 from r_u in percent units and names the next
 * action; over many iterations every action is tried while ε decays by
 * Table 5.2; an interval the primitive did not run teaches nothing; a
 * locked behaviour is kept; hyper-heuristic frames are refused. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "hal_fake.h"
#include "radio_port.h"
#include "controller/controller.h"
#include "swarmhh/proto/frame.h"

typedef struct bot {
    hal_fake_t fake;
    ctrl_t c;
    ctrl_q_config_t cfg;
    bhv_set_t set;
    sense_t sense;
    neighbours_t nb;
    ctrl_answer_t last;
    bhv_id_t running;
    uint8_t action;           /* as the robot keeps it */
} bot_t;

static float g_values[HH_QTABLE_VALUES(ACTION_COUNT)];
static uint16_t g_counts[HH_QTABLE_STATES];
static bot_t g_bot;

static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    (void)owner;
    (void)type;
    (void)msg;
    fail_msg("the controller over actions sends nothing");
    return HAL_ERR_INVALID;
}

static ctrl_env_t env_of(bot_t *b, bool with_storage)
{
    const ctrl_storage_t st = { .values = g_values,
                                .values_len = HH_QTABLE_VALUES(ACTION_COUNT),
                                .counts = g_counts,
                                .counts_len = HH_QTABLE_STATES };
    const ctrl_storage_t none = { .values = NULL, .values_len = 0u, .counts = NULL, .counts_len = 0u };
    const ctrl_env_t env = { .hal = &b->fake.hal,
                             .radio = { .owner = b, .send = port_send, .receive = radio_port_receive_owner },
                             .heuristic = BHV_COUNT,
                             .set = &b->set,
                             .mab = NULL,
                             .q = &b->cfg,
                             .sense = &b->sense,
                             .neighbours = &b->nb,
                             .organism = false,
                             .storage = with_storage ? st : none };
    return env;
}

/* What the robot does with an answer (robot.c's apply_answer). */
static void apply(bot_t *b)
{
    if (b->last.act) {
        b->action = b->last.action;
    }
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

static void setup(void)
{
    bot_t *b = &g_bot;
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->fake.robot_id = 7u;
    b->fake.random_seed = 2024u;
    b->cfg = ctrl_q_default_config();
    b->set = bhv_set_table_7_2(); /* not read */
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    assert_true(ctrl_init(&b->c, ROBOT_CTRL_Q_ACTIONS, &env, &b->running));
    b->action = ACTION_COUNT; /* nothing named yet */
}

static void step(bool locked)
{
    bot_t *b = &g_bot;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    ctrl_step(&b->c, &env, locked, b->fake.now_ms, &b->last);
    apply(b);
}

static void interval_end(bhv_id_t ran, float f_mps, bool locked)
{
    bot_t *b = &g_bot;
    b->fake.now_ms += 1000u;
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, true);
    ctrl_interval_end(&b->c, &env, ran, f_mps, locked, b->fake.now_ms, &b->last);
    apply(b);
}

static void test_it_needs_a_table_for_every_action_and_no_advising(void **state)
{
    (void)state;
    bot_t *b = &g_bot;
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->cfg = ctrl_q_default_config();
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    assert_false(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &(ctrl_env_t){ 0 }));
    ctrl_env_t env = env_of(b, false);
    assert_false(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &env));
    env = env_of(b, true);
    env.storage.values_len = HH_QTABLE_VALUES(ACTION_COUNT - 1u); /* one action short */
    assert_false(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &env));
    env = env_of(b, true);
    assert_true(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &env));
    b->cfg.advising = true; /* §5.3 is over heuristics */
    assert_false(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &env));
    b->cfg.advising = false;
    b->cfg.teaming = true; /* not read: no action is cooperative */
    assert_true(ctrl_valid(ROBOT_CTRL_Q_ACTIONS, &env));
    assert_string_equal(ctrl_name(ROBOT_CTRL_Q_ACTIONS), "q:actions");
}

static void test_it_runs_the_primitive_and_names_its_first_action_at_the_first_step(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    const ctrl_q_actions_t *q = &b->c.state.q_actions;
    assert_int_equal(b->running, BHV_ACTION);
    assert_int_equal(hh_qtable_count(&q->table), ACTION_COUNT);
    assert_true(q->running < ACTION_COUNT);
    step(false);
    assert_true(b->last.act);
    assert_int_equal(b->last.action, q->running);
    assert_int_equal(b->action, q->running);
    assert_true(b->last.apply && b->last.next == BHV_ACTION);
    assert_false(b->last.iterated);
    step(false); /* named once */
    assert_false(b->last.act);
    assert_false(b->last.apply);
    assert_int_equal(b->fake.sent_count, 0);
}

/* Alg. 10 line 11 from Q = 0: (1 − α)·0 + α (r_u + γ·0), r_u = f in
 * percent; then the next one learns from γ max Q(s', ·) of the first. */
static void test_each_iteration_is_eq_5_5_for_the_action_that_ran(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    const ctrl_q_actions_t *q = &b->c.state.q_actions;
    step(false);
    const uint16_t s0 = q->state;
    const uint8_t a0 = b->action;
    b->fake.dirt[HAL_DIRT_FRONT] = 0.9f; /* s1 = s0 with bit 0 */
    interval_end(BHV_ACTION, 0.07f, false);
    assert_true(b->last.iterated);
    const ctrl_iteration_t *it = &b->last.iteration;
    assert_true(it->actions);
    assert_int_equal(it->iteration, 0);
    assert_int_equal(it->state, s0);
    assert_int_equal(it->next_state, s0 | (1u << Q_STATE_DIRT_FRONT));
    assert_int_equal(it->heuristic, a0);
    assert_true(fabsf(it->r_u - 7.0f) < 1e-4f && it->r == it->r_u);
    assert_int_equal(it->team, 0);
    assert_false(it->asked);
    /* Eq. 5.5 from Q0 = 20 (controller/q.h), s1 unvisited: 0.99·20 + 0.01 (7 + 0.7·20). */
    assert_true(fabsf(hh_qtable_q(&q->table, s0, a0) - 20.01f) < 1e-4f);
    assert_int_equal(hh_qtable_visits(&q->table, s0), 1);
    assert_true(b->last.act && b->last.apply && b->last.next == BHV_ACTION);
    assert_int_equal(b->last.action, it->chosen);
    assert_int_equal(q->running, it->chosen);
    const uint16_t s1 = it->next_state;
    const uint8_t a1 = b->action;

    b->fake.dirt[HAL_DIRT_FRONT] = 0.0f; /* back to s0 */
    interval_end(BHV_ACTION, 0.03f, false);
    assert_int_equal(b->last.iteration.iteration, 1);
    assert_int_equal(b->last.iteration.state, s1);
    assert_int_equal(b->last.iteration.heuristic, a1);
    /* max Q(s0, ·) is Q(s0, a0) = 20.01, above the untouched 20 */
    const float expected = 0.99f * 20.0f + 0.01f * (3.0f + 0.7f * hh_qtable_max(&q->table, s0));
    assert_true(fabsf(hh_qtable_q(&q->table, s1, a1) - expected) < 1e-4f);
    assert_true(fabsf(expected - (19.8f + 0.01f * (3.0f + 0.7f * 20.01f))) < 1e-4f); /* γ's share, not α r alone */
    assert_int_equal(ctrl_counters_of(&b->c).decisions, 2);
}

/* With every Q tied at 0 the choices are uniform: over 1000 iterations
 * each of the 14 actions is chosen, and ε decays ×0.8 per 200 (Table 5.2). */
static void test_every_action_is_tried_while_epsilon_decays(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    step(false);
    unsigned chosen[ACTION_COUNT] = { 0 };
    for (unsigned k = 0; k < 1000u; ++k) {
        interval_end(BHV_ACTION, 0.0f, false);
        assert_true(b->last.iterated && b->last.act);
        assert_true(b->last.action < ACTION_COUNT);
        chosen[b->last.action]++;
    }
    for (unsigned a = 0; a < ACTION_COUNT; ++a) {
        assert_true(chosen[a] >= 30u); /* 71 expected; binomial, far below */
    }
    assert_true(fabsf(b->last.iteration.epsilon - 0.5f * powf(0.8f, 5.0f)) < 1e-6f);
    assert_int_equal(b->c.state.q_actions.iterations, 1000);
}

static void test_an_interval_the_primitive_did_not_run_teaches_nothing(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    const ctrl_q_actions_t *q = &b->c.state.q_actions;
    step(false);
    const uint16_t s0 = q->state;
    interval_end(BHV_EXPLORING, 0.2f, false); /* a console switched the robot */
    assert_false(b->last.iterated);
    assert_int_equal(hh_qtable_visits(&q->table, s0), 0);
    assert_int_equal(q->iterations, 0);
    assert_true(b->last.act && b->last.apply && b->last.next == BHV_ACTION); /* back to actions */
}

static void test_a_locked_behaviour_is_kept_and_the_action_waits(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    step(false);
    b->running = BHV_BRIDGING_H; /* as if a console had put it in a line over a gap */
    interval_end(BHV_BRIDGING_H, 0.1f, true);
    assert_false(b->last.apply);
    assert_true(b->last.act);
    assert_int_equal(b->running, BHV_BRIDGING_H);
}

static void test_frames_on_the_hyper_heuristic_channel_are_refused(void **state)
{
    (void)state;
    setup();
    bot_t *b = &g_bot;
    /* Two well-formed frames (malformed ones never pass the robot's port). */
    const swarmhh_radio_voting_t vote = { .sender_id = 9, .is_proposing = 1, .candidate_heuristic = 0,
                                          .verdict = SWARMHH_RADIO_VOTING_T_VERDICT_NONE, .weight = 1.0f };
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    for (uint16_t seq = 0u; seq < 2u; seq++) {
        const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_VOTING, 9u, seq);
        assert_int_equal(proto_frame_encode(&hdr, &vote, frame, sizeof frame, &len), PROTO_FRAME_OK);
        assert_true(hal_fake_push_rx(&b->fake, HAL_RADIO_HH, frame, len));
    }
    step(false);
    assert_int_equal(ctrl_counters_of(&b->c).rx_refused, 2);
    assert_int_equal(b->fake.rx_count[HAL_RADIO_HH], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_it_needs_a_table_for_every_action_and_no_advising),
        cmocka_unit_test(test_it_runs_the_primitive_and_names_its_first_action_at_the_first_step),
        cmocka_unit_test(test_each_iteration_is_eq_5_5_for_the_action_that_ran),
        cmocka_unit_test(test_every_action_is_tried_while_epsilon_decays),
        cmocka_unit_test(test_an_interval_the_primitive_did_not_run_teaches_nothing),
        cmocka_unit_test(test_a_locked_behaviour_is_kept_and_the_action_waits),
        cmocka_unit_test(test_frames_on_the_hyper_heuristic_channel_are_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
