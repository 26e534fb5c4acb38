/* Tests for proto/frame/payload.c: every type round-trips through its LCM
 * encoding, sizes and channels follow the .lcm files and Table 3.2, and
 * malformed payloads and out-of-range fields are rejected without touching
 * the output. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "proto_msg_assert.h"
#include "proto_samples.h"
#include "swarmhh/proto/frame.h"
#include "swarmhh/proto/payload.h"

#define SENTINEL 0xA5

static proto_msg_t sentinel_msg(void)
{
    proto_msg_t m;
    memset(&m, SENTINEL, sizeof m);
    return m;
}

/* Decodes and asserts the status and, on failure, an untouched output. */
static void expect_decode(proto_type_t type, const uint8_t *buf, size_t len,
                          proto_frame_status_t want)
{
    proto_msg_t out = sentinel_msg();
    const proto_msg_t before = out;
    assert_int_equal(proto_payload_decode(type, buf, len, &out), want);
    if (want != PROTO_FRAME_OK) {
        assert_memory_equal(&out, &before, sizeof out);
    }
}

static void test_every_type_round_trips_through_the_payload_codec(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_COUNT; t++) {
        for (unsigned v = 0; v < PROTO_SAMPLE_VARIANTS; v++) {
            proto_msg_t in, out = sentinel_msg();
            proto_sample((proto_type_t)t, v, &in);
            uint8_t buf[PROTO_PAYLOAD_MAX];
            size_t len = 0;
            assert_int_equal(proto_payload_encode((proto_type_t)t, &in, buf, sizeof buf, &len),
                             PROTO_FRAME_OK);
            assert_int_equal(len, proto_payload_size((proto_type_t)t));
            assert_int_equal(proto_payload_decode((proto_type_t)t, buf, len, &out), PROTO_FRAME_OK);
            proto_assert_msg_equal((proto_type_t)t, &in, &out);
        }
    }
}

static void test_every_type_has_an_lcm_size_that_fits_a_frame(void **state)
{
    (void)state;
    /* 8-byte fingerprint + the fields of each .lcm file. */
    static const size_t expected[PROTO_TYPE_COUNT] = {
        [PROTO_TYPE_VOTING] = 8 + 2 + 1 + 1 + 1 + 4,
        [PROTO_TYPE_HEURISTIC_SCORE] = 8 + 2 + 1 + 1 + 16 * 4,
        [PROTO_TYPE_Q_SCORE] = 8 + 2 + 2 + 1 + 16 * 4 + 4,
        [PROTO_TYPE_CONTROL] = 8 + 2 + 1 + 1 + 1 + 2,
        [PROTO_TYPE_BEACON] = 8 + 2 + 1 + 1 + 3 * 4,
        [PROTO_TYPE_TEAM] = 8 + 2 + 1 + 1 + 2 + 4,
        [PROTO_TYPE_ROBOT_POSE] = 8 + 8 + 2 + 3 * 4,
        [PROTO_TYPE_ROBOT_LED] = 8 + 8 + 2 + 1,
        [PROTO_TYPE_ROBOT_HEURISTIC] = 8 + 8 + 2 + 1 + 1,
        [PROTO_TYPE_INTERVAL_REWARD] = 8 + 8 + 2 + 4 + 4 + 4,
        [PROTO_TYPE_GROUP_DECISION] = 8 + 8 + 2 + 1 + 1 + 1 + 2 + 4 + 2,
        [PROTO_TYPE_GROUP_LEAD] = 8 + 8 + 2 + 1 + 1,
        [PROTO_TYPE_Q_ITERATION] = 8 + 8 + 2 + 4 + 2 + 2 + 1 + 1 + 1 + 4 + 4 + 7 * 1 + 2 + 1 + 4,
        [PROTO_TYPE_MAB_UPDATE] = 8 + 8 + 2 + 4 + 1 + 4 + 4 + 1 + 1,
        [PROTO_TYPE_DQN_TRANSITION] = 8 + 8 + 2 + 4 + 2 + 1 + 1 + 4 + 2 + 2 + 4,
        [PROTO_TYPE_MODEL_CHUNK] = 8 + 2 + 4 + 4 + 4 + 2 + 88,
        [PROTO_TYPE_RADIO_RX] = 8 + 8 + 2 + 4 + 16 * 4,
    };
    for (int t = 0; t < (int)PROTO_TYPE_COUNT; t++) {
        assert_int_equal(proto_payload_size((proto_type_t)t), expected[t]);
        assert_true(proto_payload_size((proto_type_t)t) <= PROTO_PAYLOAD_MAX);
    }
    assert_int_equal(proto_payload_size(PROTO_TYPE_COUNT), 0);
}

