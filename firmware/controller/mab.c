/* The MAB controller: bandit scores and group decisions on the robot (see
 * controller/mab.h). */
#include "controller/mab.h"

#include "controller/group_radio.h"
#include "controller/q_radio.h"

ctrl_mab_config_t ctrl_mab_default_config(void)
{
    ctrl_mab_config_t cfg = {
        .bandit = hh_bandit_default_config(),
        .decision = hh_decision_default_config(),
        .reward_scale_mps = CTRL_MAB_PERCENT_SCALE_MPS,
        .teaming = false,
        .team = hh_team_default_config(),
        .share_window_ms = 150u, /* the Q learner's: three control ticks; not in the thesis */
    };
    ctrl_mab_apply_readings(&cfg, CTRL_MAB_READINGS_V3);
    return cfg;
}

/* One bundle's fields (hh_bandit.h's readings and this file's f scale). */
static ctrl_mab_config_t readings_bundle(ctrl_mab_readings_t r)
{
    ctrl_mab_config_t c;
    if (r == CTRL_MAB_READINGS_V1) {
        c.bandit = hh_bandit_legacy_config();
        c.reward_scale_mps = HAL_V_MAX_MPS; /* Table 3.1: f in [0, 1] */
    } else if (r == CTRL_MAB_READINGS_V2) {
        c.bandit = hh_bandit_v2_config();
        c.reward_scale_mps = CTRL_MAB_PERCENT_SCALE_MPS;
        /* §4.2.1 random ĥ_0 over the whole range of f: U[0, f_max), f_max =
         * V_max on fully dirty ground in percent units (50). */
        const float f_max = HAL_V_MAX_MPS / CTRL_MAB_PERCENT_SCALE_MPS;
        c.bandit.initial_score = 0.5f * f_max;
        c.bandit.initial_jitter = 0.5f * f_max;
    } else {
        /* v3: every ĥ_0 = 1.0 in f's percent units, a pessimistic prior
         * (hh_bandit.h). */
        c.bandit = hh_bandit_default_config();
        c.reward_scale_mps = CTRL_MAB_PERCENT_SCALE_MPS;
    }
    return c;
}

void ctrl_mab_apply_readings(ctrl_mab_config_t *cfg, ctrl_mab_readings_t r)
{
    const ctrl_mab_config_t c = readings_bundle(r);
    cfg->bandit.theta_on_previous = c.bandit.theta_on_previous;
    cfg->bandit.ties_random = c.bandit.ties_random;
    cfg->bandit.ucb_every_arm = c.bandit.ucb_every_arm;
    cfg->bandit.initial_score = c.bandit.initial_score;
    cfg->bandit.initial_jitter = c.bandit.initial_jitter;
    cfg->reward_scale_mps = c.reward_scale_mps;
}

ctrl_mab_readings_t ctrl_mab_readings_of(const ctrl_mab_config_t *cfg)
{
    for (int r = 0; r < (int)CTRL_MAB_READINGS_COUNT; ++r) {
        const ctrl_mab_config_t c = readings_bundle((ctrl_mab_readings_t)r);
        /* The initial scores are not compared: a spec's h0= may set them
         * over any bundle. */
        if (cfg->bandit.theta_on_previous == c.bandit.theta_on_previous &&
            cfg->bandit.ties_random == c.bandit.ties_random &&
            cfg->reward_scale_mps == c.reward_scale_mps) {
            return (ctrl_mab_readings_t)r;
        }
    }
    return CTRL_MAB_READINGS_COUNT;
}

static bool mab_valid(const ctrl_env_t *env)
{
    return ctrl_set_valid(env->set);
}

/* Sharing: the team for the heuristic now run (leaving any other). */
static void team_follow(ctrl_mab_t *m, const ctrl_env_t *env, bhv_id_t running, uint32_t now_ms)
{
    const int h = bhv_set_index_of(env->set, running);
    if (env->mab->teaming && h >= 0) {
        hh_team_set(&m->team, (uint8_t)h, bhv_cooperative(running), now_ms);
    }
}

/* Sharing: the team's queued messages, through the robot's port. */
static void transmit_team(ctrl_mab_t *m, const ctrl_env_t *env)
{
    hh_team_msg_t t;
    while (hh_team_pop(&m->team, &t)) {
        proto_msg_t msg;
        if (!q_radio_team_message(&t, env->set, hal_robot_id(env->hal), &msg) ||
            env->radio.send(env->radio.owner, PROTO_TYPE_TEAM, &msg) != HAL_OK) {
            m->tx_failed++;
        }
    }
}

