/* Tests for firmware/controller/group_radio.c: hh_msg_t through real radio frames
 * and back, repository indices on the air, and every refusal. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <cmocka.h>

#include <string.h>

#include "controller/group_radio.h"
#include "swarmhh/proto/frame.h"

/* A set whose positions differ from the repository's indices. */
static bhv_set_t three(void)
{
    bhv_set_t s = { .count = 3u, .ids = { BHV_NEIGHBOURHOOD, BHV_EXPLORING, BHV_CIRCLING } };
    return s;
}

static void round_trip(const hh_msg_t *in, hh_msg_t *out)
{
    const bhv_set_t set = three();
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_true(group_radio_encode(in, &set, 7u, 99u, frame, sizeof frame, &len));
    assert_true(group_radio_decode(frame, len, &set, out));
    assert_int_equal(out->sender, 7u);
    assert_int_equal(out->to, HH_BROADCAST);
    assert_int_equal(out->kind, in->kind);
}

static void test_voting_kinds_survive_the_radio(void **state)
{
    (void)state;
    const hh_msg_kind_t kinds[] = { HH_MSG_PROPOSE, HH_MSG_VOTE, HH_MSG_FINAL };
    for (unsigned k = 0; k < 3u; ++k) {
        for (int accept = 0; accept < 2; ++accept) {
            hh_msg_t in = { .kind = kinds[k], .sender = 7u, .to = HH_BROADCAST, .heuristic = 2u,
                            .accept = accept != 0, .weight = 3.25f };
            hh_msg_t out;
            round_trip(&in, &out);
            assert_int_equal(out.heuristic, 2u);
            assert_float_equal(out.weight, 3.25f, 0.0f);
            if (kinds[k] == HH_MSG_VOTE) {
                assert_int_equal(out.accept, accept != 0);
            }
        }
    }
}

static void test_the_air_carries_the_repository_index_not_the_position(void **state)
{
    (void)state;
    const bhv_set_t set = three();
    const hh_msg_t in = { .kind = HH_MSG_PROPOSE, .heuristic = 0u, .weight = 1.0f };
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    assert_true(group_radio_encode(&in, &set, 3u, 1u, frame, sizeof frame, &len));
    proto_frame_header_t hdr;
    proto_msg_t msg;
    assert_int_equal(proto_frame_decode(frame, len, &hdr, &msg), PROTO_FRAME_OK);
    assert_int_equal(hdr.type, PROTO_TYPE_VOTING);
    assert_int_equal(hdr.channel, PROTO_CHANNEL_HH);
    assert_int_equal(msg.voting.candidate_heuristic, BHV_NEIGHBOURHOOD); /* H7, position 0 */
    assert_int_equal(msg.voting.is_proposing, 1);
    assert_int_equal(msg.voting.verdict, SWARMHH_RADIO_VOTING_T_VERDICT_NONE);
    /* A robot with the set in another order reads the same heuristic. */
    const bhv_set_t other = { .count = 3u, .ids = { BHV_CIRCLING, BHV_EXPLORING, BHV_NEIGHBOURHOOD } };
    hh_msg_t out;
    assert_true(group_radio_decode(frame, len, &other, &out));
    assert_int_equal(out.heuristic, 2u);
}

static void test_score_rows_survive_the_radio(void **state)
{
    (void)state;
    for (int req = 0; req < 2; ++req) {
        hh_msg_t in = { .kind = req ? HH_MSG_SCORE_REQUEST : HH_MSG_SCORE_REPLY, .count = 3u,
                        .scores = { 0.5f, -1.25f, 2.0f } };
        hh_msg_t out;
        round_trip(&in, &out);
        assert_int_equal(out.count, 3u);
        for (unsigned i = 0; i < 3u; ++i) {
            assert_float_equal(out.scores[i], in.scores[i], 0.0f);
        }
    }
}

