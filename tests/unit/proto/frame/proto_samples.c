/* Test support: distinctive, valid sample messages of every proto type. */
#include "proto_samples.h"

#include <string.h>

/* Exactly representable floats, different for every field and variant. */
static float sample_float(unsigned variant, unsigned field)
{
    return (float)((int)(variant * 100u + field) - 150) * 0.25f;
}

void proto_sample(proto_type_t type, unsigned variant, proto_msg_t *out)
{
    memset(out, 0, sizeof *out);
    const int8_t v = (int8_t)variant;
    /* Robot ids use the whole u16 range: 0x8001.. reads negative as int16. */
    const int16_t id = (int16_t)(uint16_t)(0x8001u + 0x1111u * variant);
    const int64_t time_ms = INT64_C(0x0102030405060708) * (int64_t)(variant + 1u);

    switch (type) {
    case PROTO_TYPE_VOTING: {
        swarmhh_radio_voting_t *m = &out->voting;
        static const int8_t verdicts[] = {SWARMHH_RADIO_VOTING_T_VERDICT_NONE,
                                          SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT,
                                          SWARMHH_RADIO_VOTING_T_VERDICT_REJECT};
        m->sender_id = id;
        m->is_proposing = (int8_t)(variant % 2u == 0u);
        m->candidate_heuristic = (int8_t)(7 - v);
        m->verdict = verdicts[variant % 3u];
        m->weight = sample_float(variant, 1u);
        break;
    }
    case PROTO_TYPE_HEURISTIC_SCORE: {
        swarmhh_radio_heuristic_score_t *m = &out->heuristic_score;
        m->sender_id = id;
        m->is_proposing = (int8_t)(variant % 2u);
        m->count = (int8_t)(SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX - 4 * v);
        for (unsigned i = 0; i < SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX; i++) {
            m->scores[i] = sample_float(variant, 10u + i);
        }
        break;
    }
    case PROTO_TYPE_Q_SCORE: {
        swarmhh_radio_q_score_t *m = &out->q_score;
        m->sender_id = id;
        m->state = (int16_t)(SWARMHH_RADIO_Q_SCORE_T_STATE_COUNT - 1 - 1000 * v); /* all 13 bits first */
        m->count = (int8_t)(8 + v);
        for (unsigned i = 0; i < SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX; i++) {
            m->q_scores[i] = sample_float(variant, 30u + i);
        }
        m->reward = sample_float(variant, 50u);
        break;
    }
    case PROTO_TYPE_CONTROL: {
        swarmhh_radio_control_t *m = &out->control;
        m->sender_id = id;
        m->start = (int8_t)(variant % 2u == 0u);
        m->control_state = (int8_t)(-3 + v);
        m->direction = variant % 2u == 0u ? SWARMHH_RADIO_CONTROL_T_DIRECTION_BACKWARD
                                          : SWARMHH_RADIO_CONTROL_T_DIRECTION_FORWARD;
        m->recipient = variant == 1u ? SWARMHH_RADIO_CONTROL_T_RECIPIENT_BROADCAST
                                     : (int16_t)(0x1234 + v);
        break;
    }
    case PROTO_TYPE_BEACON: {
        swarmhh_radio_beacon_t *m = &out->beacon;
        m->sender_id = id;
        m->heuristic = (int8_t)(variant % 9u);
        m->state = (int8_t)(-2 + v);
        m->x_m = sample_float(variant, 3u);
        m->y_m = sample_float(variant, 4u);
        m->heading_rad = sample_float(variant, 5u);
        break;
    }
    case PROTO_TYPE_TEAM: {
        swarmhh_radio_team_t *m = &out->team;
        static const int8_t kinds[] = {SWARMHH_RADIO_TEAM_T_KIND_CALL, SWARMHH_RADIO_TEAM_T_KIND_JOIN,
                                       SWARMHH_RADIO_TEAM_T_KIND_SHARE, SWARMHH_RADIO_TEAM_T_KIND_LEAVE};
        m->sender_id = id;
        m->kind = kinds[variant % 4u];
        m->heuristic = (int8_t)(8 - v);
        m->recipient = m->kind == SWARMHH_RADIO_TEAM_T_KIND_JOIN ? (int16_t)(0x2345 + v) : (int16_t)-1;
        m->reward = sample_float(variant, 6u);
        break;
    }
    case PROTO_TYPE_ROBOT_POSE: {
        swarmhh_telemetry_robot_pose_t *m = &out->robot_pose;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->x_m = sample_float(variant, 60u);
        m->y_m = sample_float(variant, 61u);
        m->heading_rad = sample_float(variant, 62u);
        break;
    }
    case PROTO_TYPE_ROBOT_LED: {
        swarmhh_telemetry_robot_led_t *m = &out->robot_led;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->colour = (int8_t)(2 + v);
        break;
    }
    case PROTO_TYPE_ROBOT_HEURISTIC: {
        swarmhh_telemetry_robot_heuristic_t *m = &out->robot_heuristic;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->heuristic = (int8_t)(5 + v);
        m->locked = (int8_t)(variant % 2u == 0u);
        break;
    }
    case PROTO_TYPE_INTERVAL_REWARD: {
        swarmhh_telemetry_interval_reward_t *m = &out->interval_reward;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->interval = (int32_t)(0x01020304 + (int32_t)variant);
        m->reward = sample_float(variant, 70u);
        m->cleaned_m2 = sample_float(variant, 71u);
        break;
    }
    case PROTO_TYPE_GROUP_DECISION: {
        swarmhh_telemetry_group_decision_t *m = &out->group_decision;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->heuristic = (int8_t)(3 + v);
        m->method = (int8_t)(variant % 3u);
        m->role = (int8_t)(variant % 4u);
        m->rounds = (int16_t)(0x0101 + v);
        m->consensus_ms = (int32_t)(0x00030201 + (int32_t)variant);
        m->leader_id = (int16_t)(id + 1);
        break;
    }
    case PROTO_TYPE_GROUP_LEAD: {
        swarmhh_telemetry_group_lead_t *m = &out->group_lead;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->method = (int8_t)(variant % 3u);
        m->leading = (int8_t)(variant % 2u);
        break;
    }
    case PROTO_TYPE_Q_ITERATION: {
        swarmhh_telemetry_q_iteration_t *m = &out->q_iteration;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->iteration = (int32_t)(0x00010203 + (int32_t)variant);
        m->state = (int16_t)(8191 - 7 * v);
        m->next_state = (int16_t)(4095 + v);
        m->heuristic = (int8_t)(variant % 9u);
        m->chosen = (int8_t)(8 - variant % 9u);
        m->actions = (int8_t)(variant % 2u);
        m->reward_local = sample_float(variant, 80u);
        m->reward = sample_float(variant, 81u);
        m->team = (int8_t)(1 + v);
        m->members = (int8_t)(2 + v);
        m->asked = (int8_t)(variant % 2u);
        m->answers = (int8_t)(3 + v);
        m->advised = (int8_t)(variant % 2u == 0u);
        m->given = (int8_t)(4 + v);
        m->locked = (int8_t)(variant % 2u);
        m->stretch = (int16_t)(m->locked != 0 ? 0 : 1 + 37 * (int)v);
        m->capped = (int8_t)(m->locked == 0 && v % 2u == 1u);
        m->epsilon = sample_float(variant, 82u);
        break;
    }
    case PROTO_TYPE_MAB_UPDATE: {
        swarmhh_telemetry_mab_update_t *m = &out->mab_update;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->interval = (int32_t)(0x00020304 + (int32_t)variant);
        m->heuristic = (int8_t)(variant % 9u);
        m->reward_local = sample_float(variant, 90u);
        m->reward = sample_float(variant, 91u);
        m->team = (int8_t)(v % 5u);
        m->members = (int8_t)(m->team + 1 + v % 3u);
        break;
    }
    case PROTO_TYPE_DQN_TRANSITION: {
        swarmhh_telemetry_dqn_transition_t *m = &out->dqn_transition;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->iteration = (int32_t)(0x00020304 + (int32_t)variant);
        m->state = (int16_t)(8191 - 5 * v);
        m->choice = (int8_t)(variant % 14u);
        m->actions = (int8_t)(variant % 2u);
        m->reward = sample_float(variant, 90u);
        m->next_state = (int16_t)(17 + v);
        m->stretch = (int16_t)(1 + 11 * (int)v);
        m->model_sequence = (int32_t)(3 * v);
        break;
    }
    case PROTO_TYPE_MODEL_CHUNK: {
        swarmhh_model_model_chunk_t *m = &out->model_chunk;
        m->robot_id = id;
        m->sequence = (int32_t)(1 + v);
        m->total_bytes = 16300 + (int32_t)v;
        m->offset = 88 * (int32_t)(1 + v);
        m->length = 88;
        for (int i = 0; i < 88; i++) {
            m->data[i] = (uint8_t)(i * 7 + (int)variant);
        }
        break;
    }
    case PROTO_TYPE_RADIO_RX: {
        swarmhh_telemetry_radio_rx_t *m = &out->radio_rx;
        m->time_ms = time_ms;
        m->robot_id = id;
        m->rejected = 0;
        for (int s = 1; s < (int)PROTO_FRAME_STATUS_COUNT; s++) {
            m->by_status[s] = s * (1 + v);
            m->rejected += m->by_status[s];
        }
        break;
    }
    case PROTO_TYPE_COUNT:
        break;
    }
}

