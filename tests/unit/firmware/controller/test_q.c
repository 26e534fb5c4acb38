/* Tests for firmware/controller/q.c: the Q controller through the seam on
 * the fake HAL — it refuses to run without table storage; an iteration
 * alone updates Q(s, h) with Eq. 5.6 from r_u in percent units and chooses
 * for s'; a locked or engaged heuristic is held and its stretch learnt as
 * one step, within the hold's cap; three robots on cooperative
 * heuristics shake hands over the radio and learn from the team average;
 * advising asks for a new state and chooses over an adviser's answer. */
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

#define ROBOTS 3u

typedef struct bot {
    hal_fake_t fake;
    ctrl_t c;
    ctrl_q_config_t cfg;
    bhv_set_t set;
    sense_t sense;
    neighbours_t nb;
    uint16_t seq;
    ctrl_answer_t last;
    bhv_id_t running;
    bool engaged;                 /* what env says of the running heuristic (bhv_engaged) */
    uint32_t gap_age_ms;          /* ... and of the gap sensors (0: a gap now) */
} bot_t;

/* Every robot's table: static, they are large. */
static float g_values[ROBOTS][HH_QTABLE_VALUES(8)];
static uint16_t g_counts[ROBOTS][HH_QTABLE_STATES];
static bot_t g_bots[ROBOTS];

static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    bot_t *b = owner;
    const proto_frame_header_t hdr = proto_frame_header_for(type, hal_robot_id(&b->fake.hal), b->seq++);
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode(&hdr, msg, frame, sizeof frame, &len), PROTO_FRAME_OK);
    return hal_radio_send(&b->fake.hal, HAL_RADIO_HH, frame, len);
}

static ctrl_env_t env_of(bot_t *b, unsigned i, bool with_storage)
{
    const ctrl_storage_t st = { .values = g_values[i],
                                .values_len = HH_QTABLE_VALUES(8),
                                .counts = g_counts[i],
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
                             .engaged = b->engaged,
                             .gap_age_ms = b->gap_age_ms,
                             .storage = with_storage ? st : none };
    return env;
}

/* Robot i (id i + 1) with the default config but `cfg_edit` applied. */
static void setup(unsigned i, void (*cfg_edit)(ctrl_q_config_t *))
{
    bot_t *b = &g_bots[i];
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->fake.robot_id = (uint16_t)(i + 1u);
    b->fake.random_seed = 1000u + (uint32_t)i;
    b->cfg = ctrl_q_default_config();
    if (cfg_edit != NULL) {
        cfg_edit(&b->cfg);
    }
    b->set = bhv_set_table_7_2();
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, i, true);
    assert_true(ctrl_init(&b->c, ROBOT_CTRL_Q, &env, &b->running));
    assert_true(bhv_set_index_of(&b->set, b->running) >= 0);
}

static void step(unsigned i)
{
    bot_t *b = &g_bots[i];
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, i, true);
    ctrl_step(&b->c, &env, false, b->fake.now_ms, &b->last);
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

static void interval_end(unsigned i, float f_mps, bool locked)
{
    bot_t *b = &g_bots[i];
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, i, true);
    ctrl_interval_end(&b->c, &env, b->running, f_mps, locked, b->fake.now_ms, &b->last);
    if (b->last.apply) {
        b->running = b->last.next;
    }
}

/* Move every frame sent so far to every other robot's receive queue. */
static void radio(unsigned n)
{
    for (unsigned i = 0; i < n; ++i) {
        hal_fake_t *from = &g_bots[i].fake;
        for (unsigned k = 0; k < from->sent_count; ++k) {
            for (unsigned j = 0; j < n; ++j) {
                if (j != i) {
                    assert_true(hal_fake_push_rx(&g_bots[j].fake, from->sent[k].channel, from->sent[k].bytes,
                                                 from->sent[k].len));
                }
            }
        }
        from->sent_count = 0u;
    }
}

static void no_teaming(ctrl_q_config_t *c) { c->teaming = false; }

