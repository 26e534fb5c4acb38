/* Tests for firmware/controller/mab.c: the MAB controller through the
 * controller seam on the fake HAL — scores from the interval's reward,
 * proposals and votes on the hyper-heuristic channel (sent through the
 * robot's radio port, numbered by it), results applied (or held while
 * locked), and the decision it reports. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "hal_fake.h"
#include "radio_port.h"
#include "controller/controller.h"
#include "controller/group_radio.h"
#include "perception/sense.h"
#include "swarmhh/proto/frame.h"

typedef struct fixture {
    hal_fake_t fake;
    ctrl_t c;
    ctrl_mab_config_t cfg;
    bhv_set_t set;
    uint16_t seq;                /* the "robot's" sequence numbers */
    ctrl_answer_t last;          /* the last answer */
} fixture_t;

/* The robot's side of the radio port: frame, number, queue on HH. */
static hal_status_t port_send(void *owner, proto_type_t type, const proto_msg_t *msg)
{
    fixture_t *f = owner;
    const proto_frame_header_t hdr = proto_frame_header_for(type, hal_robot_id(&f->fake.hal), f->seq++);
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_int_equal(proto_frame_encode(&hdr, msg, frame, sizeof frame, &len), PROTO_FRAME_OK);
    return hal_radio_send(&f->fake.hal, HAL_RADIO_HH, frame, len);
}

static ctrl_env_t env_of(fixture_t *f)
{
    const ctrl_env_t env = { .hal = &f->fake.hal,
                             .radio = { .owner = f, .send = port_send, .receive = radio_port_receive_owner },
                             .heuristic = BHV_COUNT, /* not the MAB's */
                             .set = &f->set,
                             .mab = &f->cfg };
    return env;
}

static bhv_id_t setup_readings(fixture_t *f, hh_decide_t decide, ctrl_mab_readings_t readings)
{
    memset(f, 0, sizeof *f);
    hal_fake_init(&f->fake);
    f->fake.robot_id = 3u;
    f->cfg = ctrl_mab_default_config();
    ctrl_mab_apply_readings(&f->cfg, readings);
    f->cfg.decision.decide = decide;
    f->set = bhv_set_repository_5();
    const ctrl_env_t env = env_of(f);
    bhv_id_t first = BHV_COUNT;
    assert_true(ctrl_init(&f->c, ROBOT_CTRL_MAB, &env, &first));
    return first;
}

static bhv_id_t setup(fixture_t *f, hh_decide_t decide)
{
    return setup_readings(f, decide, CTRL_MAB_READINGS_V3); /* the default */
}

static bool step(fixture_t *f, bool locked, bhv_id_t *next)
{
    const ctrl_env_t env = env_of(f);
    ctrl_step(&f->c, &env, locked, f->fake.now_ms, &f->last);
    if (f->last.apply) {
        *next = f->last.next;
    }
    return f->last.apply;
}

static void interval_end(fixture_t *f, bhv_id_t ran, float f_mps, bool locked)
{
    const ctrl_env_t env = env_of(f);
    ctrl_interval_end(&f->c, &env, ran, f_mps, locked, f->fake.now_ms, &f->last);
    assert_false(f->last.apply); /* the group answers later */
}

/* The last frame sent on the hyper-heuristic channel, decoded. */
static proto_type_t last_sent(const fixture_t *f, proto_msg_t *msg)
{
    assert_true(f->fake.sent_count > 0u);
    const hal_fake_frame_t *fr = &f->fake.sent[f->fake.sent_count - 1u];
    assert_int_equal(fr->channel, HAL_RADIO_HH);
    proto_frame_header_t hdr;
    assert_int_equal(proto_frame_decode(fr->bytes, fr->len, &hdr, msg), PROTO_FRAME_OK);
    assert_int_equal(hdr.sender_id, 3u);
    return (proto_type_t)hdr.type;
}

