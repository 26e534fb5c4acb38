/* The group-decision state machine: voting (Fig. 4.2) and score exchange (Fig. 4.12). */
#include "hh_decision.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "hh_group.h"

hh_decision_config_t hh_decision_default_config(void)
{
    return (hh_decision_config_t){
        .decide = HH_DECIDE_VOTE,
        .select = HH_SELECT_RW,  /* §4.4.2: neighbours "run RW selections" */
        .delta = 0.5f,           /* Table 4.2 */
        .reply_window_ms = 256u, /* Table 7.3: score-exchange consensus 0.256 s */
        /* ~8 windows of silence: the leader speaks once per window, so a
         * live leader is only given up on after 7 lost leads in a row. */
        .give_up_ms = 2000u,
        .settle_ms = 2000u,      /* as give_up_ms: a straggler's FINAL still lands */
        /* 32 rounds × 256 ms ≈ 8 s, a fifth of T = 40 s (Table 4.2); Table 7.3
         * reports voting taking 4-65 s, so unbounded rounds could eat T. */
        .max_rounds = 32u,
        .final_repeats = 3u,     /* a peer misses all three at 20 % loss 0.8 % of the time */
    };
}

void hh_decision_init(hh_decision_t *d, const hh_decision_config_t *cfg, uint16_t self_id)
{
    memset(d, 0, sizeof *d);
    d->cfg = *cfg;
    if (d->cfg.decide >= HH_DECIDE_COUNT) {
        d->cfg.decide = HH_DECIDE_VOTE;
    }
    if (d->cfg.max_rounds < 1u) {
        d->cfg.max_rounds = 1u;
    }
    if (d->cfg.final_repeats < 1u) {
        d->cfg.final_repeats = 1u;
    }
    d->self_id = self_id;
    d->state = HH_DECISION_IDLE;
}

/* Wrap-safe "now has reached t". */
static bool hh_reached(uint32_t now_ms, uint32_t t_ms)
{
    return (int32_t)(now_ms - t_ms) >= 0;
}

/* An unknown (non-finite) weight ranks below every real one. */
static float hh_sanitise(float w)
{
    return isfinite(w) ? w : -FLT_MAX;
}

static bool hh_voting(const hh_decision_t *d)
{
    return d->cfg.decide == HH_DECIDE_VOTE;
}

/* Does lead (wa, a) outrank lead (wb, b)? §4.2.4: the highest weight; equal
 * weights, and score modes (heuristic_score_t has no weight), the lower id. */
static bool hh_outranks(const hh_decision_t *d, float wa, uint16_t a, float wb, uint16_t b)
{
    if (hh_voting(d) && wa != wb) {
        return wa > wb;
    }
    return a < b;
}

static void hh_push(hh_decision_t *d, const hh_msg_t *m)
{
    if (d->out_len >= HH_DECISION_OUTBOX_MAX) {
        d->dropped++; /* invariant 5: drop with a counter */
        return;
    }
    d->outbox[(d->out_head + d->out_len) % HH_DECISION_OUTBOX_MAX] = *m;
    d->out_len++;
}

static hh_msg_t hh_msg(const hh_decision_t *d, hh_msg_kind_t kind)
{
    hh_msg_t m;
    memset(&m, 0, sizeof m);
    m.kind = kind;
    m.sender = d->self_id;
    m.to = HH_BROADCAST;
    return m;
}

static void hh_push_row(const hh_bandit_t *b, hh_msg_t *m)
{
    float row[HH_BANDIT_ARMS_MAX];
    hh_bandit_values(b, row); /* the scores, with M under ucb_every_arm */
    m->count = hh_bandit_count(b);
    memcpy(m->scores, row, (size_t)m->count * sizeof m->scores[0]);
}

/* PROPOSE(H_c, weight) or SCORE_REQUEST(own row). */
static void hh_push_lead(hh_decision_t *d, const hh_bandit_t *b)
{
    hh_msg_t m = hh_msg(d, hh_voting(d) ? HH_MSG_PROPOSE : HH_MSG_SCORE_REQUEST);
    if (hh_voting(d)) {
        m.heuristic = d->candidate;
        m.weight = d->weight;
    } else {
        hh_push_row(b, &m);
    }
    hh_push(d, &m);
}

static void hh_push_final(hh_decision_t *d)
{
    hh_msg_t m = hh_msg(d, HH_MSG_FINAL);
    m.heuristic = d->adopted;
    m.weight = d->final_weight;
    hh_push(d, &m);
}

/* One answer per peer and round: a duplicate is not counted again. */
static bool hh_answer_is_new(hh_decision_t *d, uint16_t sender)
{
    for (uint8_t i = 0; i < d->answers; ++i) {
        if (d->answer_ids[i] == sender) {
            return false;
        }
    }
    return d->answers < HH_DECISION_PEERS_MAX;
}