static void test_without_storage_the_controller_is_not_valid(void **state)
{
    (void)state;
    bot_t *b = &g_bots[0];
    memset(b, 0, sizeof *b);
    hal_fake_init(&b->fake);
    b->cfg = ctrl_q_default_config();
    b->set = bhv_set_table_7_2();
    neighbours_init(&b->nb);
    sense_read(&b->fake.hal, &b->sense);
    const ctrl_env_t env = env_of(b, 0u, false);
    assert_false(ctrl_valid(ROBOT_CTRL_Q, &env));
    ctrl_env_t short_env = env_of(b, 0u, true);
    short_env.storage.values_len = HH_QTABLE_VALUES(7); /* one heuristic short */
    assert_false(ctrl_valid(ROBOT_CTRL_Q, &short_env));
    assert_true(ctrl_valid(ROBOT_CTRL_Q, &(ctrl_env_t){ .hal = env.hal, .radio = env.radio, .set = env.set,
                                                         .q = env.q, .sense = env.sense, .neighbours = env.neighbours,
                                                         .storage = env_of(b, 0u, true).storage }));
    assert_string_equal(ctrl_name(ROBOT_CTRL_Q), "q");
}

static void test_an_iteration_alone_is_eq_5_6_on_r_u_in_percent(void **state)
{
    (void)state;
    setup(0u, no_teaming);
    bot_t *b = &g_bots[0];
    const ctrl_q_t *q = &b->c.state.q;
    const uint16_t s0 = q->state;
    /* A dirty front camera: s' differs from s0 in bit 0. */
    b->fake.dirt[HAL_DIRT_FRONT] = 0.9f;
    b->fake.now_ms = 1000u;
    const bhv_id_t ran = b->running;
    const int h = bhv_set_index_of(&b->set, ran);
    interval_end(0u, 0.07f, false); /* f = 0.07 m/s → r_u = 7 */
    assert_true(b->last.apply);
    assert_true(b->last.iterated);
    const ctrl_iteration_t *it = &b->last.iteration;
    assert_int_equal(it->state, s0);
    assert_int_equal(it->next_state, s0 | (1u << Q_STATE_DIRT_FRONT));
    assert_int_equal(it->heuristic, h);
    assert_true(fabsf(it->r_u - 7.0f) < 1e-4f);
    assert_true(it->r == it->r_u);
    assert_int_equal(it->team, 0);
    /* Eq. 5.6 from the initial Q0 = 20 (q.h), s' unvisited (max Q = Q0):
     * (1 − α)·20 + α (7 + γ·20) = 19.8 + 0.21 = 20.01. */
    assert_true(CTRL_Q_INITIAL == 20.0f);
    assert_true(fabsf(hh_qtable_q(&q->table, s0, (uint8_t)h) - 20.01f) < 1e-4f);
    assert_int_equal(hh_qtable_visits(&q->table, s0), 1);
    assert_int_equal(q->state, it->next_state);
    assert_int_equal(b->running, b->set.ids[it->chosen]);
    assert_int_equal(ctrl_counters_of(&b->c).decisions, 1);
}

/* A held stretch (q.h): 20 locked iterations make no update; the one that
 * ends it updates Q(s, h), for the state the heuristic was chosen in, once
 * per iteration toward one target: the mean of the stretch's 21 rewards
 * and the state at its end. */
