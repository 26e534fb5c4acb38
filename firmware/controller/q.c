/* The Q controller: tabular Q over heuristics with teaming and advising on
 * the robot (see controller/q.h). */
#include "controller/q.h"

#include <string.h>

#include "controller/mab.h"
#include "controller/q_radio.h"

ctrl_q_config_t ctrl_q_default_config(void)
{
    ctrl_q_config_t cfg = {
        .table = hh_qtable_default_config(),
        .state = q_state_default_config(),
        .teaming = true,
        .team = hh_team_default_config(),
        .share_window_ms = 150u, /* three control ticks; not in the thesis */
        .advising = false,
        .advice = hh_advice_default_config(),
        .reward_scale_mps = CTRL_MAB_PERCENT_SCALE_MPS, /* Eq. 3.4 in percent, as the MAB's */
        .hold_max_ms = 180000u, /* not in the thesis: twice a line's 60-90 s from dock to far side */
        .hold_gap_ms = 60000u,  /* not in the thesis: a gap within 15 m at V_max */
    };
    cfg.table.q_initial = CTRL_Q_INITIAL; /* Alg. 11 line 2 gives no value: q.h */
    return cfg;
}

ctrl_q_counters_t ctrl_q_counts(const ctrl_q_t *q) { return q->counters; }

bool ctrl_q_env_fits(const ctrl_env_t *env, uint8_t k)
{
    const ctrl_storage_t *st = &env->storage;
    return env->q != NULL && st->values != NULL && st->counts != NULL && st->values_len >= HH_QTABLE_VALUES(k) &&
           st->counts_len >= HH_QTABLE_STATES && env->sense != NULL && env->neighbours != NULL;
}

uint16_t ctrl_q_observe(const ctrl_env_t *env)
{
    return q_state_encode(&env->q->state, env->sense, env->neighbours, env->organism); /* Table 5.1 */
}

static bool q_valid(const ctrl_env_t *env)
{
    return ctrl_set_valid(env->set) && env->set->count <= HH_QTABLE_HEURISTICS_MAX &&
           ctrl_q_env_fits(env, env->set->count);
}

static uint16_t observe(const ctrl_env_t *env) { return ctrl_q_observe(env); }

static void send(ctrl_q_t *q, const ctrl_env_t *env, proto_type_t type, const proto_msg_t *msg)
{
    if (env->radio.send(env->radio.owner, type, msg) != HAL_OK) {
        q->tx_failed++;
    }
}

static void transmit_team(ctrl_q_t *q, const ctrl_env_t *env)
{
    hh_team_msg_t m;
    while (hh_team_pop(&q->team, &m)) {
        proto_msg_t msg;
        if (!q_radio_team_message(&m, env->set, q->self, &msg)) {
            q->tx_failed++;
            continue;
        }
        send(q, env, PROTO_TYPE_TEAM, &msg);
    }
}

/* The team for the heuristic now chosen (leaving any other, §5.2). */
static void team_follow(ctrl_q_t *q, const ctrl_env_t *env, uint32_t now_ms)
{
    if (env->q->teaming) {
        hh_team_set(&q->team, q->running, bhv_cooperative(env->set->ids[q->running]), now_ms);
    }
}

void ctrl_q_begin(ctrl_q_t *q, const ctrl_env_t *env)
{
    memset(q, 0, sizeof *q);
    q->self = hal_robot_id(env->hal);
    hh_team_init(&q->team, &env->q->team, q->self);
    q->state = observe(env);
}

bhv_id_t ctrl_q_started(ctrl_q_t *q, const ctrl_env_t *env, uint8_t first)
{
    q->running = first;
    team_follow(q, env, env->sense->now_ms);
    transmit_team(q, env);
    return env->set->ids[q->running];
}

static bhv_id_t q_init(void *state, const ctrl_env_t *env)
{
    ctrl_q_t *q = state;
    ctrl_q_begin(q, env);
    const uint8_t k = env->set->count;
    (void)hh_qtable_init(&q->table, &env->q->table, k, env->storage.values, env->storage.values_len,
                         env->storage.counts, env->storage.counts_len); /* sizes checked by valid */
    /* Alg. 11 lines 4-8 */
    return ctrl_q_started(q, env, hh_qtable_select(&q->table, q->state, hal_random_u32(env->hal)));
}

/* Whether the iteration ending now keeps the running heuristic (q.h's
 * held heuristics): locked, or engaged within the hold's cap. Pure, so
 * that the advice gate (q_interval_end) and the choice (finish) read the
 * same rule. */
typedef enum { HOLD_NO, HOLD_KEEP, HOLD_CAP } hold_t;