static void test_radio_types_travel_on_their_table_3_2_channel(void **state)
{
    (void)state;
    /* §3.2.3: voting, heuristic-score and Q-score on the hyper-heuristic
     * channel, control on the control channel; telemetry never on the radio. */
    assert_int_equal(proto_type_channel(PROTO_TYPE_VOTING), PROTO_CHANNEL_HH);
    assert_int_equal(proto_type_channel(PROTO_TYPE_HEURISTIC_SCORE), PROTO_CHANNEL_HH);
    assert_int_equal(proto_type_channel(PROTO_TYPE_Q_SCORE), PROTO_CHANNEL_HH);
    assert_int_equal(proto_type_channel(PROTO_TYPE_CONTROL), PROTO_CHANNEL_CONTROL);
    assert_int_equal(proto_type_channel(PROTO_TYPE_BEACON), PROTO_CHANNEL_CONTROL);
    assert_int_equal(proto_type_channel(PROTO_TYPE_TEAM), PROTO_CHANNEL_HH);
    for (int t = 0; t < (int)PROTO_TYPE_COUNT; t++) {
        const bool radio = t < (int)PROTO_TYPE_RADIO_COUNT;
        assert_int_equal(proto_type_is_radio((proto_type_t)t), radio);
        if (!radio) {
            assert_int_equal(proto_type_channel((proto_type_t)t), PROTO_CHANNEL_COUNT);
        }
    }
    assert_false(proto_type_is_radio(PROTO_TYPE_COUNT));
    assert_int_equal(proto_type_channel(PROTO_TYPE_COUNT), PROTO_CHANNEL_COUNT);
}

static void test_decode_rejects_a_wrong_length_as_payload_error(void **state)
{
    (void)state;
    proto_msg_t in;
    proto_sample(PROTO_TYPE_Q_SCORE, 0, &in);
    uint8_t buf[PROTO_PAYLOAD_MAX + 1];
    size_t len = 0;
    assert_int_equal(proto_payload_encode(PROTO_TYPE_Q_SCORE, &in, buf, sizeof buf, &len), PROTO_FRAME_OK);
    buf[len] = 0;
    for (size_t short_len = 0; short_len < len; short_len++) {
        expect_decode(PROTO_TYPE_Q_SCORE, buf, short_len, PROTO_FRAME_ERR_PAYLOAD);
    }
    expect_decode(PROTO_TYPE_Q_SCORE, buf, len + 1, PROTO_FRAME_ERR_PAYLOAD);
}

static void test_decode_rejects_another_types_fingerprint(void **state)
{
    (void)state;
    /* Same-size types (robot_pose_t and interval_reward_t are both 30 bytes)
     * differ only in the LCM fingerprint; so does a payload whose own
     * fingerprint is damaged. */
    int same_size_pairs = 0;
    for (int t = 0; t < (int)PROTO_TYPE_COUNT; t++) {
        proto_msg_t in;
        proto_sample((proto_type_t)t, 0, &in);
        uint8_t buf[PROTO_PAYLOAD_MAX];
        size_t len = 0;
        assert_int_equal(proto_payload_encode((proto_type_t)t, &in, buf, sizeof buf, &len), PROTO_FRAME_OK);
        for (int other = 0; other < (int)PROTO_TYPE_COUNT; other++) {
            if (other != t && proto_payload_size((proto_type_t)other) == len) {
                expect_decode((proto_type_t)other, buf, len, PROTO_FRAME_ERR_PAYLOAD);
                same_size_pairs++;
            }
        }
        for (size_t i = 0; i < 8; i++) { /* the 8-byte LCM fingerprint */
            buf[i] ^= 0x01u;
            expect_decode((proto_type_t)t, buf, len, PROTO_FRAME_ERR_PAYLOAD);
            buf[i] ^= 0x01u;
        }
    }
    assert_true(same_size_pairs >= 2);
}