static void hh_record_row(hh_decision_t *d, uint16_t sender, const float *row, uint8_t k)
{
    if (hh_answer_is_new(d, sender)) {
        d->answer_ids[d->answers] = sender;
        memcpy(d->rows[d->answers], row, (size_t)k * sizeof row[0]);
        d->answers++;
    }
}

static void hh_begin_round(hh_decision_t *d, const hh_bandit_t *b, uint32_t now_ms)
{
    d->answers = 0u;
    d->accepts = 0u;
    d->reasserted = false;
    d->reassert_due = false;
    d->deadline_ms = now_ms + d->cfg.reply_window_ms;
    if (!hh_voting(d)) { /* Eq. 4.7 / 4.8 run over the requester's row too */
        float row[HH_BANDIT_ARMS_MAX];
        hh_bandit_values(b, row);
        hh_record_row(d, d->self_id, row, hh_bandit_count(b));
    }
}

/* A result: who it came from ranks it for the settle period. */
static void hh_set_result(hh_decision_t *d, uint8_t heuristic, uint32_t now_ms, bool ranked,
                          uint16_t from, float weight)
{
    d->state = HH_DECISION_IDLE;
    d->result_ready = true;
    d->result = heuristic;
    d->result_consensus_ms = now_ms - d->started_ms;
    d->settling = true;
    d->adopted_ranked = ranked;
    d->adopted = heuristic;
    d->adopted_id = from;
    d->adopted_weight = weight;
    d->adopted_ms = now_ms;
    d->finals_left = 0u;
}

/* This robot led and decided: announce FINAL (Fig. 4.2 / 4.12, last arrow). */
static void hh_decide(hh_decision_t *d, uint8_t heuristic, uint32_t now_ms)
{
    hh_set_result(d, heuristic, now_ms, true, d->self_id, d->weight);
    d->final_weight = d->weight;
    hh_push_final(d);
    d->finals_left = (uint8_t)(d->cfg.final_repeats - 1u);
}

/* Answer the leader: VOTE d_n (accept iff my own selection is the candidate)
 * or SCORE_REPLY with my row (§4.4.2). */
static void hh_answer(hh_decision_t *d, const hh_bandit_t *b, const hh_msg_t *lead, float w,
                      uint32_t random_word)
{
    hh_msg_t m = hh_msg(d, hh_voting(d) ? HH_MSG_VOTE : HH_MSG_SCORE_REPLY);
    m.to = lead->sender;
    if (hh_voting(d)) {
        m.heuristic = lead->heuristic;
        m.accept = hh_bandit_select(b, d->cfg.select, random_word) == lead->heuristic;
        m.weight = w; /* the proposal this verdict answers */
    } else {
        hh_push_row(b, &m);
    }
    hh_push(d, &m);
}

static void hh_follow(hh_decision_t *d, const hh_bandit_t *b, const hh_msg_t *lead, float w,
                      uint32_t now_ms, uint32_t random_word)
{
    if (d->state == HH_DECISION_IDLE) {
        d->started_ms = now_ms; /* involved from the first lead heard */
    }
    d->state = HH_DECISION_FOLLOWING;
    d->settling = false;
    d->finals_left = 0u;
    d->leader_id = lead->sender;
    d->leader_weight = w;
    d->give_up_at_ms = now_ms + d->cfg.give_up_ms;
    hh_answer(d, b, lead, w, random_word);
}

static bool hh_settling(const hh_decision_t *d, uint32_t now_ms)
{
    return d->settling && !hh_reached(now_ms, d->adopted_ms + d->cfg.settle_ms);
}

/* PROPOSE or SCORE_REQUEST from a peer. */
static void hh_on_lead(hh_decision_t *d, const hh_bandit_t *b, const hh_msg_t *m, float w,
                       uint32_t now_ms, uint32_t random_word)
{
    switch (d->state) {
    case HH_DECISION_LEADING:
        if (hh_outranks(d, w, m->sender, d->weight, d->self_id)) {
            hh_follow(d, b, m, w, now_ms, random_word); /* stand down, evaluate */
            return;
        }
        if (!hh_voting(d)) { /* its request carries its row: use it */
            hh_record_row(d, m->sender, m->scores, m->count);
        }
        /* Tell the lower-ranked lead it lost: once per round, and at the
         * next tick, so a robot that stands down for a higher lead heard in
         * the same tick sends nothing. */
        d->reassert_due = !d->reasserted;
        return;
    case HH_DECISION_FOLLOWING:
        if (m->sender == d->leader_id) { /* a new round (or a duplicate): answer again */
            d->give_up_at_ms = now_ms + d->cfg.give_up_ms;
            d->leader_weight = w;
            hh_answer(d, b, m, w, random_word);
        } else if (hh_outranks(d, w, m->sender, d->leader_weight, d->leader_id)) {
            hh_follow(d, b, m, w, now_ms, random_word);
        }
        return;
    case HH_DECISION_IDLE:
    case HH_DECISION_STATE_COUNT:
    default:
        if (hh_settling(d, now_ms) && d->adopted_ranked &&
            !hh_outranks(d, w, m->sender, d->adopted_weight, d->adopted_id)) {
            /* A straggler of the decision just made. The winner announces
             * it once more (its FINAL carries the winner's rank, which the
             * straggler will yield to); everyone else stays quiet. */
            if (d->adopted_id == d->self_id && d->finals_left == 0u) {
                d->finals_left = 1u;
            }
            return;
        }
        hh_follow(d, b, m, w, now_ms, random_word);
        return;
    }
}

