/* Self-organised teaming and reward sharing (see hh/hh_team.h). */
#include "hh_team.h"

#include <stddef.h>

/* With members, the CALL is repeated this many times less often. */
#define HH_TEAM_RECALL_TEAMED_FACTOR 4u

hh_team_config_t hh_team_default_config(void)
{
    const hh_team_config_t cfg = {
        .recall_ms = 1000u,         /* one iteration (§5.5.1: 1 s) */
        .member_timeout_ms = 3000u, /* three missed shares */
        .share_max_age_ms = 1000u,  /* one iteration */
    };
    return cfg;
}

void hh_team_init(hh_team_t *t, const hh_team_config_t *cfg, uint16_t self_id)
{
    t->cfg = *cfg;
    t->self = self_id;
    t->heuristic = HH_TEAM_NONE;
    t->called_ms = 0u;
    t->count = 0u;
    t->out_count = 0u;
    t->counters = (hh_team_counters_t){ 0u, 0u, 0u, 0u, 0u, 0u };
}

static void queue(hh_team_t *t, hh_team_kind_t kind, uint8_t h, uint16_t to, float reward)
{
    if (t->out_count >= HH_TEAM_OUTBOX_MAX) {
        t->counters.dropped++;
        return;
    }
    t->outbox[t->out_count++] =
        (hh_team_msg_t){ .kind = kind, .from = t->self, .to = to, .heuristic = h, .reward = reward };
}

static void call(hh_team_t *t, uint32_t now_ms)
{
    queue(t, HH_TEAM_CALL, t->heuristic, HH_TEAM_TO_ALL, 0.0f);
    t->called_ms = now_ms;
    t->counters.calls++;
}

static int find(const hh_team_t *t, uint16_t id)
{
    for (uint8_t i = 0; i < t->count; ++i) {
        if (t->members[i].id == id) {
            return (int)i;
        }
    }
    return -1;
}

static void remove_at(hh_team_t *t, int i)
{
    t->members[i] = t->members[t->count - 1u];
    t->count--;
}

/* Admit (or refresh) member `id`. */
static void admit(hh_team_t *t, uint16_t id, uint32_t now_ms)
{
    const int i = find(t, id);
    if (i >= 0) {
        t->members[i].heard_ms = now_ms;
        return;
    }
    if (t->count >= HH_TEAM_MEMBERS_MAX) {
        t->counters.full++;
        return;
    }
    t->members[t->count++] =
        (hh_team_member_t){ .id = id, .heard_ms = now_ms, .has_share = false, .reward = 0.0f, .share_ms = 0u };
    t->counters.joined++;
}

void hh_team_set(hh_team_t *t, uint8_t h, bool cooperative, uint32_t now_ms)
{
    const uint8_t next = cooperative ? h : HH_TEAM_NONE;
    if (next == t->heuristic) {
        return;
    }
    if (t->heuristic != HH_TEAM_NONE) {
        /* "A robot automatically leaves the team when a different heuristic
         * is selected" (§5.2). */
        queue(t, HH_TEAM_LEAVE, t->heuristic, HH_TEAM_TO_ALL, 0.0f);
        t->counters.left += t->count;
        t->count = 0u;
    }
    t->heuristic = next;
    if (next != HH_TEAM_NONE) {
        call(t, now_ms); /* "broadcasts its heuristic to neighbouring robots" */
    }
}

void hh_team_receive(hh_team_t *t, const hh_team_msg_t *m, uint32_t now_ms)
{
    if (m->from == t->self || m->kind >= HH_TEAM_KIND_COUNT) {
        return;
    }
    const int i = find(t, m->from);
    if (t->heuristic == HH_TEAM_NONE || m->heuristic != t->heuristic) {
        /* A member heard about another heuristic has left our team. */
        if (i >= 0 && t->heuristic != HH_TEAM_NONE && m->kind != HH_TEAM_LEAVE) {
            remove_at(t, i);
            t->counters.left++;
        }
        return;
    }
    switch (m->kind) {
    case HH_TEAM_CALL:
        admit(t, m->from, now_ms);
        queue(t, HH_TEAM_JOIN, t->heuristic, m->from, 0.0f); /* the agreement message */
        break;
    case HH_TEAM_JOIN:
        if (m->to == t->self) {
            admit(t, m->from, now_ms);
        } else if (i >= 0) {
            t->members[i].heard_ms = now_ms;
        }
        break;
    case HH_TEAM_SHARE:
        if (i >= 0) {
            t->members[i].heard_ms = now_ms;
            t->members[i].has_share = true;
            t->members[i].reward = m->reward;
            t->members[i].share_ms = now_ms;
        }
        break;
    case HH_TEAM_LEAVE:
        if (i >= 0) {
            remove_at(t, i);
            t->counters.left++;
        }
        break;
    case HH_TEAM_KIND_COUNT:
        break;
    }
}

void hh_team_tick(hh_team_t *t, uint32_t now_ms)
{
    for (int i = (int)t->count - 1; i >= 0; --i) {
        if ((uint32_t)(now_ms - t->members[i].heard_ms) > t->cfg.member_timeout_ms) {
            remove_at(t, i);
            t->counters.expired++;
        }
    }
    if (t->heuristic == HH_TEAM_NONE) {
        return;
    }
    const uint32_t every = t->count == 0u ? t->cfg.recall_ms : t->cfg.recall_ms * HH_TEAM_RECALL_TEAMED_FACTOR;
    if ((uint32_t)(now_ms - t->called_ms) >= every) {
        call(t, now_ms);
    }
}

bool hh_team_share(hh_team_t *t, float r_u, uint32_t now_ms)
{
    (void)now_ms;
    if (t->heuristic == HH_TEAM_NONE || t->count == 0u) {
        return false;
    }
    const uint32_t dropped = t->counters.dropped;
    queue(t, HH_TEAM_SHARE, t->heuristic, HH_TEAM_TO_ALL, r_u);
    return t->counters.dropped == dropped;
}

float hh_team_average(const hh_team_t *t, float r_u, uint32_t now_ms, uint8_t *n_out)
{
    float sum = r_u;
    uint8_t n = 0u;
    for (uint8_t i = 0; i < t->count; ++i) {
        const hh_team_member_t *m = &t->members[i];
        if (m->has_share && (uint32_t)(now_ms - m->share_ms) <= t->cfg.share_max_age_ms) {
            sum += m->reward;
            n++;
        }
    }
    if (n_out != NULL) {
        *n_out = n;
    }
    return sum / (float)(n + 1u); /* Alg. 11 line 13 */
}

uint8_t hh_team_size(const hh_team_t *t) { return t->count; }

bool hh_team_pop(hh_team_t *t, hh_team_msg_t *out)
{
    if (t->out_count == 0u) {
        return false;
    }
    *out = t->outbox[0];
    for (uint8_t i = 1; i < t->out_count; ++i) {
        t->outbox[i - 1u] = t->outbox[i];
    }
    t->out_count--;
    return true;
}