/* v3 readings (the default, §4.4.2): every ĥ_0 the same, 1.0. */
static void test_init_starts_a_heuristic_of_the_set_with_equal_scores(void **state)
{
    (void)state;
    fixture_t f;
    const ctrl_mab_config_t d = ctrl_mab_default_config();
    assert_int_equal(ctrl_mab_readings_of(&d), CTRL_MAB_READINGS_V3);
    const bhv_id_t first = setup(&f, HH_DECIDE_VOTE);
    assert_true(bhv_set_index_of(&f.set, first) >= 0);
    assert_int_equal(hh_bandit_count(&f.c.state.mab.bandit), f.set.count);
    for (uint8_t i = 0; i < f.set.count; ++i) {
        assert_float_equal(hh_bandit_score(&f.c.state.mab.bandit, i), 1.0f, 0.0f);
    }
}

/* v2 readings (§4.2.1): random ĥ_0 over f's whole range, U[0, 50) in
 * percent units, not all equal (v1 and v3 have every score 1.0). */
static void test_v2_init_starts_a_heuristic_of_the_set_with_random_scores(void **state)
{
    (void)state;
    fixture_t f;
    const bhv_id_t first = setup_readings(&f, HH_DECIDE_VOTE, CTRL_MAB_READINGS_V2);
    assert_true(bhv_set_index_of(&f.set, first) >= 0);
    assert_int_equal(hh_bandit_count(&f.c.state.mab.bandit), f.set.count);
    bool differ = false;
    for (uint8_t i = 0; i < f.set.count; ++i) {
        const float s = hh_bandit_score(&f.c.state.mab.bandit, i);
        assert_true(s >= 0.0f && s <= HAL_V_MAX_MPS / CTRL_MAB_PERCENT_SCALE_MPS);
        differ = differ || s != hh_bandit_score(&f.c.state.mab.bandit, 0u);
    }
    assert_true(differ);
}

static void test_interval_end_scores_the_heuristic_that_ran_and_proposes(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    /* v3: f = 0.2 m/s in percent units (/ 0.01 m/s): 20. No pair yet and M
     * is added at selection, not stored: h = α·20 = 19.8; Eq. 4.3,
     * ĥ = θ h + (1-θ) ĥ_0 = 0.29·19.8 + 0.71·1. */
    const int arm = bhv_set_index_of(&f.set, BHV_CIRCLING);
    interval_end(&f, BHV_CIRCLING, 0.2f, false);
    assert_float_equal(hh_bandit_score(&f.c.state.mab.bandit, (uint8_t)arm), 0.29f * 19.8f + 0.71f * 1.0f, 1e-4f);
    assert_int_equal(hh_bandit_uses(&f.c.state.mab.bandit, (uint8_t)arm), 1u);
    assert_float_equal(f.c.state.mab.weight, 20.0f, 1e-4f);

    bhv_id_t next;
    assert_false(step(&f, false, &next)); /* the proposal is out, no answer yet */
    proto_msg_t m;
    assert_int_equal(last_sent(&f, &m), PROTO_TYPE_VOTING);
    assert_int_equal(m.voting.is_proposing, 1);
    assert_int_equal(m.voting.verdict, SWARMHH_RADIO_VOTING_T_VERDICT_NONE);
    assert_true(bhv_set_index_of(&f.set, (bhv_id_t)m.voting.candidate_heuristic) >= 0);
    assert_float_equal(m.voting.weight, 20.0f, 1e-4f);
}

