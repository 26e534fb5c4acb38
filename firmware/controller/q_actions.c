/* The Q controller over actions: Alg. 10 on the robot (see
 * controller/q_actions.h). */
#include "controller/q_actions.h"

#include <string.h>

#include "behaviours/action.h"
#include "controller/q.h"
#include "perception/q_state.h"
#include "swarmhh/proto/frame.h"

_Static_assert(ACTION_COUNT <= HH_QTABLE_HEURISTICS_MAX, "the actions are the Q table's k: at most its row");

static bool qa_valid(const ctrl_env_t *env)
{
    if (env->q == NULL || env->q->advising || !bhv_implemented(BHV_ACTION)) {
        return false; /* advising is over heuristics (§5.3): not for actions */
    }
    return ctrl_q_env_fits(env, (uint8_t)ACTION_COUNT);
}

static uint16_t observe(const ctrl_env_t *env) { return ctrl_q_observe(env); }

static bhv_id_t qa_init(void *state, const ctrl_env_t *env)
{
    ctrl_q_actions_t *q = state;
    memset(q, 0, sizeof *q);
    (void)hh_qtable_init(&q->table, &env->q->table, (uint8_t)ACTION_COUNT, env->storage.values,
                         env->storage.values_len, env->storage.counts, env->storage.counts_len); /* checked by valid */
    q->state = observe(env);
    q->running = hh_qtable_select(&q->table, q->state, hal_random_u32(env->hal)); /* Alg. 10 lines 4-8 */
    return BHV_ACTION;
}

void ctrl_q_actions_drain(const ctrl_env_t *env, uint32_t *rx_refused)
{
    proto_frame_header_t hdr;
    proto_msg_t msg;
    while (env->radio.receive(env->radio.owner, &hdr, &msg)) {
        (*rx_refused)++;
    }
}

void ctrl_q_actions_act(uint8_t action, bool locked, ctrl_answer_t *out)
{
    out->apply = !locked;
    out->next = BHV_ACTION;
    out->act = true;
    out->action = action;
}

ctrl_iteration_t ctrl_q_actions_iteration(uint32_t iteration, uint16_t s, uint16_t s_next, uint8_t a, uint8_t next,
                                          float r_u, float epsilon)
{
    return (ctrl_iteration_t){ .iteration = iteration,
                               .state = s,
                               .next_state = s_next,
                               .actions = true,
                               .heuristic = a,
                               .chosen = next,
                               .r_u = r_u,
                               .r = r_u, /* alone: no team average */
                               .locked = false, /* every iteration is an update */
                               .stretch = 1u,
                               .epsilon = epsilon };
}

static void qa_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_actions_t *q = state;
    (void)now_ms;
    ctrl_q_actions_drain(env, &q->rx_refused); /* nothing on the hyper-heuristic channel is for it */
    if (!q->announced) { /* the action chosen at init (Alg. 10 line 9) */
        q->announced = true;
        ctrl_q_actions_act(q->running, locked, out);
    }
}

/* Alg. 10 lines 9-12 for the action that ran, then lines 4-8 in s'. */
static void qa_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                            uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_actions_t *q = state;
    (void)now_ms;
    const uint16_t s = q->state;
    const uint16_t s_next = observe(env);              /* line 10 */
    const float r_u = f_mps / env->q->reward_scale_mps; /* Eq. 5.3, percent units */
    const uint8_t a = q->running;
    const bool learnt = ran == BHV_ACTION && hh_qtable_update(&q->table, s, a, r_u, s_next); /* line 11 */
    const uint8_t next = hh_qtable_select(&q->table, s_next, hal_random_u32(env->hal)); /* lines 4-8 */
    if (learnt) {
        out->iterated = true;
        out->iteration = ctrl_q_actions_iteration(q->iterations, s, s_next, a, next, r_u, hh_qtable_epsilon(&q->table));
        q->iterations++;
    }
    q->state = s_next;
    q->running = next;
    q->announced = true;
    q->decisions++;
    ctrl_q_actions_act(next, locked, out);
}

static ctrl_counters_t qa_counters(const void *state)
{
    const ctrl_q_actions_t *q = state;
    return (ctrl_counters_t){ .decisions = q->decisions, .rx_refused = q->rx_refused, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_q_actions_ops = {
    .name = "q:actions",
    .iteration_ms = CTRL_Q_ITERATION_MS,
    .beacons = true, /* Table 5.1's neighbours: every robot is counted */
    .valid = qa_valid,
    .init = qa_init,
    .step = qa_step,
    .interval_end = qa_interval_end,
    .counters = qa_counters,
};