static void test_a_locked_heuristic_is_kept_and_its_stretch_learnt_as_one_step(void **state)
{
    (void)state;
    setup(0u, no_teaming);
    bot_t *b = &g_bots[0];
    const ctrl_q_t *q = &b->c.state.q;
    const uint16_t s0 = q->state;
    const bhv_id_t ran = b->running;
    const uint8_t h = (uint8_t)bhv_set_index_of(&b->set, ran);
    for (uint32_t k = 1u; k <= 20u; ++k) {
        b->fake.now_ms = 1000u * k;
        interval_end(0u, 0.01f * (float)k, true); /* r_u = k */
        assert_int_equal(b->running, ran);
        assert_true(b->last.iteration.locked);
        assert_true(fabsf(b->last.iteration.r - (float)k) < 1e-4f); /* this iteration's r, not yet learnt */
        assert_int_equal(b->last.iteration.stretch, 0);
        assert_true(hh_qtable_q(&q->table, s0, h) == CTRL_Q_INITIAL);
        assert_int_equal(hh_qtable_visits(&q->table, s0), 0);
        assert_int_equal(q->state, s0);
    }
    b->fake.dirt[HAL_DIRT_FRONT] = 0.9f; /* the stretch ends in another state */
    b->fake.now_ms = 21000u;
    interval_end(0u, 0.21f, false);
    const ctrl_iteration_t *it = &b->last.iteration;
    assert_false(it->locked);
    assert_int_equal(it->stretch, 21);
    assert_false(it->capped);
    assert_int_equal(it->state, s0);
    assert_int_equal(it->next_state, s0 | (1u << Q_STATE_DIRT_FRONT));
    assert_true(fabsf(it->r - 11.0f) < 1e-4f); /* (1 + ... + 21) / 21 */
    /* Eq. 5.6 21 times from Q0 = 20 to the target 11 + γ·max Q(s', ·) =
     * 11 + 0.7·20 = 25 (s' unvisited): 25 + (20 − 25)·(1 − α)^21. */
    const float want = 25.0f - 5.0f * powf(0.99f, 21.0f);
    assert_true(fabsf(hh_qtable_q(&q->table, s0, h) - want) < 1e-4f);
    assert_int_equal(hh_qtable_visits(&q->table, s0), 21);
    assert_int_equal(hh_qtable_iterations(&q->table), 21);
    const ctrl_q_counters_t c = ctrl_q_counts(q);
    assert_int_equal(c.iterations, 21);
    assert_int_equal(c.updates, 1);
    assert_int_equal(c.episodes, 1);
    assert_int_equal(c.locked_kept, 20);
    assert_int_equal(c.hold_capped, 0);
}

static void hold_5_s(ctrl_q_config_t *c)
{
    c->teaming = false;
    c->hold_max_ms = 5000u;
    c->table.epsilon0 = 0.0f; /* greedy: a well-paid heuristic is chosen again */
    c->table.epsilon_min = 0.0f;
}

static void hold_off(ctrl_q_config_t *c)
{
    c->teaming = false;
    c->hold_max_ms = 0u;
}

/* An engaged heuristic (a line assembling) is held from its first kept
 * choice for at most hold_max_ms; the cap ends the stretch and is counted,
 * and releases the robot: chosen again, the heuristic is not held again
 * until its engagement ends. */
static void test_an_engaged_heuristic_is_held_up_to_the_cap(void **state)
{
    (void)state;
    setup(0u, hold_5_s);
    bot_t *b = &g_bots[0];
    const ctrl_q_t *q = &b->c.state.q;
    const bhv_id_t ran = b->running;
    b->engaged = true;
    for (uint32_t k = 1u; k <= 5u; ++k) { /* kept at 1 s, ..., 5 s: 4 s since the first kept choice */
        b->fake.now_ms = 1000u * k;
        interval_end(0u, 0.5f, false); /* r = 50: its Q rises above every other's 20 */
        assert_int_equal(b->running, ran);
        assert_true(b->last.iteration.locked);
    }
    assert_int_equal(ctrl_q_counts(q).updates, 0);
    b->fake.now_ms = 6000u; /* 5 s since the first kept choice: the cap */
    interval_end(0u, 0.5f, false);
    assert_false(b->last.iteration.locked);
    assert_true(b->last.iteration.capped);
    assert_int_equal(b->last.iteration.stretch, 6);
    assert_int_equal(b->running, ran); /* chosen again (greedy) ... */
    b->fake.now_ms = 7000u;
    interval_end(0u, 0.5f, false);
    assert_false(b->last.iteration.locked); /* ... but not held again: still the same engagement */
    assert_int_equal(b->last.iteration.stretch, 1);
    b->engaged = false; /* the engagement ends: the next one may be held */
    b->fake.now_ms = 8000u;
    interval_end(0u, 0.5f, false);
    b->engaged = true;
    b->fake.now_ms = 9000u;
    interval_end(0u, 0.5f, false);
    assert_true(b->last.iteration.locked);
    const ctrl_q_counters_t c = ctrl_q_counts(q);
    assert_int_equal(c.updates, 3);
    assert_int_equal(c.episodes, 1);
    assert_int_equal(c.hold_capped, 1);
    assert_int_equal(c.locked_kept, 6);
}

