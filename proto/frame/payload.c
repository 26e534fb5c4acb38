/* The payload codec: dispatch on proto_type_t to the lcm-gen encoders and
 * decoders, and the field checks each .lcm file documents. */
#include "swarmhh/proto/payload.h"

#include <assert.h>
#include <string.h>

/* Every type once: id, generated C type, proto_msg_t member, channel
 * (PROTO_CHANNEL_COUNT: telemetry, never on the radio). Adding a type is a
 * line here, an id in proto_type_t and a validate_<member>() below. */
#define PROTO_TYPE_TABLE(X)                                                                        \
    X(PROTO_TYPE_VOTING, swarmhh_radio_voting_t, voting, PROTO_CHANNEL_HH)                         \
    X(PROTO_TYPE_HEURISTIC_SCORE, swarmhh_radio_heuristic_score_t, heuristic_score,                \
      PROTO_CHANNEL_HH)                                                                            \
    X(PROTO_TYPE_Q_SCORE, swarmhh_radio_q_score_t, q_score, PROTO_CHANNEL_HH)                      \
    X(PROTO_TYPE_CONTROL, swarmhh_radio_control_t, control, PROTO_CHANNEL_CONTROL)                 \
    X(PROTO_TYPE_BEACON, swarmhh_radio_beacon_t, beacon, PROTO_CHANNEL_CONTROL)                    \
    X(PROTO_TYPE_TEAM, swarmhh_radio_team_t, team, PROTO_CHANNEL_HH)                               \
    X(PROTO_TYPE_ROBOT_POSE, swarmhh_telemetry_robot_pose_t, robot_pose, PROTO_CHANNEL_COUNT)      \
    X(PROTO_TYPE_ROBOT_LED, swarmhh_telemetry_robot_led_t, robot_led, PROTO_CHANNEL_COUNT)         \
    X(PROTO_TYPE_ROBOT_HEURISTIC, swarmhh_telemetry_robot_heuristic_t, robot_heuristic,            \
      PROTO_CHANNEL_COUNT)                                                                         \
    X(PROTO_TYPE_INTERVAL_REWARD, swarmhh_telemetry_interval_reward_t, interval_reward,            \
      PROTO_CHANNEL_COUNT)                                                                         \
    X(PROTO_TYPE_GROUP_DECISION, swarmhh_telemetry_group_decision_t, group_decision,               \
      PROTO_CHANNEL_COUNT)                                                                         \
    X(PROTO_TYPE_GROUP_LEAD, swarmhh_telemetry_group_lead_t, group_lead, PROTO_CHANNEL_COUNT)      \
    X(PROTO_TYPE_Q_ITERATION, swarmhh_telemetry_q_iteration_t, q_iteration, PROTO_CHANNEL_COUNT)      \
    X(PROTO_TYPE_MAB_UPDATE, swarmhh_telemetry_mab_update_t, mab_update, PROTO_CHANNEL_COUNT)         \
    X(PROTO_TYPE_DQN_TRANSITION, swarmhh_telemetry_dqn_transition_t, dqn_transition,               \
      PROTO_CHANNEL_COUNT)                                                                         \
    X(PROTO_TYPE_MODEL_CHUNK, swarmhh_model_model_chunk_t, model_chunk, PROTO_CHANNEL_COUNT)        \
    X(PROTO_TYPE_RADIO_RX, swarmhh_telemetry_radio_rx_t, radio_rx, PROTO_CHANNEL_COUNT)

#define COUNT_ONE(id, ctype, member, channel) +1
static_assert(0 PROTO_TYPE_TABLE(COUNT_ONE) == PROTO_TYPE_COUNT, "PROTO_TYPE_TABLE lists every proto_type_t");
#undef COUNT_ONE
static_assert(PROTO_TYPE_ROBOT_POSE == PROTO_TYPE_RADIO_COUNT, "radio types come first");

#define ARRAY_LEN(a) (sizeof(a) / sizeof((a)[0]))
static_assert(ARRAY_LEN(((swarmhh_radio_heuristic_score_t *)0)->scores) ==
                  SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX,
              "heuristic_score_t.lcm: SCORES_MAX is the size of scores[]");
