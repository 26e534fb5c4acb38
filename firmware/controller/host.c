/* The host controller: the robot runs the choice a host agent makes through
 * the HAL, and reports what that agent learns from (see controller/host.h). */
#include "controller/host.h"

#include <string.h>

#include "behaviours/action.h"
#include "controller/q.h"

/* How many choices each form offers. */
static uint8_t choices_heuristics(const ctrl_env_t *env) { return env->set->count; }
static uint8_t choices_actions(const ctrl_env_t *env)
{
    (void)env;
    return (uint8_t)ACTION_COUNT;
}

/* What both forms need: the q controller's state thresholds and reward
 * scale, the sense snapshot and the neighbour table (Table 5.1). */
static bool observable(const ctrl_env_t *env)
{
    return env->q != NULL && env->sense != NULL && env->neighbours != NULL;
}

static bool host_valid(const ctrl_env_t *env) { return observable(env) && ctrl_set_valid(env->set); }

static bool host_actions_valid(const ctrl_env_t *env) { return observable(env) && bhv_implemented(BHV_ACTION); }

/* The host's choice when it is one of the `count` choices, else `keep`. */
static uint8_t read_choice(const ctrl_env_t *env, uint8_t count, uint8_t keep)
{
    const int32_t c = hal_host_choice(env->hal);
    return (c >= 0 && c < (int32_t)count) ? (uint8_t)c : keep;
}

static void start(ctrl_host_t *h, const ctrl_env_t *env, uint8_t count)
{
    memset(h, 0, sizeof *h);
    h->state = ctrl_q_observe(env);
    h->running = read_choice(env, count, 0u);
}

static bhv_id_t host_init(void *state, const ctrl_env_t *env)
{
    ctrl_host_t *h = state;
    start(h, env, choices_heuristics(env));
    return env->set->ids[h->running];
}

static bhv_id_t host_actions_init(void *state, const ctrl_env_t *env)
{
    ctrl_host_t *h = state;
    start(h, env, choices_actions(env));
    return BHV_ACTION;
}

/* Nothing on the hyper-heuristic channel is for this controller. */
static void drain(ctrl_host_t *h, const ctrl_env_t *env)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    while (env->radio.receive(env->radio.owner, &hdr, &msg)) {
        h->rx_refused++;
    }
}

static void host_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_host_t *h = state;
    (void)now_ms;
    drain(h, env);
    const uint8_t want = read_choice(env, choices_heuristics(env), h->running);
    if (want != h->running && !locked) { /* a locked organism is not switched away from (§5.4.2) */
        h->running = want;
        h->decisions++;
        out->apply = true;
        out->next = env->set->ids[want];
    }
}

static void host_actions_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms,
                              ctrl_answer_t *out)
{
    ctrl_host_t *h = state;
    (void)now_ms;
    drain(h, env);
    const uint8_t want = read_choice(env, choices_actions(env), h->running);
    if ((want != h->running || !h->announced) && !locked) {
        h->decisions += h->announced ? 1u : 0u;
        h->running = want;
        h->announced = true;
        out->apply = true;
        out->next = BHV_ACTION;
        out->act = true;
        out->action = want;
    }
}

/* The iteration the host learns from: s, s', the choice that ran, r_u. */
static void report(ctrl_host_t *h, const ctrl_env_t *env, bool actions, uint8_t ran_index, float f_mps,
                   ctrl_answer_t *out)
{
    const uint16_t s_next = ctrl_q_observe(env);             /* Table 5.1 */
    const float r_u = f_mps / env->q->reward_scale_mps;     /* Eq. 5.3, percent units */
    out->iterated = true;
    out->iteration = (ctrl_iteration_t){ .iteration = h->iterations,
                                         .state = h->state,
                                         .next_state = s_next,
                                         .actions = actions,
                                         .heuristic = ran_index,
                                         .chosen = h->running,
                                         .r_u = r_u,
                                         .r = r_u,
                                         .locked = false,
                                         .stretch = 1u,
                                         .epsilon = 0.0f };
    h->iterations++;
    h->state = s_next;
}

static void host_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                              uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_host_t *h = state;
    (void)locked;
    (void)now_ms;
    const int k = bhv_set_index_of(env->set, ran);
    report(h, env, false, k >= 0 ? (uint8_t)k : (uint8_t)CTRL_HOST_RAN_NONE, f_mps, out);
}

static void host_actions_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                                      uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_host_t *h = state;
    (void)locked;
    (void)now_ms;
    report(h, env, true, ran == BHV_ACTION ? h->running : (uint8_t)CTRL_HOST_RAN_NONE, f_mps, out);
}

static ctrl_counters_t host_counters(const void *state)
{
    const ctrl_host_t *h = state;
    return (ctrl_counters_t){ .decisions = h->decisions, .rx_refused = h->rx_refused, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_host_ops = {
    .name = "host",
    .iteration_ms = CTRL_Q_ITERATION_MS, /* one step of the host's learner: 1 s, as q's (§5.5.1) */
    .beacons = true,                     /* Table 5.1's neighbours: every robot is counted */
    .valid = host_valid,
    .init = host_init,
    .step = host_step,
    .interval_end = host_interval_end,
    .counters = host_counters,
};

const ctrl_ops_t ctrl_host_actions_ops = {
    .name = "host:actions",
    .iteration_ms = CTRL_Q_ITERATION_MS,
    .beacons = true,
    .valid = host_actions_valid,
    .init = host_actions_init,
    .step = host_actions_step,
    .interval_end = host_actions_interval_end,
    .counters = host_counters,
};