static void test_unknown_type_is_rejected(void **state)
{
    (void)state;
    uint8_t buf[PROTO_PAYLOAD_MAX] = {0};
    proto_msg_t in;
    proto_sample(PROTO_TYPE_VOTING, 0, &in);
    size_t len = 12345;
    assert_int_equal(proto_payload_encode(PROTO_TYPE_COUNT, &in, buf, sizeof buf, &len),
                     PROTO_FRAME_ERR_UNKNOWN_TYPE);
    assert_int_equal(len, 12345);
    expect_decode(PROTO_TYPE_COUNT, buf, 17, PROTO_FRAME_ERR_UNKNOWN_TYPE);
    assert_int_equal(proto_payload_validate((proto_type_t)200, &in), PROTO_FRAME_ERR_UNKNOWN_TYPE);
}

static void test_null_arguments_are_rejected(void **state)
{
    (void)state;
    proto_msg_t m;
    proto_sample(PROTO_TYPE_VOTING, 0, &m);
    uint8_t buf[PROTO_PAYLOAD_MAX];
    size_t len;
    assert_int_equal(proto_payload_encode(PROTO_TYPE_VOTING, NULL, buf, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_payload_encode(PROTO_TYPE_VOTING, &m, NULL, sizeof buf, &len), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_payload_encode(PROTO_TYPE_VOTING, &m, buf, sizeof buf, NULL), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_payload_decode(PROTO_TYPE_VOTING, NULL, 17, &m), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_payload_decode(PROTO_TYPE_VOTING, buf, 17, NULL), PROTO_FRAME_ERR_ARG);
    assert_int_equal(proto_payload_validate(PROTO_TYPE_VOTING, NULL), PROTO_FRAME_ERR_ARG);
}

static void test_encode_into_a_short_buffer_reports_no_space_and_writes_nothing(void **state)
{
    (void)state;
    for (int t = 0; t < (int)PROTO_TYPE_COUNT; t++) {
        proto_msg_t in;
        proto_sample((proto_type_t)t, 1, &in);
        const size_t size = proto_payload_size((proto_type_t)t);
        uint8_t buf[PROTO_PAYLOAD_MAX], before[PROTO_PAYLOAD_MAX];
        memset(buf, SENTINEL, sizeof buf);
        memcpy(before, buf, sizeof buf);
        size_t len = 777;
        assert_int_equal(proto_payload_encode((proto_type_t)t, &in, buf, size - 1, &len),
                         PROTO_FRAME_ERR_NO_SPACE);
        assert_int_equal(len, 777);
        assert_memory_equal(buf, before, sizeof buf);
        assert_int_equal(proto_payload_encode((proto_type_t)t, &in, buf, size, &len), PROTO_FRAME_OK);
        assert_int_equal(len, size);
    }
}

/* One field pushed outside its documented range. */
typedef struct bad_field {
    const char *what;
    proto_type_t type;
    void (*spoil)(proto_msg_t *m);
} bad_field_t;

static void voting_verdict_3(proto_msg_t *m) { m->voting.verdict = 3; }
static void voting_verdict_negative(proto_msg_t *m) { m->voting.verdict = -1; }
static void voting_proposing_2(proto_msg_t *m) { m->voting.is_proposing = 2; }
static void voting_candidate_negative(proto_msg_t *m) { m->voting.candidate_heuristic = -1; }
static void voting_weight_nan(proto_msg_t *m) { m->voting.weight = NAN; }
static void voting_weight_inf(proto_msg_t *m) { m->voting.weight = -INFINITY; }
static void hs_proposing_2(proto_msg_t *m) { m->heuristic_score.is_proposing = 2; }
static void hs_count_17(proto_msg_t *m) { m->heuristic_score.count = 17; }
static void hs_count_negative(proto_msg_t *m) { m->heuristic_score.count = -1; }
static void hs_score_nan(proto_msg_t *m)
{
    m->heuristic_score.count = 4;
    m->heuristic_score.scores[3] = NAN;
}
static void q_state_8192(proto_msg_t *m) { m->q_score.state = 8192; }
static void q_state_negative(proto_msg_t *m) { m->q_score.state = -1; }
static void q_count_17(proto_msg_t *m) { m->q_score.count = 17; }
static void q_count_negative(proto_msg_t *m) { m->q_score.count = -128; }
static void q_score_inf(proto_msg_t *m)
{
    m->q_score.count = 1;
    m->q_score.q_scores[0] = INFINITY;
}
static void q_reward_nan(proto_msg_t *m) { m->q_score.reward = NAN; }
static void team_kind_4(proto_msg_t *m) { m->team.kind = 4; }
static void team_heuristic_negative(proto_msg_t *m) { m->team.heuristic = -1; }
static void team_join_to_everyone(proto_msg_t *m)
{
    m->team.kind = SWARMHH_RADIO_TEAM_T_KIND_JOIN;
    m->team.recipient = -1;
}
static void team_share_to_one(proto_msg_t *m)
{
    m->team.kind = SWARMHH_RADIO_TEAM_T_KIND_SHARE;
    m->team.recipient = 7;
}
static void team_reward_nan(proto_msg_t *m) { m->team.reward = NAN; }
static void control_start_2(proto_msg_t *m) { m->control.start = 2; }
static void control_direction_2(proto_msg_t *m) { m->control.direction = 2; }
static void heuristic_locked_2(proto_msg_t *m) { m->robot_heuristic.locked = -1; }

static void decision_role_4(proto_msg_t *m) { m->group_decision.role = 4; } /* past ROLE_FORCED */
static void decision_rounds_negative(proto_msg_t *m) { m->group_decision.rounds = -1; }
static void lead_leading_2(proto_msg_t *m) { m->group_lead.leading = 2; }
static void q_iteration_asked_2(proto_msg_t *m) { m->q_iteration.asked = 2; }
static void q_iteration_locked_negative(proto_msg_t *m) { m->q_iteration.locked = -1; }
static void q_iteration_actions_2(proto_msg_t *m) { m->q_iteration.actions = 2; }
static void q_iteration_capped_2(proto_msg_t *m) { m->q_iteration.capped = 2; }
static void q_iteration_stretch_negative(proto_msg_t *m) { m->q_iteration.stretch = -1; }
/* kept (locked) and an update at once */
static void dqn_state_negative(proto_msg_t *m) { m->dqn_transition.state = -1; }
static void dqn_next_state_8192(proto_msg_t *m) { m->dqn_transition.next_state = 8192; }
static void dqn_choice_16(proto_msg_t *m) { m->dqn_transition.choice = 16; }
static void dqn_choice_negative(proto_msg_t *m) { m->dqn_transition.choice = -1; }
static void dqn_actions_2(proto_msg_t *m) { m->dqn_transition.actions = 2; }
static void dqn_reward_nan(proto_msg_t *m) { m->dqn_transition.reward = NAN; }
static void dqn_reward_inf(proto_msg_t *m) { m->dqn_transition.reward = INFINITY; }
static void dqn_stretch_0(proto_msg_t *m) { m->dqn_transition.stretch = 0; }
static void dqn_sequence_negative(proto_msg_t *m) { m->dqn_transition.model_sequence = -1; }
static void chunk_sequence_0(proto_msg_t *m) { m->model_chunk.sequence = 0; }
static void chunk_total_0(proto_msg_t *m) { m->model_chunk.total_bytes = 0; }
static void chunk_total_too_large(proto_msg_t *m) { m->model_chunk.total_bytes = 65537; }
static void chunk_offset_unaligned(proto_msg_t *m) { m->model_chunk.offset = 89; }
static void chunk_offset_negative(proto_msg_t *m) { m->model_chunk.offset = -88; }
static void chunk_length_0(proto_msg_t *m) { m->model_chunk.length = 0; }
static void chunk_length_89(proto_msg_t *m) { m->model_chunk.length = 89; }
static void chunk_past_total(proto_msg_t *m)
{
    m->model_chunk.total_bytes = m->model_chunk.offset + 40;
    m->model_chunk.length = 41;
}
static void chunk_short_not_last(proto_msg_t *m)
{
    m->model_chunk.length = 40;
    memset(m->model_chunk.data + 40, 0, 48);
}
static void chunk_bytes_after_length(proto_msg_t *m)
{
    m->model_chunk.total_bytes = m->model_chunk.offset + 40;
    m->model_chunk.length = 40; /* the last chunk, with data[40..] not zero */
}
static void chunk_offset_at_total(proto_msg_t *m) { m->model_chunk.total_bytes = m->model_chunk.offset; }

static void q_iteration_locked_with_stretch(proto_msg_t *m)
{
    m->q_iteration.locked = 1;
    m->q_iteration.stretch = 3;
}

static void mab_update_team_negative(proto_msg_t *m) { m->mab_update.team = -1; }
static void mab_update_team_over_members(proto_msg_t *m)
{
    m->mab_update.members = 2;
    m->mab_update.team = 3;
}
static void mab_update_interval_negative(proto_msg_t *m) { m->mab_update.interval = -1; }
static void mab_update_reward_nan(proto_msg_t *m) { m->mab_update.reward = NAN; }

static const bad_field_t bad_fields[] = {
    {"voting.verdict = 3", PROTO_TYPE_VOTING, voting_verdict_3},
    {"voting.verdict = -1", PROTO_TYPE_VOTING, voting_verdict_negative},
    {"voting.is_proposing = 2", PROTO_TYPE_VOTING, voting_proposing_2},
    {"voting.candidate_heuristic = -1", PROTO_TYPE_VOTING, voting_candidate_negative},
    {"voting.weight = NaN", PROTO_TYPE_VOTING, voting_weight_nan},
    {"voting.weight = -inf", PROTO_TYPE_VOTING, voting_weight_inf},
    {"heuristic_score.is_proposing = 2", PROTO_TYPE_HEURISTIC_SCORE, hs_proposing_2},
    {"heuristic_score.count = 17", PROTO_TYPE_HEURISTIC_SCORE, hs_count_17},
    {"heuristic_score.count = -1", PROTO_TYPE_HEURISTIC_SCORE, hs_count_negative},
    {"heuristic_score.scores[3] = NaN", PROTO_TYPE_HEURISTIC_SCORE, hs_score_nan},
    {"q_score.state = 8192", PROTO_TYPE_Q_SCORE, q_state_8192},
    {"q_score.state = -1", PROTO_TYPE_Q_SCORE, q_state_negative},
    {"q_score.count = 17", PROTO_TYPE_Q_SCORE, q_count_17},
    {"q_score.count = -128", PROTO_TYPE_Q_SCORE, q_count_negative},
    {"q_score.q_scores[0] = inf", PROTO_TYPE_Q_SCORE, q_score_inf},
    {"q_score.reward = NaN", PROTO_TYPE_Q_SCORE, q_reward_nan},
    {"team.kind = 4", PROTO_TYPE_TEAM, team_kind_4},
    {"team.heuristic = -1", PROTO_TYPE_TEAM, team_heuristic_negative},
    {"team JOIN to everyone", PROTO_TYPE_TEAM, team_join_to_everyone},
    {"team SHARE to one robot", PROTO_TYPE_TEAM, team_share_to_one},
    {"team.reward = NaN", PROTO_TYPE_TEAM, team_reward_nan},
    {"control.start = 2", PROTO_TYPE_CONTROL, control_start_2},
    {"control.direction = 2", PROTO_TYPE_CONTROL, control_direction_2},
    {"robot_heuristic.locked = -1", PROTO_TYPE_ROBOT_HEURISTIC, heuristic_locked_2},
    {"group_decision.role = 4", PROTO_TYPE_GROUP_DECISION, decision_role_4},
    {"group_decision.rounds = -1", PROTO_TYPE_GROUP_DECISION, decision_rounds_negative},
    {"group_lead.leading = 2", PROTO_TYPE_GROUP_LEAD, lead_leading_2},
    {"q_iteration.asked = 2", PROTO_TYPE_Q_ITERATION, q_iteration_asked_2},
    {"q_iteration.locked = -1", PROTO_TYPE_Q_ITERATION, q_iteration_locked_negative},
    {"q_iteration.actions = 2", PROTO_TYPE_Q_ITERATION, q_iteration_actions_2},
    {"q_iteration.capped = 2", PROTO_TYPE_Q_ITERATION, q_iteration_capped_2},
    {"q_iteration.stretch = -1", PROTO_TYPE_Q_ITERATION, q_iteration_stretch_negative},
    {"q_iteration.locked = 1 with stretch = 3", PROTO_TYPE_Q_ITERATION, q_iteration_locked_with_stretch},
    {"mab_update.team = -1", PROTO_TYPE_MAB_UPDATE, mab_update_team_negative},
    {"mab_update.team = 3 of 2 members", PROTO_TYPE_MAB_UPDATE, mab_update_team_over_members},
    {"mab_update.interval = -1", PROTO_TYPE_MAB_UPDATE, mab_update_interval_negative},
    {"mab_update.reward = NaN", PROTO_TYPE_MAB_UPDATE, mab_update_reward_nan},
    {"dqn_transition.state = -1", PROTO_TYPE_DQN_TRANSITION, dqn_state_negative},
    {"dqn_transition.next_state = 8192", PROTO_TYPE_DQN_TRANSITION, dqn_next_state_8192},
    {"dqn_transition.choice = 16", PROTO_TYPE_DQN_TRANSITION, dqn_choice_16},
    {"dqn_transition.choice = -1", PROTO_TYPE_DQN_TRANSITION, dqn_choice_negative},
    {"dqn_transition.actions = 2", PROTO_TYPE_DQN_TRANSITION, dqn_actions_2},
    {"dqn_transition.reward = NaN", PROTO_TYPE_DQN_TRANSITION, dqn_reward_nan},
    {"dqn_transition.reward = inf", PROTO_TYPE_DQN_TRANSITION, dqn_reward_inf},
    {"dqn_transition.stretch = 0", PROTO_TYPE_DQN_TRANSITION, dqn_stretch_0},
    {"dqn_transition.model_sequence = -1", PROTO_TYPE_DQN_TRANSITION, dqn_sequence_negative},
    {"model_chunk.sequence = 0", PROTO_TYPE_MODEL_CHUNK, chunk_sequence_0},
    {"model_chunk.total_bytes = 0", PROTO_TYPE_MODEL_CHUNK, chunk_total_0},
    {"model_chunk.total_bytes = 65537", PROTO_TYPE_MODEL_CHUNK, chunk_total_too_large},
    {"model_chunk.offset = 89 (not a multiple of 88)", PROTO_TYPE_MODEL_CHUNK, chunk_offset_unaligned},
    {"model_chunk.offset = -88", PROTO_TYPE_MODEL_CHUNK, chunk_offset_negative},
    {"model_chunk.offset = total_bytes", PROTO_TYPE_MODEL_CHUNK, chunk_offset_at_total},
    {"model_chunk.length = 0", PROTO_TYPE_MODEL_CHUNK, chunk_length_0},
    {"model_chunk.length = 89", PROTO_TYPE_MODEL_CHUNK, chunk_length_89},
    {"model_chunk past total_bytes", PROTO_TYPE_MODEL_CHUNK, chunk_past_total},
    {"model_chunk short but not the last", PROTO_TYPE_MODEL_CHUNK, chunk_short_not_last},
    {"model_chunk bytes after length not zero", PROTO_TYPE_MODEL_CHUNK, chunk_bytes_after_length},
};

/* Raw LCM encoding, bypassing the codec's validation, as a faulty or hostile
 * sender would produce it. */
static int lcm_encode_raw(proto_type_t type, const proto_msg_t *m, uint8_t *buf, int cap)
{
    switch (type) {
    case PROTO_TYPE_VOTING: return swarmhh_radio_voting_t_encode(buf, 0, cap, &m->voting);
    case PROTO_TYPE_HEURISTIC_SCORE:
        return swarmhh_radio_heuristic_score_t_encode(buf, 0, cap, &m->heuristic_score);
    case PROTO_TYPE_Q_SCORE: return swarmhh_radio_q_score_t_encode(buf, 0, cap, &m->q_score);
    case PROTO_TYPE_CONTROL: return swarmhh_radio_control_t_encode(buf, 0, cap, &m->control);
    case PROTO_TYPE_TEAM: return swarmhh_radio_team_t_encode(buf, 0, cap, &m->team);
    case PROTO_TYPE_ROBOT_HEURISTIC:
        return swarmhh_telemetry_robot_heuristic_t_encode(buf, 0, cap, &m->robot_heuristic);
    case PROTO_TYPE_GROUP_DECISION:
        return swarmhh_telemetry_group_decision_t_encode(buf, 0, cap, &m->group_decision);
    case PROTO_TYPE_GROUP_LEAD: return swarmhh_telemetry_group_lead_t_encode(buf, 0, cap, &m->group_lead);
    case PROTO_TYPE_Q_ITERATION: return swarmhh_telemetry_q_iteration_t_encode(buf, 0, cap, &m->q_iteration);
    case PROTO_TYPE_MAB_UPDATE: return swarmhh_telemetry_mab_update_t_encode(buf, 0, cap, &m->mab_update);
    case PROTO_TYPE_DQN_TRANSITION:
        return swarmhh_telemetry_dqn_transition_t_encode(buf, 0, cap, &m->dqn_transition);
    case PROTO_TYPE_MODEL_CHUNK: return swarmhh_model_model_chunk_t_encode(buf, 0, cap, &m->model_chunk);
    default: break;
    }
    fail_msg("lcm_encode_raw: no case for type %d", (int)type);
    return -1;
}

static void test_out_of_range_fields_are_rejected_on_encode_and_decode(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof bad_fields / sizeof bad_fields[0]; i++) {
        const bad_field_t *bad = &bad_fields[i];
        print_message("  %s\n", bad->what);
        proto_msg_t m;
        proto_sample(bad->type, 0, &m);
        bad->spoil(&m);
        assert_int_equal(proto_payload_validate(bad->type, &m), PROTO_FRAME_ERR_FIELD_RANGE);

        uint8_t buf[PROTO_PAYLOAD_MAX], before[PROTO_PAYLOAD_MAX];
        memset(buf, SENTINEL, sizeof buf);
        memcpy(before, buf, sizeof buf);
        size_t len = 999;
        assert_int_equal(proto_payload_encode(bad->type, &m, buf, sizeof buf, &len),
                         PROTO_FRAME_ERR_FIELD_RANGE);
        assert_int_equal(len, 999);
        assert_memory_equal(buf, before, sizeof buf);

        const int n = lcm_encode_raw(bad->type, &m, buf, (int)sizeof buf);
        assert_int_equal(n, (int)proto_payload_size(bad->type));
        expect_decode(bad->type, buf, (size_t)n, PROTO_FRAME_ERR_FIELD_RANGE);
    }
}