/* A hold starts only within hold_gap_ms of sensing a gap; once started it
 * lasts as the gap falls behind. */
static void test_a_hold_starts_only_near_a_gap(void **state)
{
    (void)state;
    setup(0u, no_teaming);
    bot_t *b = &g_bots[0];
    const ctrl_q_t *q = &b->c.state.q;
    b->engaged = true;
    b->gap_age_ms = UINT32_MAX; /* never sensed one */
    b->fake.now_ms = 1000u;
    interval_end(0u, 0.05f, false);
    assert_false(b->last.iteration.locked);
    b->gap_age_ms = b->cfg.hold_gap_ms + 1u;
    b->fake.now_ms = 2000u;
    interval_end(0u, 0.05f, false);
    assert_false(b->last.iteration.locked);
    assert_int_equal(b->cfg.hold_gap_ms, 60000);
    b->gap_age_ms = b->cfg.hold_gap_ms;
    b->fake.now_ms = 3000u;
    interval_end(0u, 0.05f, false);
    assert_true(b->last.iteration.locked);
    b->gap_age_ms = UINT32_MAX / 2u; /* the gap far behind: the hold goes on */
    b->fake.now_ms = 4000u;
    interval_end(0u, 0.05f, false);
    assert_true(b->last.iteration.locked);
    assert_int_equal(ctrl_q_counts(q).locked_kept, 2);
}

/* hold=0: engaged is not held; every iteration is an update. */
static void test_hold_0_holds_only_the_lock(void **state)
{
    (void)state;
    setup(0u, hold_off);
    bot_t *b = &g_bots[0];
    b->engaged = true;
    for (uint32_t k = 1u; k <= 10u; ++k) {
        b->fake.now_ms = 1000u * k;
        interval_end(0u, 0.05f, false);
        assert_false(b->last.iteration.locked);
        assert_int_equal(b->last.iteration.stretch, 1);
    }
    const ctrl_q_counters_t c = ctrl_q_counts(&b->c.state.q);
    assert_int_equal(c.updates, 10);
    assert_int_equal(c.locked_kept, 0);
    assert_int_equal(c.episodes, 0);
}

/* Three robots on the same cooperative heuristic (bridging_h), ε = 0 and
 * an optimistic Q for it so that each keeps choosing it. */
static void cooperative(ctrl_q_config_t *c)
{
    c->table.epsilon0 = 0.0f;
    c->table.epsilon_min = 0.0f;
}

static void force_bridging(unsigned i)
{
    bot_t *b = &g_bots[i];
    ctrl_q_t *q = &b->c.state.q;
    const int h = bhv_set_index_of(&b->set, BHV_BRIDGING_H);
    assert_true(h >= 0);
    for (uint16_t s = 0; s < HH_QTABLE_STATES; ++s) {
        (void)hh_qtable_set(&q->table, s, (uint8_t)h, 100.0f);
    }
    /* Run it now, as an iteration's choice would, and follow with the
     * team; a first choice of bridging already called (its CALL waits in
     * the fake's sent frames with any other). */
    q->running = (uint8_t)h;
    b->running = BHV_BRIDGING_H;
    hh_team_set(&q->team, (uint8_t)h, true, 0u);
}