/* Fresh scores over the set's heuristics (v1, v3: all the same, §4.4.2; v2:
 * random, §4.2.1, from the HAL's random word); the first heuristic is chosen
 * by the selection method (§4.2.1). */
static bhv_id_t mab_init(void *state, const ctrl_env_t *env)
{
    ctrl_mab_t *m = state;
    hh_bandit_init(&m->bandit, &env->mab->bandit, env->set->count, hal_random_u32(env->hal));
    hh_decision_init(&m->decision, &env->mab->decision, hal_robot_id(env->hal));
    m->weight = 0.0f;
    m->pending = false;
    m->pending_id = env->set->ids[0];
    m->rx_refused = 0u;
    m->tx_failed = 0u;
    m->decisions = 0u;
    m->leading = false;
    m->waiting = false;
    m->wait_until_ms = 0u;
    m->wait_arm = -1;
    m->wait_f = 0.0f;
    m->updates = 0u;
    m->team_updates = 0u;
    hh_team_init(&m->team, &env->mab->team, hal_robot_id(env->hal));
    const uint8_t arm = hh_bandit_select(&m->bandit, env->mab->decision.select, hal_random_u32(env->hal));
    if (env->mab->teaming) {
        team_follow(m, env, env->set->ids[arm], env->sense->now_ms);
        transmit_team(m, env);
    }
    return env->set->ids[arm];
}

/* Eq. 4.1-4.3 for the arm that ran with reward r (f, or with sharing the
 * team's average of n shares), then (unless it is locked) the group
 * decides (§4.2.4, §4.4.2); its answer arrives in a later tick. */
static void learn(ctrl_mab_t *m, const ctrl_env_t *env, int arm, float f, float r, uint8_t n, bool locked,
                  uint32_t now_ms, ctrl_answer_t *out)
{
    if (arm >= 0) {
        hh_bandit_update(&m->bandit, &env->mab->bandit, (uint8_t)arm, r); /* Eq. 4.1-4.3 */
    }
    m->weight += f;
    if (!locked) {
        hh_decision_start(&m->decision, &m->bandit, m->weight, now_ms, hal_random_u32(env->hal));
    }
    if (env->mab->teaming && arm >= 0) {
        out->updated = true;
        out->update = (ctrl_update_t){ .interval = m->updates,
                                       .heuristic = (uint8_t)arm,
                                       .f = f,
                                       .r = r,
                                       .team = n,
                                       .members = hh_team_size(&m->team) };
        m->team_updates += n > 0u ? 1u : 0u;
    }
    m->updates++;
}

/* The interval that ran ends: with sharing and teammates, broadcast f and
 * learn when their shares are in (mab_step); else learn now. */
static void mab_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                             uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_mab_t *m = state;
    if (m->waiting) { /* a window longer than the interval: close it first */
        m->waiting = false;
        uint8_t n = 0u;
        const float r = hh_team_average(&m->team, m->wait_f, now_ms, &n);
        learn(m, env, m->wait_arm, m->wait_f, r, n, locked, now_ms, out);
    }
    const int arm = bhv_set_index_of(env->set, ran);
    const float f = f_mps / env->mab->reward_scale_mps;
    if (env->mab->teaming && arm >= 0 && m->team.heuristic == (uint8_t)arm && hh_team_share(&m->team, f, now_ms)) {
        m->waiting = true;
        m->wait_until_ms = now_ms + env->mab->share_window_ms;
        m->wait_arm = (int8_t)arm;
        m->wait_f = f;
        transmit_team(m, env);
        return;
    }
    learn(m, env, arm, f, f, 0u, locked, now_ms, out);
}

/* Sharing: a team frame heard (true: it was one, taken or refused). */
static bool receive_team(ctrl_mab_t *m, const ctrl_env_t *env, const proto_frame_header_t *hdr,
                         const proto_msg_t *msg, uint32_t now_ms)
{
    if (hdr->type != PROTO_TYPE_TEAM) {
        return false;
    }
    if (hdr->sender_id == hal_robot_id(env->hal)) {
        return true; /* our own frame, echoed */
    }
    hh_team_msg_t t;
    if (!q_radio_team_from(&msg->team, env->set, &t) || t.from != hdr->sender_id) {
        m->rx_refused++;
        return true;
    }
    hh_team_receive(&m->team, &t, now_ms);
    return true;
}

