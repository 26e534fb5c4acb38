/* Encoding the firmware's telemetry with the generated LCM types. */
#include "robot/telemetry.h"

#include "swarmhh/proto/payload.h"
#include "swarmhh_telemetry_group_decision_t.h"
#include "swarmhh_telemetry_group_lead_t.h"
#include "swarmhh_telemetry_interval_reward_t.h"
#include "swarmhh_telemetry_robot_heuristic_t.h"
#include "swarmhh_telemetry_dqn_transition_t.h"
#include "swarmhh/proto/frame.h"

/* The HAL and the frame codec agree on the radio's facts. */
_Static_assert(PROTO_FRAME_MAX == HAL_RADIO_FRAME_MAX, "frame size: proto and HAL differ");
_Static_assert((int)PROTO_CHANNEL_HH == (int)HAL_RADIO_HH, "hyper-heuristic channel: proto and HAL differ");
_Static_assert((int)PROTO_CHANNEL_CONTROL == (int)HAL_RADIO_CONTROL, "control channel: proto and HAL differ");
_Static_assert(PROTO_SIPHASH_KEY_SIZE == HAL_RADIO_KEY_SIZE, "radio key size: proto and HAL differ");

static void emit(const hal_t *hal, proto_type_t type, const void *msg)
{
    uint8_t buf[PROTO_PAYLOAD_MAX];
    size_t len = 0u;
    if (proto_payload_encode(type, msg, buf, sizeof buf, &len) == PROTO_FRAME_OK) {
        hal_telemetry(hal, (uint8_t)type, buf, len);
    }
}

void telemetry_heuristic(const hal_t *hal, uint32_t now_ms, bhv_id_t id, bool locked)
{
    swarmhh_telemetry_robot_heuristic_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .heuristic = (int8_t)id,
        .locked = locked ? 1 : 0,
    };
    emit(hal, PROTO_TYPE_ROBOT_HEURISTIC, &m);
}

void telemetry_interval_reward(const hal_t *hal, const reward_interval_t *done)
{
    swarmhh_telemetry_interval_reward_t m = {
        .time_ms = (int64_t)done->end_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .interval = done->interval,
        .reward = done->f_mps,
        .cleaned_m2 = done->cleaned_m2,
    };
    emit(hal, PROTO_TYPE_INTERVAL_REWARD, &m);
}

void telemetry_group_decision(const hal_t *hal, uint32_t now_ms, const ctrl_decision_t *d)
{
    swarmhh_telemetry_group_decision_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .heuristic = (int8_t)d->heuristic,
        .method = (int8_t)d->method,
        .role = (int8_t)d->role,
        .rounds = (int16_t)(d->rounds > 0x7FFFu ? 0x7FFFu : d->rounds),
        .consensus_ms = (int32_t)(d->consensus_ms > 0x7FFFFFFFu ? 0x7FFFFFFFu : d->consensus_ms),
        .leader_id = (int16_t)d->leader_id,
    };
    emit(hal, PROTO_TYPE_GROUP_DECISION, &m);
}

void telemetry_group_lead(const hal_t *hal, uint32_t now_ms, uint8_t method, bool leading)
{
    swarmhh_telemetry_group_lead_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .method = (int8_t)method,
        .leading = leading ? 1 : 0,
    };
    emit(hal, PROTO_TYPE_GROUP_LEAD, &m);
}

/* A count for an int8 field, saturated. */
static int8_t count8(uint8_t n) { return (int8_t)(n > 127u ? 127u : n); }

void telemetry_q_iteration(const hal_t *hal, uint32_t now_ms, const bhv_set_t *set, const ctrl_iteration_t *it)
{
    /* Heuristics as repository ids through the set; actions as they are. */
    const int ran = it->actions ? (int)it->heuristic
                                : (int)(it->heuristic < set->count ? set->ids[it->heuristic] : BHV_COUNT);
    const int chosen = it->actions ? (int)it->chosen
                                   : (int)(it->chosen < set->count ? set->ids[it->chosen] : BHV_COUNT);
    swarmhh_telemetry_q_iteration_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .iteration = (int32_t)(it->iteration > 0x7FFFFFFFu ? 0x7FFFFFFFu : it->iteration),
        .state = (int16_t)it->state,
        .next_state = (int16_t)it->next_state,
        .heuristic = (int8_t)ran,
        .chosen = (int8_t)chosen,
        .actions = it->actions ? 1 : 0,
        .reward_local = it->r_u,
        .reward = it->r,
        .team = count8(it->team),
        .members = count8(it->members),
        .asked = it->asked ? 1 : 0,
        .answers = count8(it->answers),
        .advised = it->advised ? 1 : 0,
        .given = count8(it->given),
        .locked = it->locked ? 1 : 0,
        .stretch = (int16_t)it->stretch,
        .capped = it->capped ? 1 : 0,
        .epsilon = it->epsilon,
    };
    emit(hal, PROTO_TYPE_Q_ITERATION, &m);
}

void telemetry_mab_update(const hal_t *hal, uint32_t now_ms, const bhv_set_t *set, const ctrl_update_t *u)
{
    const int ran = (int)(u->heuristic < set->count ? set->ids[u->heuristic] : BHV_COUNT);
    const uint8_t members = u->members < u->team ? u->team : u->members;
    swarmhh_telemetry_mab_update_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .interval = (int32_t)(u->interval > 0x7FFFFFFFu ? 0x7FFFFFFFu : u->interval),
        .heuristic = (int8_t)ran,
        .reward_local = u->f,
        .reward = u->r,
        .team = count8(u->team),
        .members = count8(members),
    };
    emit(hal, PROTO_TYPE_MAB_UPDATE, &m);
}

void telemetry_dqn_transition(const hal_t *hal, uint32_t now_ms, const ctrl_iteration_t *it, uint32_t model_sequence)
{
    swarmhh_telemetry_dqn_transition_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .iteration = (int32_t)(it->iteration > 0x7FFFFFFFu ? 0x7FFFFFFFu : it->iteration),
        .state = (int16_t)it->state,
        .choice = (int8_t)it->heuristic, /* the set index (dqn) or the action (dqn:actions) */
        .actions = it->actions ? 1 : 0,
        .reward = it->r,
        .next_state = (int16_t)it->next_state,
        .stretch = (int16_t)(it->stretch > 0x7FFFu ? 0x7FFFu : it->stretch),
        .model_sequence = (int32_t)(model_sequence > 0x7FFFFFFFu ? 0x7FFFFFFFu : model_sequence),
    };
    emit(hal, PROTO_TYPE_DQN_TRANSITION, &m);
}

static int32_t clamp_count(uint32_t n) { return (int32_t)(n > 0x7FFFFFFFu ? 0x7FFFFFFFu : n); }

void telemetry_radio_rx(const hal_t *hal, uint32_t now_ms, uint32_t rejected,
                        const uint32_t by_status[PROTO_FRAME_STATUS_COUNT])
{
    swarmhh_telemetry_radio_rx_t m = {
        .time_ms = (int64_t)now_ms,
        .robot_id = (int16_t)hal_robot_id(hal),
        .rejected = clamp_count(rejected),
    };
    for (size_t i = 1; i < PROTO_FRAME_STATUS_COUNT; i++) { /* [0] is ok: never a refusal */
        m.by_status[i] = clamp_count(by_status[i]);
    }
    emit(hal, PROTO_TYPE_RADIO_RX, &m);
}