static void hh_on_final(hh_decision_t *d, const hh_msg_t *m, float w, uint32_t now_ms)
{
    bool adopt = false;
    switch (d->state) {
    case HH_DECISION_LEADING:
        adopt = hh_outranks(d, w, m->sender, d->weight, d->self_id);
        break;
    case HH_DECISION_FOLLOWING:
        adopt = m->sender == d->leader_id ||
                hh_outranks(d, w, m->sender, d->leader_weight, d->leader_id);
        break;
    case HH_DECISION_IDLE:
    case HH_DECISION_STATE_COUNT:
    default:
        if (!hh_settling(d, now_ms)) {
            d->started_ms = now_ms; /* a decision this robot heard nothing else of */
            adopt = true;
        } else if (!d->adopted_ranked ||
                   hh_outranks(d, w, m->sender, d->adopted_weight, d->adopted_id)) {
            if (m->heuristic != d->adopted) {
                d->started_ms = d->adopted_ms - d->result_consensus_ms;
                adopt = true; /* a correction: a higher-ranked decision */
            } else { /* same heuristic: remember the higher rank, no new result */
                d->adopted_ranked = true;
                d->adopted_id = m->sender;
                d->adopted_weight = w;
            }
        }
        break;
    }
    if (adopt) {
        hh_set_result(d, m->heuristic, now_ms, true, m->sender, w);
    }
}

void hh_decision_start(hh_decision_t *d, const hh_bandit_t *b, float weight, uint32_t now_ms,
                       uint32_t random_word)
{
    if (d->state != HH_DECISION_IDLE) {
        return; /* the decision under way will give this robot its result */
    }
    d->state = HH_DECISION_LEADING;
    d->started_ms = now_ms;
    d->settling = false;
    d->finals_left = 0u;
    d->weight = hh_sanitise(weight);
    d->round = 1u;
    d->forced = false;
    d->candidate = hh_bandit_select(b, d->cfg.select, random_word); /* H_c, Alg. 3 line 9 */
    hh_begin_round(d, b, now_ms);
    hh_push_lead(d, b);
}

void hh_decision_receive(hh_decision_t *d, const hh_bandit_t *b, const hh_msg_t *m,
                         uint32_t now_ms, uint32_t random_word)
{
    if (m->sender == d->self_id || (m->to != HH_BROADCAST && m->to != d->self_id) ||
        m->kind >= HH_MSG_KIND_COUNT) {
        return;
    }
    const bool score_msg = m->kind == HH_MSG_SCORE_REQUEST || m->kind == HH_MSG_SCORE_REPLY;
    if (score_msg == hh_voting(d) && m->kind != HH_MSG_FINAL) {
        return; /* the other family: the swarm runs one decision method */
    }
    if (score_msg ? m->count != hh_bandit_count(b) : m->heuristic >= hh_bandit_count(b)) {
        return; /* not this repository's size */
    }
    const float w = hh_voting(d) ? hh_sanitise(m->weight) : 0.0f;
    switch (m->kind) {
    case HH_MSG_PROPOSE:
    case HH_MSG_SCORE_REQUEST:
        hh_on_lead(d, b, m, w, now_ms, random_word);
        break;
    case HH_MSG_VOTE: /* counts for the active proposer of that very proposal */
        if (d->state == HH_DECISION_LEADING && m->heuristic == d->candidate && w == d->weight &&
            hh_answer_is_new(d, m->sender)) {
            d->answer_ids[d->answers++] = m->sender;
            d->accepts = (uint8_t)(d->accepts + (m->accept ? 1u : 0u));
        }
        break;
    case HH_MSG_SCORE_REPLY:
        if (d->state == HH_DECISION_LEADING) {
            hh_record_row(d, m->sender, m->scores, m->count);
        }
        break;
    case HH_MSG_FINAL:
        hh_on_final(d, m, w, now_ms);
        break;
    case HH_MSG_KIND_COUNT:
    default:
        break;
    }
}