static void test_three_cooperative_robots_team_up_and_learn_from_the_average(void **state)
{
    (void)state;
    for (unsigned i = 0; i < ROBOTS; ++i) {
        setup(i, cooperative);
        force_bridging(i);
    }
    /* Handshake: CALLs, then JOINs. */
    for (uint32_t t = 50u; t <= 950u; t += 50u) {
        for (unsigned i = 0; i < ROBOTS; ++i) {
            g_bots[i].fake.now_ms = t;
            step(i);
        }
        radio(ROBOTS);
    }
    for (unsigned i = 0; i < ROBOTS; ++i) {
        assert_int_equal(hh_team_size(&g_bots[i].c.state.q.team), 2);
    }
    /* An iteration: robot i earns f = 0.01·(i+1)·10 m/s → r_u = 10, 20, 30. */
    const int h = bhv_set_index_of(&g_bots[0].set, BHV_BRIDGING_H);
    float q_before[ROBOTS];
    uint16_t s[ROBOTS];
    for (unsigned i = 0; i < ROBOTS; ++i) {
        s[i] = g_bots[i].c.state.q.state;
        q_before[i] = hh_qtable_q(&g_bots[i].c.state.q.table, s[i], (uint8_t)h);
        g_bots[i].fake.now_ms = 1000u;
        interval_end(i, 0.1f * (float)(i + 1u), false);
        assert_false(g_bots[i].last.apply); /* waits for the team's shares */
    }
    radio(ROBOTS);
    for (uint32_t t = 1050u; t <= 1150u; t += 50u) {
        for (unsigned i = 0; i < ROBOTS; ++i) {
            g_bots[i].fake.now_ms = t;
            step(i);
        }
        radio(ROBOTS);
    }
    for (unsigned i = 0; i < ROBOTS; ++i) {
        const ctrl_iteration_t *it = &g_bots[i].last.iteration;
        assert_true(g_bots[i].last.iterated);
        assert_int_equal(it->team, 2);
        assert_true(fabsf(it->r - 20.0f) < 1e-4f); /* (10 + 20 + 30) / 3 */
        assert_true(fabsf(it->r_u - 10.0f * (float)(i + 1u)) < 1e-4f);
        /* Eq. 5.6 with r_a: (1 − α) Q + α (20 + γ max Q(s')) and max Q(s') = 100. */
        const hh_qtable_config_t c = g_bots[i].cfg.table;
        const float want = (1.0f - c.alpha) * q_before[i] + c.alpha * (20.0f + c.gamma * 100.0f);
        assert_true(fabsf(hh_qtable_q(&g_bots[i].c.state.q.table, s[i], (uint8_t)h) - want) < 1e-3f);
        assert_int_equal(g_bots[i].c.state.q.counters.team_updates, 1);
    }
}

static void advising(ctrl_q_config_t *c)
{
    c->advising = true;
    c->teaming = false;
    c->table.epsilon0 = 0.0f;
    c->table.epsilon_min = 0.0f;
}