static hold_t hold_due(const ctrl_q_t *q, const ctrl_env_t *env, bool locked, uint32_t now_ms)
{
    if (locked) {
        return HOLD_KEEP;
    }
    if (!env->engaged || env->q->hold_max_ms == 0u || q->cap_spent) {
        return HOLD_NO;
    }
    if (q->held_n == 0u && env->gap_age_ms > env->q->hold_gap_ms) {
        return HOLD_NO; /* no gap in sight: nothing to cross */
    }
    if (q->held_n > 0u && (uint32_t)(now_ms - q->held_since_ms) >= env->q->hold_max_ms) {
        return HOLD_CAP;
    }
    return HOLD_KEEP;
}

/* hold_due, and what it does to the cap: spent at the cap, restored when
 * the engagement ends. */
static bool held(ctrl_q_t *q, const ctrl_env_t *env, bool locked, uint32_t now_ms, bool *capped)
{
    const hold_t h = hold_due(q, env, locked, now_ms);
    *capped = h == HOLD_CAP;
    if (!locked && !env->engaged) {
        q->cap_spent = false;
    }
    if (h == HOLD_CAP) {
        q->counters.hold_capped++;
        q->cap_spent = true;
    }
    return h == HOLD_KEEP;
}

void ctrl_q_close(ctrl_q_t *q, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_q_outcome_t *c)
{
    q->waiting = false;
    uint8_t n = 0u;
    float r = q->r_u;
    if (q->shared) {
        r = hh_team_average(&q->team, q->r_u, now_ms, &n); /* line 13 */
    }
    q->counters.iterations++;
    if (n > 0u) {
        q->counters.team_updates++;
    }
    bool capped = false;
    const bool keep = held(q, env, locked, now_ms, &capped);
    if (keep && q->held_n == 0u) {
        q->held_since_ms = now_ms; /* the hold's cap counts from its first kept choice */
    }
    q->held_sum += r;
    q->held_n = q->held_n < UINT16_MAX ? (uint16_t)(q->held_n + 1u) : q->held_n;
    float learnt = r;
    uint16_t stretch = 0u; /* held: no update */
    if (!keep) {
        stretch = q->held_n;
        learnt = q->held_sum / (float)q->held_n; /* r itself unless a held stretch ends here */
        q->counters.updates++;
        if (q->held_n > 1u) {
            q->counters.episodes++;
        }
        q->held_sum = 0.0f;
        q->held_n = 0u;
    }
    *c = (ctrl_q_outcome_t){ .s = q->state,
                           .s_next = q->next_state,
                           .ran = q->ran,
                           .r = learnt,
                           .stretch = stretch,
                           .keep = keep,
                           .capped = capped,
                           .team = n };
}

void ctrl_q_chosen(ctrl_q_t *q, const ctrl_env_t *env, const ctrl_q_outcome_t *c, uint8_t next,
                   const ctrl_q_advice_seen_t *advice, float epsilon, uint32_t now_ms, ctrl_answer_t *out)
{
    if (c->keep) {
        q->counters.locked_kept++;
    }
    if (advice->advised) {
        q->counters.advised++;
    }
    if (next != c->ran) {
        q->cap_spent = false; /* left: a new engagement may be held */
    }
    if (!c->keep) {
        q->state = c->s_next;
    }
    q->running = next;
    q->decisions++;
    const uint8_t given = q->given; /* answers given since the last iteration */
    q->given = 0u;
    team_follow(q, env, now_ms);

    out->apply = true;
    out->next = env->set->ids[next];
    out->iterated = true;
    out->iteration = (ctrl_iteration_t){ .iteration = q->counters.iterations - 1u,
                                         .state = c->s,
                                         .next_state = c->s_next,
                                         .heuristic = c->ran,
                                         .chosen = next,
                                         .r_u = q->r_u,
                                         .r = c->r,
                                         .team = c->team,
                                         .members = hh_team_size(&q->team),
                                         .asked = advice->asked,
                                         .answers = advice->answers,
                                         .advised = advice->advised,
                                         .given = given,
                                         .locked = c->keep,
                                         .stretch = c->stretch,
                                         .capped = c->capped,
                                         .epsilon = epsilon };
}

/* Alg. 11 lines 11-17 and the choice of the next heuristic (lines 4-8, or
 * Alg. 12's over advice); the running one while it is held. A stretch
 * of held iterations and the one that ends it make one update, applied
 * once per iteration of the stretch (q.h). */