static_assert(ARRAY_LEN(((swarmhh_radio_q_score_t *)0)->q_scores) ==
                  SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX,
              "q_score_t.lcm: Q_SCORES_MAX is the size of q_scores[]");
static_assert(ARRAY_LEN(((swarmhh_model_model_chunk_t *)0)->data) == SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX,
              "model_chunk_t.lcm: DATA_MAX is the size of data[]");
static_assert(ARRAY_LEN(((swarmhh_telemetry_radio_rx_t *)0)->by_status) == SWARMHH_TELEMETRY_RADIO_RX_T_STATUS_MAX,
              "radio_rx_t.lcm: STATUS_MAX is the size of by_status[]");
static_assert(PROTO_FRAME_STATUS_COUNT <= SWARMHH_TELEMETRY_RADIO_RX_T_STATUS_MAX,
              "radio_rx_t.lcm: by_status[] has a slot for every proto_frame_status_t");

/* ---- Field checks ---------------------------------------------------------- */

static bool is_bool(int8_t v) { return v == 0 || v == 1; }

/* IEEE-754 single: finite unless the exponent bits are all ones. Bitwise so it
 * holds under any floating-point compiler flags. */
static bool is_finite(float f)
{
    uint32_t bits;
    memcpy(&bits, &f, sizeof bits);
    return (bits & 0x7F800000u) != 0x7F800000u;
}

static bool all_finite(const float *v, int8_t count)
{
    for (int8_t i = 0; i < count; i++) {
        if (!is_finite(v[i])) {
            return false;
        }
    }
    return true;
}

static bool validate_voting(const swarmhh_radio_voting_t *m)
{
    return is_bool(m->is_proposing) && m->candidate_heuristic >= 0 &&
           (m->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_NONE ||
            m->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT ||
            m->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_REJECT) &&
           is_finite(m->weight);
}

static bool validate_heuristic_score(const swarmhh_radio_heuristic_score_t *m)
{
    return is_bool(m->is_proposing) && m->count >= 0 &&
           m->count <= SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX && all_finite(m->scores, m->count);
}

static bool validate_q_score(const swarmhh_radio_q_score_t *m)
{
    return m->state >= 0 && m->state < SWARMHH_RADIO_Q_SCORE_T_STATE_COUNT && m->count >= 0 &&
           m->count <= SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX && all_finite(m->q_scores, m->count) &&
           is_finite(m->reward);
}

static bool validate_team(const swarmhh_radio_team_t *m)
{
    const bool join = m->kind == SWARMHH_RADIO_TEAM_T_KIND_JOIN;
    const bool known = m->kind == SWARMHH_RADIO_TEAM_T_KIND_CALL || join ||
                       m->kind == SWARMHH_RADIO_TEAM_T_KIND_SHARE || m->kind == SWARMHH_RADIO_TEAM_T_KIND_LEAVE;
    /* A JOIN names its caller; every other kind goes to everyone (-1). */
    return known && m->heuristic >= 0 && (join ? m->recipient != -1 : m->recipient == -1) &&
           is_finite(m->reward);
}

static bool validate_control(const swarmhh_radio_control_t *m)
{
    return is_bool(m->start) && (m->direction == SWARMHH_RADIO_CONTROL_T_DIRECTION_FORWARD ||
                                 m->direction == SWARMHH_RADIO_CONTROL_T_DIRECTION_BACKWARD);
}

static bool validate_beacon(const swarmhh_radio_beacon_t *m)
{
    return m->heuristic >= 0 && is_finite(m->x_m) && is_finite(m->y_m) && is_finite(m->heading_rad);
}

/* Telemetry reports what the firmware did, NaN included: only its booleans
 * are checked. */
static bool validate_robot_pose(const swarmhh_telemetry_robot_pose_t *m)
{
    (void)m;
    return true;
}

static bool validate_robot_led(const swarmhh_telemetry_robot_led_t *m)
{
    (void)m;
    return true;
}