static void test_a_new_state_asks_and_the_advisers_answer_is_followed(void **state)
{
    (void)state;
    setup(0u, advising); /* the advisee */
    setup(1u, advising); /* the adviser */
    bot_t *a = &g_bots[0], *v = &g_bots[1];
    /* Both see one neighbour (bits 11-12 = 1), so asking is worthwhile. */
    const neighbour_t other = { .id = 9u, .heuristic = 0, .state = 0, .x_m = 1.0f, .y_m = 0.0f, .heading_rad = 0.0f,
                                .heard_ms = 0u };
    neighbours_heard(&a->nb, &other, 0u);
    neighbours_heard(&v->nb, &other, 0u);
    a->fake.dirt[HAL_DIRT_LEFT] = 0.9f;
    sense_read(&a->fake.hal, &a->sense);
    const uint16_t s_new = q_state_encode(&a->cfg.state, &a->sense, &a->nb, false);
    /* The adviser knows s_new well: circling is best there by far. */
    const int best = bhv_set_index_of(&v->set, BHV_CIRCLING);
    assert_true(hh_qtable_set(&v->c.state.q.table, s_new, (uint8_t)best, 30.0f));
    a->fake.sent_count = 0u;
    v->fake.sent_count = 0u;
    a->fake.now_ms = 1000u;
    interval_end(0u, 0.05f, false);
    assert_false(a->last.apply); /* waiting for answers */
    assert_true(a->c.state.q.request.open);
    radio(2u); /* the request reaches the adviser */
    v->fake.now_ms = 1050u;
    step(1u);
    assert_int_equal(v->c.state.q.counters.answered, 1);
    radio(2u); /* the answer reaches the advisee */
    for (uint32_t t = 1050u; t <= 1150u; t += 50u) {
        a->fake.now_ms = t;
        step(0u);
    }
    assert_true(a->last.apply);
    assert_true(a->last.iteration.asked);
    assert_int_equal(a->last.iteration.answers, 1);
    assert_true(a->last.iteration.advised);
    assert_int_equal(a->running, BHV_CIRCLING);
    assert_int_equal(a->c.state.q.counters.advised, 1);
    /* The adviser's next iteration reports the answer it gave (alone now,
     * so it asks nobody and finishes at once). */
    neighbours_init(&v->nb);
    v->fake.now_ms = 2000u;
    interval_end(1u, 0.05f, false);
    assert_true(v->last.iterated);
    assert_int_equal(v->last.iteration.given, 1);
    v->fake.now_ms = 3000u;
    interval_end(1u, 0.05f, false);
    assert_int_equal(v->last.iteration.given, 0);
}

static void test_a_lost_request_times_out_to_the_robots_own_choice(void **state)
{
    (void)state;
    setup(0u, advising);
    bot_t *a = &g_bots[0];
    const neighbour_t other = { .id = 9u, .heuristic = 0, .state = 0, .x_m = 1.0f, .y_m = 0.0f, .heading_rad = 0.0f,
                                .heard_ms = 0u };
    neighbours_heard(&a->nb, &other, 0u);
    a->fake.now_ms = 1000u;
    interval_end(0u, 0.05f, false);
    assert_false(a->last.apply);
    a->fake.now_ms = 1100u;
    step(0u);
    assert_false(a->last.apply); /* 100 of the 150 ms */
    a->fake.now_ms = 1150u;
    step(0u);
    assert_true(a->last.apply);
    assert_true(a->last.iteration.asked);
    assert_int_equal(a->last.iteration.answers, 0);
    assert_false(a->last.iteration.advised);
}

/* Advice is asked for a choice only: never while the hold keeps the
 * heuristic, but while engaged away from a gap (nothing held) it is. */
static void test_advice_is_not_asked_while_held_and_is_when_engaged_but_not_held(void **state)
{
    (void)state;
    setup(0u, advising);
    bot_t *a = &g_bots[0];
    const neighbour_t other = { .id = 9u, .heuristic = 0, .state = 0, .x_m = 1.0f, .y_m = 0.0f, .heading_rad = 0.0f,
                                .heard_ms = 0u };
    neighbours_heard(&a->nb, &other, 0u);
    a->engaged = true;
    a->gap_age_ms = 0u; /* a gap now: held */
    a->fake.now_ms = 1000u;
    interval_end(0u, 0.05f, false);
    assert_true(a->last.apply); /* finished at once: no request */
    assert_true(a->last.iteration.locked);
    assert_false(a->last.iteration.asked);
    assert_int_equal(a->c.state.q.counters.asked, 0);
    a->fake.now_ms = 2000u;
    interval_end(0u, 0.05f, true); /* locked: held too */
    assert_false(a->last.iteration.asked);
    assert_int_equal(a->c.state.q.counters.asked, 0);

    setup(0u, advising); /* engaged, but no gap sensed within hold_gap_ms: not held */
    neighbours_heard(&a->nb, &other, 0u);
    a->engaged = true;
    a->gap_age_ms = UINT32_MAX;
    a->fake.now_ms = 1000u;
    interval_end(0u, 0.05f, false);
    assert_false(a->last.apply); /* a new state: the request waits for answers */
    assert_true(a->c.state.q.request.open);
    assert_int_equal(a->c.state.q.counters.asked, 1);
    a->fake.now_ms = 1150u;
    step(0u);
    assert_true(a->last.apply);
    assert_true(a->last.iteration.asked);
    assert_false(a->last.iteration.locked);
}