static void finish(ctrl_q_t *q, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_outcome_t c;
    ctrl_q_close(q, env, locked, now_ms, &c);
    for (uint16_t k = 0u; k < c.stretch; ++k) {
        (void)hh_qtable_update(&q->table, c.s, c.ran, c.r, c.s_next); /* Eq. 5.6, line 14 or 16 */
    }
    ctrl_q_advice_seen_t advice = { .asked = q->request.open, .answers = q->request.answers, .advised = false };
    uint8_t next;
    const uint32_t word = hal_random_u32(env->hal);
    if (c.keep) {
        next = c.ran; /* §5.4.2 and q.h: a held heuristic is kept, its choice state s with it */
        q->request.open = false;
    } else if (advice.asked) {
        next = hh_advice_choose(&q->request, &q->table, word, &advice.advised); /* Alg. 12 lines 12-24 */
    } else {
        next = hh_qtable_select(&q->table, c.s_next, word); /* Alg. 11 lines 4-8 */
    }
    ctrl_q_chosen(q, env, &c, next, &advice, hh_qtable_epsilon(&q->table), now_ms, out);
}

/* An iteration ended (Alg. 11 line 10): observe s' and r_u, share r_u with
 * the team, maybe ask for advice; finish now unless something is awaited. */
bool ctrl_q_open(ctrl_q_t *q, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked, uint32_t now_ms)
{
    const int h = bhv_set_index_of(env->set, ran);
    q->ran = h >= 0 ? (uint8_t)h : q->running;
    q->r_u = f_mps / env->q->reward_scale_mps;
    q->next_state = observe(env);
    uint32_t wait_ms = 0u;
    q->shared = env->q->teaming && q->team.heuristic == q->ran && hh_team_share(&q->team, q->r_u, now_ms);
    if (q->shared) {
        wait_ms = env->q->share_window_ms;
    }
    q->request.open = false;
    /* No advice for a choice the hold makes (Alg. 12 asks only to choose).
     * The choice is made when the windows close, up to the longer of the
     * two after now: the cap is read at that time (hold_due is monotone in
     * time), so a robot the cap will release asks. An engagement or a lock
     * that begins inside the window is not foreseen: that robot asks, is
     * kept, and its answers are dropped (rare: 1 in 1341 held iterations
     * in an audit's run with hold=40, none at the default). */
    const uint32_t windows_ms = env->q->share_window_ms > env->q->advice.reply_window_ms
                                    ? env->q->share_window_ms
                                    : env->q->advice.reply_window_ms;
    const uint32_t choice_ms = now_ms + (q->shared || env->q->advising ? windows_ms : 0u);
    if (env->q->advising && hold_due(q, env, locked, choice_ms) != HOLD_KEEP && q_state_neighbours(q->next_state) > 0u &&
        hh_advice_should_ask(&env->q->advice, hh_qtable_visits(&q->table, q->next_state),
                             hal_random_u32(env->hal))) {
        hh_advice_open(&q->request, &env->q->advice, q->next_state, now_ms); /* Alg. 12 lines 4-10 */
        proto_msg_t msg;
        q_radio_advice_message(q->self, q->next_state, NULL, 0u, &msg);
        send(q, env, PROTO_TYPE_Q_SCORE, &msg);
        q->counters.asked++;
        wait_ms = env->q->advice.reply_window_ms > wait_ms ? env->q->advice.reply_window_ms : wait_ms;
    }
    transmit_team(q, env);
    if (wait_ms == 0u) {
        return true;
    }
    q->waiting = true;
    q->wait_until_ms = now_ms + wait_ms;
    return false;
}

static void q_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                           uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_t *q = state;
    if (q->waiting) {
        finish(q, env, locked, now_ms, out); /* a window longer than the interval: close it first */
    }
    if (ctrl_q_open(q, env, ran, f_mps, locked, now_ms)) {
        finish(q, env, locked, now_ms, out);
        transmit_team(q, env);
    }
}

/* A request from another robot (Eq. 5.8, 5.9), or an answer to ours. */
static void on_q_score(ctrl_q_t *q, const ctrl_env_t *env, const swarmhh_radio_q_score_t *m, uint32_t now_ms)
{
    if (!env->q->advising) {
        return;
    }
    const uint16_t s = (uint16_t)m->state;
    if (m->count == 0) {
        if (hh_advice_answers(&env->q->advice, &q->table, s)) {
            float row[HH_QTABLE_HEURISTICS_MAX];
            const uint8_t k = hh_qtable_count(&q->table);
            for (uint8_t i = 0; i < k; ++i) {
                row[i] = hh_qtable_q(&q->table, s, i);
            }
            proto_msg_t msg;
            q_radio_advice_message(q->self, s, row, k, &msg);
            send(q, env, PROTO_TYPE_Q_SCORE, &msg);
            q->counters.answered++;
            q->given = q->given < UINT8_MAX ? (uint8_t)(q->given + 1u) : q->given;
        }
        return;
    }
    (void)hh_advice_offer(&q->request, s, m->q_scores, (uint8_t)m->count, hh_qtable_count(&q->table), now_ms,
                          hal_random_u32(env->hal));
}