static void test_a_lone_robot_applies_its_own_candidate_and_reports_it(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    interval_end(&f, BHV_EXPLORING, 0.1f, false);
    bhv_id_t next = BHV_COUNT;
    assert_false(step(&f, false, &next));
    proto_msg_t m;
    (void)last_sent(&f, &m);
    const bhv_id_t candidate = (bhv_id_t)m.voting.candidate_heuristic;
    bool applied = false;
    for (int t = 0; t < 20 && !applied; ++t) { /* 1 s of 50 ms ticks */
        f.fake.now_ms += 50u;
        applied = step(&f, false, &next);
    }
    assert_true(applied);
    assert_int_equal(next, candidate);
    /* Its FINAL went out, and its answer reports that it decided alone (the
     * robot turns that into swarmhh_telemetry_group_decision_t). */
    assert_int_equal(last_sent(&f, &m), PROTO_TYPE_VOTING);
    assert_int_equal(m.voting.verdict, SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT);
    assert_int_equal(m.voting.is_proposing, 1);
    assert_true(f.last.decided);
    assert_int_equal(f.last.decision.heuristic, candidate);
    assert_int_equal(f.last.decision.role, HH_RESULT_ALONE);
    assert_int_equal(f.last.decision.method, HH_DECIDE_VOTE);
    assert_true(f.last.decision.consensus_ms >= 256u);
    assert_int_equal(f.fake.telemetry_count, 0u); /* the controller writes none itself */
    assert_int_equal(ctrl_counters_of(&f.c).decisions, 1u);
    assert_int_equal(f.c.state.mab.decisions, 1u);
}

static void test_an_agreed_heuristic_waits_while_the_running_one_is_locked(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_MAXSUM);
    f.fake.now_ms = 40000u;
    interval_end(&f, BHV_EXPLORING, 0.1f, false);
    bhv_id_t next = BHV_COUNT;
    for (int t = 0; t < 20; ++t) {
        f.fake.now_ms += 50u;
        assert_false(step(&f, true, &next)); /* locked: held */
    }
    assert_int_equal(f.c.state.mab.decisions, 1u);
    assert_true(f.c.state.mab.pending);
    f.fake.now_ms += 50u;
    assert_true(step(&f, false, &next)); /* unlocked: applied at once */
    assert_true(bhv_set_index_of(&f.set, next) >= 0);
    assert_false(f.c.state.mab.pending);
}

static void test_a_locked_interval_end_scores_but_does_not_propose(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    interval_end(&f, BHV_BRIDGING_H, 0.0f, true);
    bhv_id_t next;
    assert_false(step(&f, true, &next));
    assert_int_equal(f.fake.sent_count, 0u);
    assert_int_equal(hh_bandit_uses(&f.c.state.mab.bandit, (uint8_t)bhv_set_index_of(&f.set, BHV_BRIDGING_H)), 1u);
}

static void test_a_peers_proposal_gets_a_vote_and_its_final_is_applied(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    const hh_msg_t propose = { .kind = HH_MSG_PROPOSE, .heuristic = 1u, .weight = 9.0f };
    assert_true(group_radio_encode(&propose, &f.set, 8u, 1u, frame, sizeof frame, &len));
    assert_true(hal_fake_push_rx(&f.fake, HAL_RADIO_HH, frame, len));
    bhv_id_t next;
    assert_false(step(&f, false, &next));
    proto_msg_t m;
    assert_int_equal(last_sent(&f, &m), PROTO_TYPE_VOTING);
    assert_int_equal(m.voting.is_proposing, 0); /* a verdict on robot 8's candidate */
    assert_int_equal(m.voting.candidate_heuristic, f.set.ids[1]);
    assert_true(m.voting.verdict == SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT ||
                m.voting.verdict == SWARMHH_RADIO_VOTING_T_VERDICT_REJECT);

    const hh_msg_t final = { .kind = HH_MSG_FINAL, .heuristic = 1u, .weight = 9.0f };
    assert_true(group_radio_encode(&final, &f.set, 8u, 2u, frame, sizeof frame, &len));
    assert_true(hal_fake_push_rx(&f.fake, HAL_RADIO_HH, frame, len));
    f.fake.now_ms += 50u;
    assert_true(step(&f, false, &next));
    assert_int_equal(next, f.set.ids[1]);
}

static void test_frames_for_another_set_are_counted_and_ignored(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    const bhv_set_t other = { .count = 1u, .ids = { BHV_RASTER_V } }; /* not in the 5-set */
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    const hh_msg_t propose = { .kind = HH_MSG_PROPOSE, .heuristic = 0u, .weight = 1.0f };
    assert_true(group_radio_encode(&propose, &other, 8u, 1u, frame, sizeof frame, &len));
    assert_true(hal_fake_push_rx(&f.fake, HAL_RADIO_HH, frame, len));
    bhv_id_t next;
    assert_false(step(&f, false, &next));
    assert_int_equal(f.c.state.mab.rx_refused, 1u);
    assert_int_equal(f.fake.sent_count, 0u);
}

