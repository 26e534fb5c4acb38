/* hh_team_msg_t ↔ team_t, advice ↔ q_score_t (see q_radio.h). */
#include "controller/q_radio.h"

#include <string.h>

/* team_t.kind for each hh_team_kind_t, in its order. */
static const int8_t kind_wire[HH_TEAM_KIND_COUNT] = {
    [HH_TEAM_CALL] = SWARMHH_RADIO_TEAM_T_KIND_CALL,
    [HH_TEAM_JOIN] = SWARMHH_RADIO_TEAM_T_KIND_JOIN,
    [HH_TEAM_SHARE] = SWARMHH_RADIO_TEAM_T_KIND_SHARE,
    [HH_TEAM_LEAVE] = SWARMHH_RADIO_TEAM_T_KIND_LEAVE,
};

bool q_radio_team_message(const hh_team_msg_t *m, const bhv_set_t *set, uint16_t sender, proto_msg_t *out)
{
    if (m->heuristic >= set->count || (unsigned)m->kind >= (unsigned)HH_TEAM_KIND_COUNT) {
        return false;
    }
    proto_msg_t msg;
    memset(&msg, 0, sizeof msg);
    swarmhh_radio_team_t *t = &msg.team;
    t->sender_id = (int16_t)sender;
    t->kind = kind_wire[m->kind];
    t->heuristic = (int8_t)set->ids[m->heuristic];
    t->recipient = m->kind == HH_TEAM_JOIN ? (int16_t)m->to : (int16_t)-1;
    t->reward = m->kind == HH_TEAM_SHARE ? m->reward : 0.0f;
    *out = msg;
    return true;
}

bool q_radio_team_from(const swarmhh_radio_team_t *t, const bhv_set_t *set, hh_team_msg_t *m)
{
    const int h = bhv_set_index_of(set, (bhv_id_t)t->heuristic);
    if (h < 0) {
        return false;
    }
    hh_team_kind_t kind = HH_TEAM_KIND_COUNT;
    for (int k = 0; k < (int)HH_TEAM_KIND_COUNT; ++k) {
        if (kind_wire[k] == t->kind) {
            kind = (hh_team_kind_t)k;
        }
    }
    if (kind == HH_TEAM_KIND_COUNT) {
        return false;
    }
    *m = (hh_team_msg_t){ .kind = kind,
                          .from = (uint16_t)t->sender_id,
                          .to = kind == HH_TEAM_JOIN ? (uint16_t)t->recipient : HH_TEAM_TO_ALL,
                          .heuristic = (uint8_t)h,
                          .reward = t->reward };
    return true;
}

void q_radio_advice_message(uint16_t sender, uint16_t s, const float *row, uint8_t k, proto_msg_t *out)
{
    memset(out, 0, sizeof *out);
    swarmhh_radio_q_score_t *q = &out->q_score;
    q->sender_id = (int16_t)sender;
    q->state = (int16_t)s;
    const uint8_t n = k > SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX ? (uint8_t)SWARMHH_RADIO_Q_SCORE_T_Q_SCORES_MAX : k;
    q->count = (int8_t)(row != NULL ? n : 0u);
    for (uint8_t i = 0; row != NULL && i < n; ++i) {
        q->q_scores[i] = row[i];
    }
    q->reward = 0.0f;
}
