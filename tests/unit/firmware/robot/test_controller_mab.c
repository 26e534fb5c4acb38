/* Tests for firmware/robot/controller_mab.c: the MAB controller on the fake
 * HAL — scores from the interval's reward, proposals and votes on the
 * hyper-heuristic channel, results applied (or held while locked), and the
 * decision telemetry. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "hal_fake.h"
#include "robot/controller_mab.h"
#include "robot/group_radio.h"
#include "swarmhh/proto/frame.h"
#include "swarmhh/proto/payload.h"

typedef struct fixture {
    hal_fake_t fake;
    ctrl_mab_t mab;
    ctrl_mab_config_t cfg;
    bhv_set_t set;
    uint16_t seq;
} fixture_t;

static bhv_id_t setup(fixture_t *f, hh_decide_t decide)
{
    memset(f, 0, sizeof *f);
    hal_fake_init(&f->fake);
    f->fake.robot_id = 3u;
    f->cfg = ctrl_mab_default_config();
    f->cfg.decision.decide = decide;
    f->set = bhv_set_repository_5();
    return ctrl_mab_init(&f->mab, &f->cfg, &f->fake.hal, &f->set);
}

static bool step(fixture_t *f, bool locked, bhv_id_t *next)
{
    return ctrl_mab_step(&f->mab, &f->cfg, &f->fake.hal, &f->set, locked, f->fake.now_ms, &f->seq, next);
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

static void test_init_starts_a_heuristic_of_the_set_with_equal_scores(void **state)
{
    (void)state;
    fixture_t f;
    const bhv_id_t first = setup(&f, HH_DECIDE_VOTE);
    assert_true(bhv_set_index_of(&f.set, first) >= 0);
    assert_int_equal(hh_bandit_count(&f.mab.bandit), f.set.count);
    for (uint8_t i = 0; i < f.set.count; ++i) {
        assert_float_equal(hh_bandit_score(&f.mab.bandit, i), f.cfg.bandit.initial_score, 0.0f);
    }
}

static void test_interval_end_scores_the_heuristic_that_ran_and_proposes(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    /* f = 0.2 m/s over V_max 0.5: 0.4. First use, so M = sqrt(2 ln 1 / 1) = 0
     * and no pair yet: h = α·0.4 = 0.396; ĥ = θ h + (1-θ)·1.0
     * = 0.29·0.396 + 0.71 = 0.82484. */
    ctrl_mab_interval_end(&f.mab, &f.cfg, &f.fake.hal, &f.set, BHV_CIRCLING, 0.2f, false, f.fake.now_ms);
    const int arm = bhv_set_index_of(&f.set, BHV_CIRCLING);
    assert_float_equal(hh_bandit_score(&f.mab.bandit, (uint8_t)arm), 0.82484f, 1e-5f);
    assert_int_equal(hh_bandit_uses(&f.mab.bandit, (uint8_t)arm), 1u);
    assert_float_equal(f.mab.weight, 0.4f, 1e-6f);

    bhv_id_t next;
    assert_false(step(&f, false, &next)); /* the proposal is out, no answer yet */
    proto_msg_t m;
    assert_int_equal(last_sent(&f, &m), PROTO_TYPE_VOTING);
    assert_int_equal(m.voting.is_proposing, 1);
    assert_int_equal(m.voting.verdict, SWARMHH_RADIO_VOTING_T_VERDICT_NONE);
    assert_true(bhv_set_index_of(&f.set, (bhv_id_t)m.voting.candidate_heuristic) >= 0);
    assert_float_equal(m.voting.weight, 0.4f, 1e-6f);
}

static void test_a_lone_robot_applies_its_own_candidate_and_reports_it(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    ctrl_mab_interval_end(&f.mab, &f.cfg, &f.fake.hal, &f.set, BHV_EXPLORING, 0.1f, false, f.fake.now_ms);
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
    /* Its FINAL went out, and the telemetry says it decided alone. */
    assert_int_equal(last_sent(&f, &m), PROTO_TYPE_VOTING);
    assert_int_equal(m.voting.verdict, SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT);
    assert_int_equal(m.voting.is_proposing, 1);
    bool reported = false;
    for (unsigned i = 0; i < f.fake.telemetry_count; ++i) {
        const hal_fake_telemetry_t *t = &f.fake.telemetry[i];
        if (t->type_id != PROTO_TYPE_GROUP_DECISION) {
            continue;
        }
        proto_msg_t d;
        assert_int_equal(proto_payload_decode(PROTO_TYPE_GROUP_DECISION, t->bytes, t->len, &d), PROTO_FRAME_OK);
        assert_int_equal(d.group_decision.heuristic, candidate);
        assert_int_equal(d.group_decision.role, SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_ALONE);
        assert_int_equal(d.group_decision.method, 0);
        assert_true(d.group_decision.consensus_ms >= 256);
        reported = true;
    }
    assert_true(reported);
    assert_int_equal(f.mab.decisions, 1u);
}

static void test_an_agreed_heuristic_waits_while_the_running_one_is_locked(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_MAXSUM);
    f.fake.now_ms = 40000u;
    ctrl_mab_interval_end(&f.mab, &f.cfg, &f.fake.hal, &f.set, BHV_EXPLORING, 0.1f, false, f.fake.now_ms);
    bhv_id_t next = BHV_COUNT;
    for (int t = 0; t < 20; ++t) {
        f.fake.now_ms += 50u;
        assert_false(step(&f, true, &next)); /* locked: held */
    }
    assert_int_equal(f.mab.decisions, 1u);
    assert_true(f.mab.pending);
    f.fake.now_ms += 50u;
    assert_true(step(&f, false, &next)); /* unlocked: applied at once */
    assert_true(bhv_set_index_of(&f.set, next) >= 0);
    assert_false(f.mab.pending);
}

static void test_a_locked_interval_end_scores_but_does_not_propose(void **state)
{
    (void)state;
    fixture_t f;
    (void)setup(&f, HH_DECIDE_VOTE);
    f.fake.now_ms = 40000u;
    ctrl_mab_interval_end(&f.mab, &f.cfg, &f.fake.hal, &f.set, BHV_BRIDGING_H, 0.0f, true, f.fake.now_ms);
    bhv_id_t next;
    assert_false(step(&f, true, &next));
    assert_int_equal(f.fake.sent_count, 0u);
    assert_int_equal(hh_bandit_uses(&f.mab.bandit, (uint8_t)bhv_set_index_of(&f.set, BHV_BRIDGING_H)), 1u);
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
    assert_int_equal(f.mab.rx_refused, 1u);
    assert_int_equal(f.fake.sent_count, 0u);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_starts_a_heuristic_of_the_set_with_equal_scores),
        cmocka_unit_test(test_interval_end_scores_the_heuristic_that_ran_and_proposes),
        cmocka_unit_test(test_a_lone_robot_applies_its_own_candidate_and_reports_it),
        cmocka_unit_test(test_an_agreed_heuristic_waits_while_the_running_one_is_locked),
        cmocka_unit_test(test_a_locked_interval_end_scores_but_does_not_propose),
        cmocka_unit_test(test_a_peers_proposal_gets_a_vote_and_its_final_is_applied),
        cmocka_unit_test(test_frames_for_another_set_are_counted_and_ignored),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