const char *proto_sample_type_name(proto_type_t type)
{
    switch (type) {
    case PROTO_TYPE_VOTING: return "voting";
    case PROTO_TYPE_HEURISTIC_SCORE: return "heuristic_score";
    case PROTO_TYPE_Q_SCORE: return "q_score";
    case PROTO_TYPE_CONTROL: return "control";
    case PROTO_TYPE_BEACON: return "beacon";
    case PROTO_TYPE_TEAM: return "team";
    case PROTO_TYPE_ROBOT_POSE: return "robot_pose";
    case PROTO_TYPE_ROBOT_LED: return "robot_led";
    case PROTO_TYPE_ROBOT_HEURISTIC: return "robot_heuristic";
    case PROTO_TYPE_INTERVAL_REWARD: return "interval_reward";
    case PROTO_TYPE_GROUP_DECISION: return "group_decision";
    case PROTO_TYPE_GROUP_LEAD: return "group_lead";
    case PROTO_TYPE_Q_ITERATION: return "q_iteration";
    case PROTO_TYPE_MAB_UPDATE: return "mab_update";
    case PROTO_TYPE_DQN_TRANSITION: return "dqn_transition";
    case PROTO_TYPE_MODEL_CHUNK: return "model_chunk";
    case PROTO_TYPE_RADIO_RX: return "radio_rx";
    case PROTO_TYPE_COUNT: break;
    }
    return "unknown";
}