static void receive(ctrl_mab_t *m, const ctrl_env_t *env, uint32_t now_ms)
{
    proto_frame_header_t hdr;
    proto_msg_t radio_msg;
    while (env->radio.receive(env->radio.owner, &hdr, &radio_msg)) {
        if (env->mab->teaming && receive_team(m, env, &hdr, &radio_msg, now_ms)) {
            continue;
        }
        hh_msg_t msg;
        if (!group_radio_from(&hdr, &radio_msg, env->set, &msg)) {
            m->rx_refused++;
            continue;
        }
        hh_decision_receive(&m->decision, &m->bandit, &msg, now_ms, hal_random_u32(env->hal));
    }
}

/* The decision's outgoing messages, through the robot's radio (which
 * numbers them). */
static void transmit(ctrl_mab_t *m, const ctrl_env_t *env)
{
    hh_msg_t msg;
    while (hh_decision_pop(&m->decision, &msg)) {
        proto_type_t type;
        proto_msg_t radio_msg;
        if (!group_radio_message(&msg, env->set, hal_robot_id(env->hal), &type, &radio_msg) ||
            env->radio.send(env->radio.owner, type, &radio_msg) != HAL_OK) {
            m->tx_failed++;
        }
    }
}

/* Inbound frames, the decision's timers, outbound frames; then an agreed
 * heuristic, applied now unless the running one is locked (then it waits
 * until it unlocks). */
static void mab_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_mab_t *m = state;
    receive(m, env, now_ms);
    if (env->mab->teaming) {
        hh_team_tick(&m->team, now_ms);
        if (m->waiting && (int32_t)(now_ms - m->wait_until_ms) >= 0) {
            m->waiting = false;
            uint8_t n = 0u;
            const float r = hh_team_average(&m->team, m->wait_f, now_ms, &n); /* Alg. 11 line 13's r_a */
            learn(m, env, m->wait_arm, m->wait_f, r, n, locked, now_ms, out);
        }
    }
    hh_decision_tick(&m->decision, &m->bandit, now_ms, hal_random_u32(env->hal));
    transmit(m, env);

    hh_decision_result_t r;
    if (hh_decision_take(&m->decision, &r) && r.heuristic < env->set->count) {
        m->decisions++;
        m->pending = true;
        m->pending_id = env->set->ids[r.heuristic];
        out->decided = true;
        out->decision = (ctrl_decision_t){ .heuristic = m->pending_id,
                                           .method = (uint8_t)env->mab->decision.decide,
                                           .role = (uint8_t)r.how,
                                           .rounds = r.rounds,
                                           .consensus_ms = r.consensus_ms,
                                           .leader_id = r.leader };
    }
    /* A lead begun at an interval end shows here at the next tick (unless it
     * was given up within that tick); one still open at a run's end is a
     * decision the run censored. */
    const bool leading = hh_decision_state(&m->decision) == HH_DECISION_LEADING;
    if (leading != m->leading) {
        m->leading = leading;
        out->lead_changed = true;
        out->leading = leading;
    }
    if (m->pending && !locked) {
        m->pending = false;
        out->apply = true;
        out->next = m->pending_id;
        if (m->waiting && m->wait_arm >= 0 && env->set->ids[m->wait_arm] != m->pending_id) {
            /* A switch inside the share window: leaving the team would
             * drop the shares that came; learn from them now. */
            m->waiting = false;
            uint8_t n = 0u;
            const float r_a = hh_team_average(&m->team, m->wait_f, now_ms, &n);
            learn(m, env, m->wait_arm, m->wait_f, r_a, n, locked, now_ms, out);
        }
        team_follow(m, env, m->pending_id, now_ms);
    }
    if (env->mab->teaming) {
        transmit_team(m, env);
    }
}

static ctrl_counters_t mab_counters(const void *state)
{
    const ctrl_mab_t *m = state;
    return (ctrl_counters_t){ .decisions = m->decisions, .rx_refused = m->rx_refused, .tx_failed = m->tx_failed };
}

const ctrl_ops_t ctrl_mab_ops = {
    .name = "mab",
    .valid = mab_valid,
    .init = mab_init,
    .step = mab_step,
    .interval_end = mab_interval_end,
    .counters = mab_counters,
};