static void test_its_frames_take_the_robots_sequence_numbers(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.seq = 41u; /* the robot has sent 41 frames of its own */
    f.fake.now_ms = 40000u;
    interval_end(&f, BHV_EXPLORING, 0.1f, false);
    bhv_id_t next;
    assert_false(step(&f, false, &next));
    assert_int_equal(f.fake.sent_count, 1u);
    proto_frame_header_t hdr;
    proto_msg_t m;
    assert_int_equal(proto_frame_decode(f.fake.sent[0].bytes, f.fake.sent[0].len, &hdr, &m), PROTO_FRAME_OK);
    assert_int_equal(hdr.sequence, 41u);
    assert_int_equal(f.seq, 42u);
}

static void test_a_message_the_radio_refuses_is_counted(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.radio_tx_capacity = 0u; /* every send: HAL_ERR_FULL */
    f.fake.now_ms = 40000u;
    interval_end(&f, BHV_EXPLORING, 0.1f, false);
    bhv_id_t next;
    assert_false(step(&f, false, &next));
    assert_int_equal(f.fake.sent_count, 0u);
    assert_int_equal(ctrl_counters_of(&f.c).tx_failed, 1u);
}

/* Sharing (mab:...:share, §5.5.3): two robots on one cooperative
 * heuristic shake hands as Q's teams do (hh_team), share their f at the
 * interval's end and both learn from the average; a robot without
 * teammates learns from its own f at once. */
typedef struct sharer {
    fixture_t f;
    sense_t sense;
} sharer_t;

static ctrl_env_t share_env(sharer_t *r)
{
    ctrl_env_t env = env_of(&r->f);
    sense_read(&r->f.fake.hal, &r->sense);
    env.sense = &r->sense;
    return env;
}

static void share_setup(sharer_t *r, uint16_t id)
{
    memset(r, 0, sizeof *r);
    hal_fake_init(&r->f.fake);
    r->f.fake.robot_id = id;
    r->f.cfg = ctrl_mab_default_config();
    r->f.cfg.teaming = true;
    assert_true(bhv_set_parse("bridging_h", &r->f.set)); /* cooperative: teams form */
    const ctrl_env_t env = share_env(r);
    bhv_id_t first = BHV_COUNT;
    assert_true(ctrl_init(&r->f.c, ROBOT_CTRL_MAB, &env, &first));
    assert_int_equal(first, BHV_BRIDGING_H);
}

/* Every frame a sent so far into b's receive queue. */
static void deliver(sharer_t *a, sharer_t *b)
{
    for (unsigned k = 0; k < a->f.fake.sent_count; ++k) {
        assert_true(hal_fake_push_rx(&b->f.fake, a->f.fake.sent[k].channel, a->f.fake.sent[k].bytes,
                                     a->f.fake.sent[k].len));
    }
    a->f.fake.sent_count = 0u;
}

static void share_step(sharer_t *r, uint32_t now_ms)
{
    r->f.fake.now_ms = now_ms;
    const ctrl_env_t env = share_env(r);
    ctrl_step(&r->f.c, &env, false, now_ms, &r->f.last);
}