static void receive(ctrl_q_t *q, const ctrl_env_t *env, uint32_t now_ms)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    while (env->radio.receive(env->radio.owner, &hdr, &msg)) {
        if (hdr.sender_id == q->self) {
            continue; /* our own frame, echoed */
        }
        if (hdr.type == PROTO_TYPE_TEAM) {
            hh_team_msg_t m;
            if (!q_radio_team_from(&msg.team, env->set, &m) || m.from != hdr.sender_id) {
                q->rx_refused++;
                continue;
            }
            if (env->q->teaming) {
                hh_team_receive(&q->team, &m, now_ms);
            }
        } else if (hdr.type == PROTO_TYPE_Q_SCORE && (uint16_t)msg.q_score.sender_id == hdr.sender_id) {
            on_q_score(q, env, &msg.q_score, now_ms);
        } else {
            q->rx_refused++; /* another controller's messages (a MAB's votes) */
        }
    }
}

bool ctrl_q_poll(ctrl_q_t *q, const ctrl_env_t *env, uint32_t now_ms)
{
    receive(q, env, now_ms);
    if (env->q->teaming) {
        hh_team_tick(&q->team, now_ms);
    }
    return q->waiting && (int32_t)(now_ms - q->wait_until_ms) >= 0;
}

void ctrl_q_transmit(ctrl_q_t *q, const ctrl_env_t *env) { transmit_team(q, env); }

static void q_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_t *q = state;
    if (ctrl_q_poll(q, env, now_ms)) {
        finish(q, env, locked, now_ms, out);
    }
    transmit_team(q, env);
}

bool ctrl_q_set_text(const bhv_set_t *set, char *out, size_t cap)
{
    size_t n = 0u;
    for (uint8_t i = 0; i < set->count; ++i) {
        const char *name = bhv_name(set->ids[i]);
        if (name == NULL) {
            return false;
        }
        const size_t len = strlen(name);
        if (n + len + (i > 0u ? 1u : 0u) + 1u > cap) {
            return false;
        }
        if (i > 0u) {
            out[n++] = ',';
        }
        memcpy(out + n, name, len);
        n += len;
    }
    if (cap == 0u) {
        return false;
    }
    out[n] = '\0';
    return true;
}

/* The longest set text: BHV_SET_MAX names of at most 31 bytes and commas. */
#define CTRL_Q_SET_TEXT_MAX (BHV_SET_MAX * 32u)

static bool identity(const bhv_set_t *set, char *text, hh_policy_identity_t *id)
{
    if (!ctrl_q_set_text(set, text, CTRL_Q_SET_TEXT_MAX)) {
        return false;
    }
    *id = (hh_policy_identity_t){ .encoding_id = Q_STATE_ENCODING_ID,
                                  .state_bits = (uint8_t)Q_STATE_BITS,
                                  .heuristic_set = text };
    return true;
}

size_t ctrl_q_policy_size(const ctrl_q_t *q, const bhv_set_t *set)
{
    char text[CTRL_Q_SET_TEXT_MAX];
    hh_policy_identity_t id;
    return identity(set, text, &id) ? hh_policy_size(hh_qtable_count(&q->table), &id) : 0u;
}

hh_policy_status_t ctrl_q_policy_save(const ctrl_q_t *q, const bhv_set_t *set, uint8_t *buf, size_t cap,
                                      size_t *len_out)
{
    char text[CTRL_Q_SET_TEXT_MAX];
    hh_policy_identity_t id;
    if (hh_qtable_count(&q->table) == 0u || !identity(set, text, &id)) {
        return HH_POLICY_ERR_ARG;
    }
    return hh_policy_save(&q->table, &id, buf, cap, len_out);
}

hh_policy_status_t ctrl_q_policy_load(ctrl_q_t *q, const bhv_set_t *set, const uint8_t *blob, size_t len)
{
    char text[CTRL_Q_SET_TEXT_MAX];
    hh_policy_identity_t id;
    if (hh_qtable_count(&q->table) == 0u || !identity(set, text, &id)) {
        return HH_POLICY_ERR_ARG;
    }
    return hh_policy_load(&q->table, &id, blob, len);
}

static ctrl_counters_t q_counters(const void *state)
{
    const ctrl_q_t *q = state;
    return (ctrl_counters_t){ .decisions = q->decisions, .rx_refused = q->rx_refused, .tx_failed = q->tx_failed };
}

const ctrl_ops_t ctrl_q_ops = {
    .name = "q",
    .iteration_ms = CTRL_Q_ITERATION_MS,
    .beacons = true, /* Table 5.1's neighbours: every robot is counted */
    .valid = q_valid,
    .init = q_init,
    .step = q_step,
    .interval_end = q_interval_end,
    .counters = q_counters,
};
