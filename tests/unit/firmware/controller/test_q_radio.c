/* Tests for firmware/controller/q_radio.c: team messages round-trip through
 * team_t frames with repository ids on the wire and set positions in the hh
 * layer; heuristics outside the set and unknown kinds are refused; advice
 * requests carry no row and answers carry Q(s, ·) in set order. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "controller/q_radio.h"

static void test_team_messages_round_trip_through_frames(void **state)
{
    (void)state;
    const bhv_set_t set = bhv_set_table_7_2();
    const hh_team_kind_t kinds[] = { HH_TEAM_CALL, HH_TEAM_JOIN, HH_TEAM_SHARE, HH_TEAM_LEAVE };
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; ++k) {
        const hh_team_msg_t m = { .kind = kinds[k],
                                  .from = 0x8001u,
                                  .to = kinds[k] == HH_TEAM_JOIN ? 12u : HH_TEAM_TO_ALL,
                                  .heuristic = (uint8_t)(set.count - 1u),
                                  .reward = kinds[k] == HH_TEAM_SHARE ? 12.5f : 0.0f };
        proto_msg_t msg;
        assert_true(q_radio_team_message(&m, &set, m.from, &msg));
        assert_int_equal(msg.team.heuristic, set.ids[set.count - 1u]); /* the repository id */
        const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_TEAM, m.from, 5u);
        uint8_t frame[PROTO_FRAME_MAX];
        size_t len = 0u;
        assert_int_equal(proto_frame_encode(&hdr, &msg, frame, sizeof frame, &len), PROTO_FRAME_OK);
        proto_frame_header_t got_hdr;
        proto_msg_t got;
        assert_int_equal(proto_frame_decode(frame, len, &got_hdr, &got), PROTO_FRAME_OK);
        assert_int_equal(got_hdr.channel, PROTO_CHANNEL_HH);
        hh_team_msg_t back;
        assert_true(q_radio_team_from(&got.team, &set, &back));
        assert_int_equal(back.kind, m.kind);
        assert_int_equal(back.from, m.from);
        assert_int_equal(back.to, m.to);
        assert_int_equal(back.heuristic, m.heuristic);
        assert_true(back.reward == m.reward);
    }
}

static void test_a_heuristic_outside_the_set_is_refused_both_ways(void **state)
{
    (void)state;
    const bhv_set_t five = bhv_set_repository_5();
    const hh_team_msg_t m = { .kind = HH_TEAM_CALL, .from = 1u, .to = HH_TEAM_TO_ALL, .heuristic = five.count };
    proto_msg_t msg;
    assert_false(q_radio_team_message(&m, &five, 1u, &msg));
    swarmhh_radio_team_t t = { .sender_id = 1, .kind = SWARMHH_RADIO_TEAM_T_KIND_CALL, .heuristic = BHV_BRIDGING_V,
                               .recipient = -1, .reward = 0.0f };
    hh_team_msg_t out = { .kind = HH_TEAM_LEAVE, .from = 77u };
    assert_int_equal(bhv_set_index_of(&five, BHV_BRIDGING_V), -1);
    assert_false(q_radio_team_from(&t, &five, &out));
    assert_int_equal(out.from, 77); /* untouched */
    t.heuristic = (int8_t)five.ids[0];
    t.kind = 9;
    assert_false(q_radio_team_from(&t, &five, &out));
}

static void test_advice_requests_are_empty_and_answers_carry_the_row(void **state)
{
    (void)state;
    proto_msg_t req;
    q_radio_advice_message(4u, 8191u, NULL, 0u, &req);
    assert_int_equal(req.q_score.count, 0);
    assert_int_equal(req.q_score.state, 8191);
    assert_int_equal(req.q_score.sender_id, 4);
    const float row[3] = { 1.5f, -2.0f, 7.25f };
    proto_msg_t ans;
    q_radio_advice_message(4u, 17u, row, 3u, &ans);
    assert_int_equal(ans.q_score.count, 3);
    assert_true(ans.q_score.q_scores[0] == 1.5f && ans.q_score.q_scores[1] == -2.0f &&
                ans.q_score.q_scores[2] == 7.25f);
    assert_true(ans.q_score.q_scores[3] == 0.0f);
    assert_int_equal(proto_payload_validate(PROTO_TYPE_Q_SCORE, &ans), PROTO_FRAME_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_team_messages_round_trip_through_frames),
        cmocka_unit_test(test_a_heuristic_outside_the_set_is_refused_both_ways),
        cmocka_unit_test(test_advice_requests_are_empty_and_answers_carry_the_row),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