static void test_boundary_field_values_are_accepted(void **state)
{
    (void)state;
    proto_msg_t m;
    proto_sample(PROTO_TYPE_Q_SCORE, 0, &m);
    m.q_score.state = 0;
    m.q_score.count = 0;
    assert_int_equal(proto_payload_validate(PROTO_TYPE_Q_SCORE, &m), PROTO_FRAME_OK);
    m.q_score.state = SWARMHH_RADIO_Q_SCORE_T_STATE_COUNT - 1;
    m.q_score.count = SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX;
    assert_int_equal(proto_payload_validate(PROTO_TYPE_Q_SCORE, &m), PROTO_FRAME_OK);

    /* Entries from count on are not the sender's scores: not checked. */
    proto_sample(PROTO_TYPE_HEURISTIC_SCORE, 0, &m);
    m.heuristic_score.count = 2;
    m.heuristic_score.scores[2] = NAN;
    assert_int_equal(proto_payload_validate(PROTO_TYPE_HEURISTIC_SCORE, &m), PROTO_FRAME_OK);

    /* A forced voting decision is a role of its own (ROLE_FORCED, the last). */
    proto_sample(PROTO_TYPE_GROUP_DECISION, 0, &m);
    m.group_decision.role = SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_FORCED;
    m.group_decision.rounds = 0x7FFF;
    assert_int_equal(proto_payload_validate(PROTO_TYPE_GROUP_DECISION, &m), PROTO_FRAME_OK);

    /* Telemetry reports what happened, NaN included. */
    proto_sample(PROTO_TYPE_ROBOT_POSE, 0, &m);
    m.robot_pose.heading_rad = NAN;
    assert_int_equal(proto_payload_validate(PROTO_TYPE_ROBOT_POSE, &m), PROTO_FRAME_OK);

    proto_sample(PROTO_TYPE_CONTROL, 0, &m);
    m.control.recipient = SWARMHH_RADIO_CONTROL_T_RECIPIENT_BROADCAST;
    m.control.control_state = INT8_MIN; /* opaque to the codec */
    assert_int_equal(proto_payload_validate(PROTO_TYPE_CONTROL, &m), PROTO_FRAME_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_type_round_trips_through_the_payload_codec),
        cmocka_unit_test(test_every_type_has_an_lcm_size_that_fits_a_frame),
        cmocka_unit_test(test_radio_types_travel_on_their_table_3_2_channel),
        cmocka_unit_test(test_decode_rejects_a_wrong_length_as_payload_error),
        cmocka_unit_test(test_decode_rejects_another_types_fingerprint),
        cmocka_unit_test(test_unknown_type_is_rejected),
        cmocka_unit_test(test_null_arguments_are_rejected),
        cmocka_unit_test(test_encode_into_a_short_buffer_reports_no_space_and_writes_nothing),
        cmocka_unit_test(test_out_of_range_fields_are_rejected_on_encode_and_decode),
        cmocka_unit_test(test_boundary_field_values_are_accepted),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