static void test_foreign_candidates_rows_and_damaged_frames_are_refused(void **state)
{
    (void)state;
    const bhv_set_t set = three();
    uint8_t frame[PROTO_FRAME_MAX];
    size_t len = 0u;
    hh_msg_t out, untouched;
    memset(&untouched, 0xA5, sizeof untouched);

    /* Encoding an arm outside the set. */
    const hh_msg_t bad = { .kind = HH_MSG_PROPOSE, .heuristic = 3u };
    assert_false(group_radio_encode(&bad, &set, 1u, 1u, frame, sizeof frame, &len));

    /* A candidate this robot's set does not hold (H3 flocking). */
    const bhv_set_t flock = { .count = 1u, .ids = { BHV_FLOCKING } };
    const hh_msg_t p = { .kind = HH_MSG_PROPOSE, .heuristic = 0u };
    assert_true(group_radio_encode(&p, &flock, 1u, 1u, frame, sizeof frame, &len));
    out = untouched;
    assert_false(group_radio_decode(frame, len, &set, &out));
    assert_memory_equal(&out, &untouched, sizeof out);

    /* A score row of another length (a peer with another set). */
    const hh_msg_t row = { .kind = HH_MSG_SCORE_REPLY, .count = 2u };
    assert_true(group_radio_encode(&row, &set, 1u, 1u, frame, sizeof frame, &len));
    assert_false(group_radio_decode(frame, len, &set, &out));

    /* A damaged frame. */
    const hh_msg_t v = { .kind = HH_MSG_VOTE, .heuristic = 1u, .accept = true };
    assert_true(group_radio_encode(&v, &set, 1u, 1u, frame, sizeof frame, &len));
    frame[len / 2u] ^= 0x10u;
    assert_false(group_radio_decode(frame, len, &set, &out));

    /* A well-formed frame of another type (a beacon). */
    const swarmhh_radio_beacon_t b = { .sender_id = 1, .heuristic = 2 };
    const proto_frame_header_t hdr = proto_frame_header_for(PROTO_TYPE_BEACON, 1u, 1u);
    assert_int_equal(proto_frame_encode(&hdr, &b, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_false(group_radio_decode(frame, len, &set, &out));

    /* A reply without a verdict, and a proposer's rejection. */
    proto_msg_t m;
    memset(&m, 0, sizeof m);
    m.voting.candidate_heuristic = (int8_t)BHV_EXPLORING;
    m.voting.is_proposing = 0;
    m.voting.verdict = SWARMHH_RADIO_VOTING_T_VERDICT_NONE;
    const proto_frame_header_t vh = proto_frame_header_for(PROTO_TYPE_VOTING, 1u, 2u);
    assert_int_equal(proto_frame_encode(&vh, &m, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_false(group_radio_decode(frame, len, &set, &out));
    m.voting.is_proposing = 1;
    m.voting.verdict = SWARMHH_RADIO_VOTING_T_VERDICT_REJECT;
    assert_int_equal(proto_frame_encode(&vh, &m, frame, sizeof frame, &len), PROTO_FRAME_OK);
    assert_false(group_radio_decode(frame, len, &set, &out));
    assert_memory_equal(&out, &untouched, sizeof out);
}

/* The message the MAB hands the robot's radio port is the frame's payload:
 * framed with the same sender and sequence it is group_radio_encode's frame,
 * byte for byte. */
static void test_the_message_for_the_robot_to_frame_is_the_frames_payload(void **state)
{
    (void)state;
    const bhv_set_t set = three();
    const hh_msg_t in[] = {
        { .kind = HH_MSG_PROPOSE, .heuristic = 2u, .weight = 3.5f },
        { .kind = HH_MSG_SCORE_REPLY, .count = 3u, .scores = { 0.5f, 0.25f, 1.0f } },
    };
    const proto_type_t want[] = { PROTO_TYPE_VOTING, PROTO_TYPE_HEURISTIC_SCORE };
    for (unsigned i = 0; i < 2u; ++i) {
        proto_type_t type;
        proto_msg_t msg;
        assert_true(group_radio_message(&in[i], &set, 7u, &type, &msg));
        assert_int_equal(type, want[i]);
        const proto_frame_header_t hdr = proto_frame_header_for(type, 7u, 42u);
        uint8_t framed[PROTO_FRAME_MAX];
        size_t framed_len = 0u;
        assert_int_equal(proto_frame_encode(&hdr, &msg, framed, sizeof framed, &framed_len), PROTO_FRAME_OK);
        uint8_t frame[PROTO_FRAME_MAX];
        size_t len = 0u;
        assert_true(group_radio_encode(&in[i], &set, 7u, 42u, frame, sizeof frame, &len));
        assert_int_equal(framed_len, len);
        assert_memory_equal(framed, frame, len);
    }
    const hh_msg_t outside = { .kind = HH_MSG_VOTE, .heuristic = 3u, .accept = true };
    proto_type_t type = PROTO_TYPE_BEACON;
    proto_msg_t msg;
    assert_false(group_radio_message(&outside, &set, 7u, &type, &msg));
    assert_int_equal(type, PROTO_TYPE_BEACON); /* untouched */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_voting_kinds_survive_the_radio),
        cmocka_unit_test(test_the_air_carries_the_repository_index_not_the_position),
        cmocka_unit_test(test_score_rows_survive_the_radio),
        cmocka_unit_test(test_foreign_candidates_rows_and_damaged_frames_are_refused),
        cmocka_unit_test(test_the_message_for_the_robot_to_frame_is_the_frames_payload),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
