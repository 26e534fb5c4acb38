/* hh_msg_t ↔ voting_t / heuristic_score_t frames (see group_radio.h). */
#include "controller/group_radio.h"

#include <string.h>

#include "swarmhh/proto/frame.h"

_Static_assert(HH_BANDIT_ARMS_MAX == SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX,
               "a score row is one heuristic_score_t");

bool group_radio_message(const hh_msg_t *m, const bhv_set_t *set, uint16_t sender, proto_type_t *type,
                         proto_msg_t *out)
{
    proto_msg_t msg;
    memset(&msg, 0, sizeof msg);
    proto_type_t t;
    switch (m->kind) {
    case HH_MSG_PROPOSE:
    case HH_MSG_VOTE:
    case HH_MSG_FINAL: {
        if (m->heuristic >= set->count) {
            return false;
        }
        swarmhh_radio_voting_t *v = &msg.voting;
        t = PROTO_TYPE_VOTING;
        v->sender_id = (int16_t)sender;
        v->is_proposing = m->kind == HH_MSG_VOTE ? 0 : 1;
        v->candidate_heuristic = (int8_t)set->ids[m->heuristic];
        v->verdict = m->kind == HH_MSG_PROPOSE ? SWARMHH_RADIO_VOTING_T_VERDICT_NONE
                     : m->kind == HH_MSG_FINAL ? SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT
                     : m->accept               ? SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT
                                               : SWARMHH_RADIO_VOTING_T_VERDICT_REJECT;
        v->weight = m->weight;
        break;
    }
    case HH_MSG_SCORE_REQUEST:
    case HH_MSG_SCORE_REPLY: {
        if (m->count > SWARMHH_RADIO_HEURISTIC_SCORE_T_SCORES_MAX) {
            return false;
        }
        swarmhh_radio_heuristic_score_t *s = &msg.heuristic_score;
        t = PROTO_TYPE_HEURISTIC_SCORE;
        s->sender_id = (int16_t)sender;
        s->is_proposing = m->kind == HH_MSG_SCORE_REQUEST ? 1 : 0;
        s->count = (int8_t)m->count;
        for (uint8_t i = 0; i < m->count; ++i) {
            s->scores[i] = m->scores[i];
        }
        break;
    }
    case HH_MSG_KIND_COUNT:
    default:
        return false;
    }
    *type = t;
    *out = msg;
    return true;
}

bool group_radio_encode(const hh_msg_t *m, const bhv_set_t *set, uint16_t sender, uint16_t seq,
                        uint8_t *frame, size_t cap, size_t *len)
{
    proto_type_t type;
    proto_msg_t msg;
    if (!group_radio_message(m, set, sender, &type, &msg)) {
        return false;
    }
    const proto_frame_header_t hdr = proto_frame_header_for(type, sender, seq);
    return proto_frame_encode(&hdr, &msg, frame, cap, len) == PROTO_FRAME_OK;
}

bool group_radio_decode(const uint8_t *frame, size_t len, const bhv_set_t *set, hh_msg_t *m)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    if (proto_frame_decode(frame, len, &hdr, &msg) != PROTO_FRAME_OK) {
        return false;
    }
    return group_radio_from(&hdr, &msg, set, m);
}

bool group_radio_from(const proto_frame_header_t *frame_hdr, const proto_msg_t *frame_msg, const bhv_set_t *set,
                      hh_msg_t *m)
{
    const proto_frame_header_t hdr = *frame_hdr;
    const proto_msg_t msg = *frame_msg;
    hh_msg_t out;
    memset(&out, 0, sizeof out);
    out.sender = hdr.sender_id;
    out.to = HH_BROADCAST;
    if (hdr.type == PROTO_TYPE_VOTING) {
        const swarmhh_radio_voting_t *v = &msg.voting;
        const int arm = bhv_set_index_of(set, (bhv_id_t)v->candidate_heuristic);
        if (arm < 0) {
            return false;
        }
        if (v->is_proposing) {
            if (v->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_NONE) {
                out.kind = HH_MSG_PROPOSE;
            } else if (v->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT) {
                out.kind = HH_MSG_FINAL;
            } else {
                return false; /* a proposer never rejects */
            }
        } else {
            if (v->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_NONE) {
                return false; /* a reply carries a verdict */
            }
            out.kind = HH_MSG_VOTE;
            out.accept = v->verdict == SWARMHH_RADIO_VOTING_T_VERDICT_ACCEPT;
        }
        out.heuristic = (uint8_t)arm;
        out.weight = v->weight;
    } else if (hdr.type == PROTO_TYPE_HEURISTIC_SCORE) {
        const swarmhh_radio_heuristic_score_t *s = &msg.heuristic_score;
        if (s->count != (int8_t)set->count) {
            return false;
        }
        out.kind = s->is_proposing ? HH_MSG_SCORE_REQUEST : HH_MSG_SCORE_REPLY;
        out.count = (uint8_t)s->count;
        for (uint8_t i = 0; i < out.count; ++i) {
            out.scores[i] = s->scores[i];
        }
    } else {
        return false;
    }
    *m = out;
    return true;
}