static bool validate_robot_heuristic(const swarmhh_telemetry_robot_heuristic_t *m)
{
    return is_bool(m->locked);
}

static bool validate_interval_reward(const swarmhh_telemetry_interval_reward_t *m)
{
    (void)m;
    return true;
}

static bool validate_group_decision(const swarmhh_telemetry_group_decision_t *m)
{
    return m->role >= SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_LED &&
           m->role <= SWARMHH_TELEMETRY_GROUP_DECISION_T_ROLE_FORCED && m->rounds >= 0;
}

static bool validate_group_lead(const swarmhh_telemetry_group_lead_t *m)
{
    return is_bool(m->leading);
}

static bool validate_q_iteration(const swarmhh_telemetry_q_iteration_t *m)
{
    return is_bool(m->asked) && is_bool(m->advised) && is_bool(m->locked) && is_bool(m->actions) &&
           is_bool(m->capped) && m->stretch >= 0 && (m->locked != 0) == (m->stretch == 0);
}

static bool validate_mab_update(const swarmhh_telemetry_mab_update_t *m)
{
    return m->interval >= 0 && m->team >= 0 && m->members >= 0 && m->team <= m->members &&
           is_finite(m->reward_local) && is_finite(m->reward);
}

/* A transition feeds a trainer: every field is checked, the reward finite
 * (a NaN would poison the network). */
static bool validate_dqn_transition(const swarmhh_telemetry_dqn_transition_t *m)
{
    const int16_t states = SWARMHH_TELEMETRY_DQN_TRANSITION_T_STATE_COUNT;
    return m->state >= 0 && m->state < states && m->next_state >= 0 && m->next_state < states &&
           m->choice >= 0 && m->choice < SWARMHH_TELEMETRY_DQN_TRANSITION_T_CHOICES_MAX && is_bool(m->actions) &&
           is_finite(m->reward) && m->stretch >= 1 && m->iteration >= 0 && m->model_sequence >= 0;
}

/* A chunk reaches the firmware: its geometry is checked here, its place in
 * a blob by the receiver (controller/dqn_learner.h). */
static bool validate_model_chunk(const swarmhh_model_model_chunk_t *m)
{
    const int32_t data_max = SWARMHH_MODEL_MODEL_CHUNK_T_DATA_MAX;
    if (m->sequence < 1 || m->total_bytes < 1 || m->total_bytes > SWARMHH_MODEL_MODEL_CHUNK_T_TOTAL_MAX ||
        m->offset < 0 || m->offset % data_max != 0 || m->length < 1 || m->length > data_max ||
        m->offset >= m->total_bytes || m->length > m->total_bytes - m->offset) {
        return false;
    }
    const bool last = m->offset + m->length == m->total_bytes;
    if (!last && m->length != data_max) {
        return false;
    }
    for (int32_t i = m->length; i < data_max; i++) {
        if (m->data[i] != 0u) {
            return false; /* bytes after length are zero: one encoding per chunk */
        }
    }
    return true;
}

static bool validate_radio_rx(const swarmhh_telemetry_radio_rx_t *m)
{
    if (m->rejected < 0 || m->by_status[PROTO_FRAME_OK] != 0) {
        return false;
    }
    for (int i = 0; i < SWARMHH_TELEMETRY_RADIO_RX_T_STATUS_MAX; i++) {
        if (m->by_status[i] < 0 || (i >= (int)PROTO_FRAME_STATUS_COUNT && m->by_status[i] != 0)) {
            return false;
        }
    }
    return true;
}

/* ---- Type properties -------------------------------------------------------- */

static bool is_known(proto_type_t type) { return (unsigned)type < (unsigned)PROTO_TYPE_COUNT; }

bool proto_type_is_radio(proto_type_t type) { return (unsigned)type < PROTO_TYPE_RADIO_COUNT; }

proto_channel_t proto_type_channel(proto_type_t type)
{
    switch (type) {
#define CHANNEL_CASE(id, ctype, member, channel)                                                   \
    case id:                                                                                       \
        return channel;
        PROTO_TYPE_TABLE(CHANNEL_CASE)
#undef CHANNEL_CASE
    case PROTO_TYPE_COUNT:
        break;
    }
    return PROTO_CHANNEL_COUNT;
}

