/* Test support: field-by-field message equality for cmocka tests. */
#include "proto_msg_assert.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

/* Bitwise, so a float NaN or -0.0 must survive exactly, and arrays compare whole. */
#define ASSERT_FIELD_EQUAL(a, b, field) assert_memory_equal(&(a)->field, &(b)->field, sizeof((a)->field))

void proto_assert_msg_equal(proto_type_t type, const proto_msg_t *want, const proto_msg_t *got)
{
    switch (type) {
    case PROTO_TYPE_VOTING: {
        const swarmhh_radio_voting_t *a = &want->voting, *b = &got->voting;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, is_proposing);
        ASSERT_FIELD_EQUAL(a, b, candidate_heuristic);
        ASSERT_FIELD_EQUAL(a, b, verdict);
        ASSERT_FIELD_EQUAL(a, b, weight);
        return;
    }
    case PROTO_TYPE_HEURISTIC_SCORE: {
        const swarmhh_radio_heuristic_score_t *a = &want->heuristic_score, *b = &got->heuristic_score;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, is_proposing);
        ASSERT_FIELD_EQUAL(a, b, count);
        ASSERT_FIELD_EQUAL(a, b, scores);
        return;
    }
    case PROTO_TYPE_Q_SCORE: {
        const swarmhh_radio_q_score_t *a = &want->q_score, *b = &got->q_score;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, state);
        ASSERT_FIELD_EQUAL(a, b, count);
        ASSERT_FIELD_EQUAL(a, b, q_scores);
        ASSERT_FIELD_EQUAL(a, b, reward);
        return;
    }
    case PROTO_TYPE_CONTROL: {
        const swarmhh_radio_control_t *a = &want->control, *b = &got->control;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, start);
        ASSERT_FIELD_EQUAL(a, b, control_state);
        ASSERT_FIELD_EQUAL(a, b, direction);
        ASSERT_FIELD_EQUAL(a, b, recipient);
        return;
    }
    case PROTO_TYPE_BEACON: {
        const swarmhh_radio_beacon_t *a = &want->beacon, *b = &got->beacon;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, state);
        ASSERT_FIELD_EQUAL(a, b, x_m);
        ASSERT_FIELD_EQUAL(a, b, y_m);
        ASSERT_FIELD_EQUAL(a, b, heading_rad);
        return;
    }
    case PROTO_TYPE_TEAM: {
        const swarmhh_radio_team_t *a = &want->team, *b = &got->team;
        ASSERT_FIELD_EQUAL(a, b, sender_id);
        ASSERT_FIELD_EQUAL(a, b, kind);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, recipient);
        ASSERT_FIELD_EQUAL(a, b, reward);
        return;
    }
    case PROTO_TYPE_ROBOT_POSE: {
        const swarmhh_telemetry_robot_pose_t *a = &want->robot_pose, *b = &got->robot_pose;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, x_m);
        ASSERT_FIELD_EQUAL(a, b, y_m);
        ASSERT_FIELD_EQUAL(a, b, heading_rad);
        return;
    }
    case PROTO_TYPE_ROBOT_LED: {
        const swarmhh_telemetry_robot_led_t *a = &want->robot_led, *b = &got->robot_led;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, colour);
        return;
    }
    case PROTO_TYPE_ROBOT_HEURISTIC: {
        const swarmhh_telemetry_robot_heuristic_t *a = &want->robot_heuristic, *b = &got->robot_heuristic;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, locked);
        return;
    }
    case PROTO_TYPE_INTERVAL_REWARD: {
        const swarmhh_telemetry_interval_reward_t *a = &want->interval_reward, *b = &got->interval_reward;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, interval);
        ASSERT_FIELD_EQUAL(a, b, reward);
        ASSERT_FIELD_EQUAL(a, b, cleaned_m2);
        return;
    }
    case PROTO_TYPE_GROUP_DECISION: {
        const swarmhh_telemetry_group_decision_t *a = &want->group_decision, *b = &got->group_decision;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, method);
        ASSERT_FIELD_EQUAL(a, b, role);
        ASSERT_FIELD_EQUAL(a, b, rounds);
        ASSERT_FIELD_EQUAL(a, b, consensus_ms);
        ASSERT_FIELD_EQUAL(a, b, leader_id);
        return;
    }
    case PROTO_TYPE_GROUP_LEAD: {
        const swarmhh_telemetry_group_lead_t *a = &want->group_lead, *b = &got->group_lead;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, method);
        ASSERT_FIELD_EQUAL(a, b, leading);
        return;
    }
    case PROTO_TYPE_Q_ITERATION: {
        const swarmhh_telemetry_q_iteration_t *a = &want->q_iteration, *b = &got->q_iteration;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, iteration);
        ASSERT_FIELD_EQUAL(a, b, state);
        ASSERT_FIELD_EQUAL(a, b, next_state);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, chosen);
        ASSERT_FIELD_EQUAL(a, b, actions);
        ASSERT_FIELD_EQUAL(a, b, reward_local);
        ASSERT_FIELD_EQUAL(a, b, reward);
        ASSERT_FIELD_EQUAL(a, b, team);
        ASSERT_FIELD_EQUAL(a, b, members);
        ASSERT_FIELD_EQUAL(a, b, asked);
        ASSERT_FIELD_EQUAL(a, b, answers);
        ASSERT_FIELD_EQUAL(a, b, advised);
        ASSERT_FIELD_EQUAL(a, b, given);
        ASSERT_FIELD_EQUAL(a, b, locked);
        ASSERT_FIELD_EQUAL(a, b, stretch);
        ASSERT_FIELD_EQUAL(a, b, capped);
        ASSERT_FIELD_EQUAL(a, b, epsilon);
        return;
    }
    case PROTO_TYPE_MAB_UPDATE: {
        const swarmhh_telemetry_mab_update_t *a = &want->mab_update, *b = &got->mab_update;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, interval);
        ASSERT_FIELD_EQUAL(a, b, heuristic);
        ASSERT_FIELD_EQUAL(a, b, reward_local);
        ASSERT_FIELD_EQUAL(a, b, reward);
        ASSERT_FIELD_EQUAL(a, b, team);
        ASSERT_FIELD_EQUAL(a, b, members);
        return;
    }
    case PROTO_TYPE_DQN_TRANSITION: {
        const swarmhh_telemetry_dqn_transition_t *a = &want->dqn_transition, *b = &got->dqn_transition;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, iteration);
        ASSERT_FIELD_EQUAL(a, b, state);
        ASSERT_FIELD_EQUAL(a, b, choice);
        ASSERT_FIELD_EQUAL(a, b, actions);
        ASSERT_FIELD_EQUAL(a, b, reward);
        ASSERT_FIELD_EQUAL(a, b, next_state);
        ASSERT_FIELD_EQUAL(a, b, stretch);
        ASSERT_FIELD_EQUAL(a, b, model_sequence);
        return;
    }
    case PROTO_TYPE_MODEL_CHUNK: {
        const swarmhh_model_model_chunk_t *a = &want->model_chunk, *b = &got->model_chunk;
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, sequence);
        ASSERT_FIELD_EQUAL(a, b, total_bytes);
        ASSERT_FIELD_EQUAL(a, b, offset);
        ASSERT_FIELD_EQUAL(a, b, length);
        assert_memory_equal(a->data, b->data, sizeof a->data);
        return;
    }
    case PROTO_TYPE_RADIO_RX: {
        const swarmhh_telemetry_radio_rx_t *a = &want->radio_rx, *b = &got->radio_rx;
        ASSERT_FIELD_EQUAL(a, b, time_ms);
        ASSERT_FIELD_EQUAL(a, b, robot_id);
        ASSERT_FIELD_EQUAL(a, b, rejected);
        assert_memory_equal(a->by_status, b->by_status, sizeof a->by_status);
        return;
    }
    case PROTO_TYPE_COUNT:
        break;
    }
    fail_msg("proto_assert_msg_equal: unknown type %d", (int)type);
}