/* A teamed robot whose hold ends at the cap asks for advice for that
 * choice: the cap is read at the time the choice is made, after the share
 * window, not at the interval's end. */
static void advising_team_hold_3_s(ctrl_q_config_t *c)
{
    c->advising = true;
    c->teaming = true;
    c->hold_max_ms = 3000u;
    c->table.epsilon0 = 0.0f;
    c->table.epsilon_min = 0.0f;
}

static void test_a_teamed_robot_released_by_the_cap_asks_for_advice(void **state)
{
    (void)state;
    const neighbour_t other = { .id = 9u, .heuristic = 0, .state = 0, .x_m = 1.0f, .y_m = 0.0f, .heading_rad = 0.0f,
                                .heard_ms = 0u };
    for (unsigned i = 0; i < 2u; ++i) {
        setup(i, advising_team_hold_3_s);
        force_bridging(i);
        g_bots[i].engaged = true; /* a line assembling, a gap in sight */
        neighbours_heard(&g_bots[i].nb, &other, 0u);
    }
    for (uint32_t t = 50u; t <= 950u; t += 50u) { /* the handshake */
        for (unsigned i = 0; i < 2u; ++i) {
            g_bots[i].fake.now_ms = t;
            step(i);
        }
        radio(2u);
    }
    assert_int_equal(hh_team_size(&g_bots[0].c.state.q.team), 1);
    bool capped_seen = false;
    for (uint32_t k = 1u; k <= 6u && !capped_seen; ++k) {
        for (unsigned i = 0; i < 2u; ++i) {
            g_bots[i].fake.now_ms = 1000u * k;
            interval_end(i, 0.1f, false);
        }
        radio(2u);
        for (uint32_t t = 1000u * k + 50u; t <= 1000u * k + 150u; t += 50u) {
            for (unsigned i = 0; i < 2u; ++i) {
                g_bots[i].fake.now_ms = t;
                step(i);
            }
            radio(2u);
        }
        const ctrl_iteration_t *it = &g_bots[0].last.iteration;
        assert_true(g_bots[0].last.iterated);
        if (it->locked) {
            assert_false(it->asked); /* held: no advice */
        }
        if (it->capped) {
            capped_seen = true;
            assert_true(it->asked); /* released: the choice is advised */
        }
    }
    assert_true(capped_seen);
    assert_int_equal(g_bots[0].c.state.q.counters.hold_capped, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_without_storage_the_controller_is_not_valid),
        cmocka_unit_test(test_an_iteration_alone_is_eq_5_6_on_r_u_in_percent),
        cmocka_unit_test(test_a_locked_heuristic_is_kept_and_its_stretch_learnt_as_one_step),
        cmocka_unit_test(test_an_engaged_heuristic_is_held_up_to_the_cap),
        cmocka_unit_test(test_a_hold_starts_only_near_a_gap),
        cmocka_unit_test(test_hold_0_holds_only_the_lock),
        cmocka_unit_test(test_three_cooperative_robots_team_up_and_learn_from_the_average),
        cmocka_unit_test(test_a_new_state_asks_and_the_advisers_answer_is_followed),
        cmocka_unit_test(test_a_lost_request_times_out_to_the_robots_own_choice),
        cmocka_unit_test(test_advice_is_not_asked_while_held_and_is_when_engaged_but_not_held),
        cmocka_unit_test(test_a_teamed_robot_released_by_the_cap_asks_for_advice),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