size_t proto_payload_size(proto_type_t type)
{
    int size = 0;
    switch (type) {
        /* Fixed-size types: the size does not depend on the values. */
#define SIZE_CASE(id, ctype, member, channel)                                                      \
    case id:                                                                                       \
        size = ctype##_encoded_size(&(const ctype){0});                                           \
        break;
        PROTO_TYPE_TABLE(SIZE_CASE)
#undef SIZE_CASE
    case PROTO_TYPE_COUNT:
        break;
    }
    return size > 0 ? (size_t)size : 0u;
}

/* ---- Codec ------------------------------------------------------------------ */

proto_frame_status_t proto_payload_validate(proto_type_t type, const void *msg)
{
    if (msg == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    if (!is_known(type)) {
        return PROTO_FRAME_ERR_UNKNOWN_TYPE;
    }
    bool ok = false;
    switch (type) {
#define VALIDATE_CASE(id, ctype, member, channel)                                                  \
    case id:                                                                                       \
        ok = validate_##member((const ctype *)msg);                                                \
        break;
        PROTO_TYPE_TABLE(VALIDATE_CASE)
#undef VALIDATE_CASE
    case PROTO_TYPE_COUNT:
        break;
    }
    return ok ? PROTO_FRAME_OK : PROTO_FRAME_ERR_FIELD_RANGE;
}

proto_frame_status_t proto_payload_encode(proto_type_t type, const void *msg, uint8_t *buf,
                                          size_t cap, size_t *len_out)
{
    if (msg == NULL || buf == NULL || len_out == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    proto_frame_status_t status = proto_payload_validate(type, msg);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    const size_t size = proto_payload_size(type);
    if (size > cap) {
        return PROTO_FRAME_ERR_NO_SPACE;
    }
    /* With maxlen == size the generated encoder cannot run short, so buf is
     * written only on the success path. */
    int n = -1;
    switch (type) {
#define ENCODE_CASE(id, ctype, member, channel)                                                    \
    case id:                                                                                       \
        n = ctype##_encode(buf, 0, (int)size, (const ctype *)msg);                                \
        break;
        PROTO_TYPE_TABLE(ENCODE_CASE)
#undef ENCODE_CASE
    case PROTO_TYPE_COUNT:
        break;
    }
    if (n < 0 || (size_t)n != size) {
        return PROTO_FRAME_ERR_PAYLOAD;
    }
    *len_out = size;
    return PROTO_FRAME_OK;
}

proto_frame_status_t proto_payload_decode(proto_type_t type, const uint8_t *buf, size_t len,
                                          proto_msg_t *msg_out)
{
    if (buf == NULL || msg_out == NULL) {
        return PROTO_FRAME_ERR_ARG;
    }
    if (!is_known(type)) {
        return PROTO_FRAME_ERR_UNKNOWN_TYPE;
    }
    const size_t size = proto_payload_size(type);
    if (len != size) {
        return PROTO_FRAME_ERR_PAYLOAD; /* fixed-size types: any other length is malformed */
    }
    /* Decode into a local, so a failure leaves *msg_out as it was. */
    proto_msg_t local;
    memset(&local, 0, sizeof local);
    int n = -1;
    switch (type) {
#define DECODE_CASE(id, ctype, member, channel)                                                    \
    case id:                                                                                       \
        n = ctype##_decode(buf, 0, (int)size, &local.member);                                     \
        break;
        PROTO_TYPE_TABLE(DECODE_CASE)
#undef DECODE_CASE
    case PROTO_TYPE_COUNT:
        break;
    }
    if (n < 0 || (size_t)n != size) {
        return PROTO_FRAME_ERR_PAYLOAD; /* fingerprint mismatch (-1) or short */
    }
    const proto_frame_status_t status = proto_payload_validate(type, &local);
    if (status != PROTO_FRAME_OK) {
        return status;
    }
    *msg_out = local;
    return PROTO_FRAME_OK;
}