/* The leader's window ended. */
static void hh_close_window(hh_decision_t *d, const hh_bandit_t *b, uint32_t now_ms,
                            uint32_t random_word)
{
    const uint8_t k = hh_bandit_count(b);
    switch (d->cfg.decide) {
    case HH_DECIDE_MAXSUM:
        hh_decide(d, hh_group_max_sum(&d->rows[0][0], d->answers, k, HH_BANDIT_ARMS_MAX,
                                     hh_bandit_ties_random(b), random_word), now_ms);
        return;
    case HH_DECIDE_MAXMIN:
        hh_decide(d, hh_group_max_min(&d->rows[0][0], d->answers, k, HH_BANDIT_ARMS_MAX,
                                     hh_bandit_ties_random(b), random_word), now_ms);
        return;
    case HH_DECIDE_VOTE:
    case HH_DECIDE_COUNT:
    default:
        /* Eq. 4.6; no replies at all accepts (decide alone); after
         * max_rounds rejected rounds the candidate is forced. */
        if (hh_group_accepts(d->accepts, d->answers, d->cfg.delta) ||
            d->round >= d->cfg.max_rounds) {
            d->forced = !hh_group_accepts(d->accepts, d->answers, d->cfg.delta);
            hh_decide(d, d->candidate, now_ms);
            return;
        }
        d->round++; /* rejected: select again and re-propose (§4.2.4) */
        d->candidate = hh_bandit_select(b, d->cfg.select, random_word);
        hh_begin_round(d, b, now_ms);
        hh_push_lead(d, b);
        return;
    }
}

void hh_decision_tick(hh_decision_t *d, const hh_bandit_t *b, uint32_t now_ms,
                      uint32_t random_word)
{
    if (d->finals_left > 0u) {
        d->finals_left--;
        hh_push_final(d);
    }
    if (d->settling && !hh_settling(d, now_ms)) {
        d->settling = false;
    }
    if (d->state == HH_DECISION_LEADING && hh_reached(now_ms, d->deadline_ms)) {
        hh_close_window(d, b, now_ms, random_word);
    } else if (d->state == HH_DECISION_LEADING && d->reassert_due) {
        d->reassert_due = false;
        d->reasserted = true;
        hh_push_lead(d, b);
    } else if (d->state == HH_DECISION_FOLLOWING && hh_reached(now_ms, d->give_up_at_ms)) {
        /* The leader fell silent: fall back on this robot's own selection,
         * ranked below everyone so any FINAL still heard replaces it. */
        hh_set_result(d, hh_bandit_select(b, d->cfg.select, random_word), now_ms, false,
                      d->self_id, -FLT_MAX);
    }
}

bool hh_decision_pop(hh_decision_t *d, hh_msg_t *out)
{
    if (d->out_len == 0u) {
        return false;
    }
    *out = d->outbox[d->out_head];
    d->out_head = (uint8_t)((d->out_head + 1u) % HH_DECISION_OUTBOX_MAX);
    d->out_len--;
    return true;
}

bool hh_decision_take_result(hh_decision_t *d, uint8_t *heuristic, uint32_t *consensus_ms)
{
    if (!d->result_ready) {
        return false;
    }
    d->result_ready = false;
    *heuristic = d->result;
    *consensus_ms = d->result_consensus_ms;
    return true;
}

bool hh_decision_take(hh_decision_t *d, hh_decision_result_t *r)
{
    if (!d->result_ready) {
        return false;
    }
    const bool own = d->adopted_ranked && d->adopted_id == d->self_id;
    /* Score exchange counts the leader's own row among the answers. */
    const uint8_t peers = own && !hh_voting(d) && d->answers > 0u ? (uint8_t)(d->answers - 1u) : d->answers;
    /* Forced only if it led this result (own) by the cap: Eq. 4.6 unmet
     * over ≥ 1 reply (no replies at all meets it vacuously: ALONE). */
    r->how = !d->adopted_ranked ? HH_RESULT_ALONE
             : !own             ? HH_RESULT_ADOPTED
             : d->forced        ? HH_RESULT_FORCED
             : peers > 0u       ? HH_RESULT_LED
                                : HH_RESULT_ALONE;
    r->rounds = own ? (hh_voting(d) ? d->round : 1u) : 0u;
    r->leader = d->adopted_id;
    return hh_decision_take_result(d, &r->heuristic, &r->consensus_ms);
}

hh_decision_state_t hh_decision_state(const hh_decision_t *d)
{
    return d->state;
}

uint16_t hh_decision_round(const hh_decision_t *d)
{
    return d->round;
}

uint32_t hh_decision_dropped(const hh_decision_t *d)
{
    return d->dropped;
}