static void test_sharing_robots_learn_from_the_team_average(void **state)
{
    (void)state;
    static sharer_t a, b;
    share_setup(&a, 3u);
    share_setup(&b, 4u);
    deliver(&a, &b); /* a's CALL */
    deliver(&b, &a); /* b's CALL */
    share_step(&a, 50u);
    share_step(&b, 50u); /* each answers the other's CALL with a JOIN */
    deliver(&a, &b);
    deliver(&b, &a);
    share_step(&a, 100u);
    share_step(&b, 100u);
    assert_int_equal(hh_team_size(&a.f.c.state.mab.team), 1);
    assert_int_equal(hh_team_size(&b.f.c.state.mab.team), 1);

    /* f = 10 and 30 (percent units): both learn from 20. */
    a.f.fake.now_ms = b.f.fake.now_ms = 1000u;
    ctrl_env_t env = share_env(&a);
    ctrl_interval_end(&a.f.c, &env, BHV_BRIDGING_H, 0.1f, false, 1000u, &a.f.last);
    env = share_env(&b);
    ctrl_interval_end(&b.f.c, &env, BHV_BRIDGING_H, 0.3f, false, 1000u, &b.f.last);
    assert_false(a.f.last.updated); /* waiting for the teammate's share */
    assert_int_equal(hh_bandit_uses(&a.f.c.state.mab.bandit, 0u), 0u);
    deliver(&a, &b);
    deliver(&b, &a);
    share_step(&a, 1100u);
    assert_false(a.f.last.updated); /* the window is 150 ms */
    share_step(&a, 1150u);
    share_step(&b, 1150u);
    for (int i = 0; i < 2; ++i) {
        const sharer_t *r = i == 0 ? &a : &b;
        assert_true(r->f.last.updated);
        assert_int_equal(r->f.last.update.team, 1);
        assert_int_equal(r->f.last.update.interval, 0);
        assert_float_equal(r->f.last.update.r, 20.0f, 1e-4f);
        assert_float_equal(hh_bandit_score(&r->f.c.state.mab.bandit, 0u), 0.29f * 19.8f + 0.71f * 1.0f, 1e-4f);
        assert_int_equal(r->f.c.state.mab.team_updates, 1u);
    }
    assert_float_equal(a.f.last.update.f, 10.0f, 1e-4f);
    assert_float_equal(b.f.last.update.f, 30.0f, 1e-4f);
    assert_float_equal(a.f.c.state.mab.weight, 10.0f, 1e-4f); /* the decision's weight stays its own */

    /* b falls silent: a's next share finds no teammate's and a learns from its own f. */
    a.f.fake.sent_count = 0u;
    a.f.fake.now_ms = 2000u;
    env = share_env(&a);
    ctrl_interval_end(&a.f.c, &env, BHV_BRIDGING_H, 0.1f, false, 2000u, &a.f.last);
    share_step(&a, 2150u);
    assert_true(a.f.last.updated);
    assert_int_equal(a.f.last.update.team, 0);
    assert_float_equal(a.f.last.update.r, 10.0f, 1e-4f);
}

/* Without share, no update is reported and no team frame is sent. */
static void test_without_share_no_team_frames_and_no_update_reports(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 1000u;
    interval_end(&f, BHV_CIRCLING, 0.2f, false);
    assert_false(f.last.updated);
    for (unsigned k = 0; k < f.fake.sent_count; ++k) {
        proto_frame_header_t hdr;
        proto_msg_t msg;
        assert_int_equal(proto_frame_decode(f.fake.sent[k].bytes, f.fake.sent[k].len, &hdr, &msg), PROTO_FRAME_OK);
        assert_int_not_equal(hdr.type, PROTO_TYPE_TEAM);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_starts_a_heuristic_of_the_set_with_equal_scores),
        cmocka_unit_test(test_v2_init_starts_a_heuristic_of_the_set_with_random_scores),
        cmocka_unit_test(test_interval_end_scores_the_heuristic_that_ran_and_proposes),
        cmocka_unit_test(test_a_lone_robot_applies_its_own_candidate_and_reports_it),
        cmocka_unit_test(test_an_agreed_heuristic_waits_while_the_running_one_is_locked),
        cmocka_unit_test(test_a_locked_interval_end_scores_but_does_not_propose),
        cmocka_unit_test(test_a_peers_proposal_gets_a_vote_and_its_final_is_applied),
        cmocka_unit_test(test_frames_for_another_set_are_counted_and_ignored),
        cmocka_unit_test(test_its_frames_take_the_robots_sequence_numbers),
        cmocka_unit_test(test_a_message_the_radio_refuses_is_counted),
        cmocka_unit_test(test_sharing_robots_learn_from_the_team_average),
        cmocka_unit_test(test_without_share_no_team_frames_and_no_update_reports),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
