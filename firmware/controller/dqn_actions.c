/* The DQN controller over actions: Alg. 13 on the robot's side (see
 * controller/dqn_actions.h). */
#include "controller/dqn_actions.h"

#include <string.h>

#include "behaviours/action.h"
#include "controller/q.h"
#include "controller/q_actions.h"

_Static_assert(ACTION_COUNT <= CTRL_DQN_OUTPUTS_MAX, "the actions are the network's outputs");

static bool da_valid(const ctrl_env_t *env)
{
    return env->q != NULL && !env->q->advising && bhv_implemented(BHV_ACTION) && ctrl_dqn_learner_fits(env);
}

static bhv_id_t da_init(void *state, const ctrl_env_t *env)
{
    ctrl_dqn_actions_t *d = state;
    memset(d, 0, sizeof *d);
    (void)ctrl_dqn_learner_init(&d->learner, env, NN_BLOB_TARGET_ACTIONS, CTRL_DQN_ACTIONS_TARGET,
                                (uint8_t)ACTION_COUNT);
    d->state = ctrl_q_observe(env);
    d->running = ctrl_dqn_learner_select(&d->learner, d->state, hal_random_u32(env->hal)); /* Alg. 13 line 5 */
    return BHV_ACTION;
}

static void da_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_dqn_actions_t *d = state;
    (void)now_ms;
    ctrl_dqn_learner_between_ticks(&d->learner, env);
    ctrl_q_actions_drain(env, &d->rx_refused);
    if (!d->announced) {
        d->announced = true;
        ctrl_q_actions_act(d->running, locked, out);
    }
}

/* Alg. 13 lines 10-12 for the action that ran (the transition), then
 * lines 5-9 in s'. */
static void da_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                            uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_dqn_actions_t *d = state;
    (void)now_ms;
    const uint16_t s = d->state;
    const uint16_t s_next = ctrl_q_observe(env);
    const float r_u = f_mps / env->q->reward_scale_mps; /* Eq. 5.3, percent units */
    const uint8_t a = d->running;
    const bool learnt = ran == BHV_ACTION; /* a console's heuristic teaches nothing about actions */
    if (learnt) {
        ctrl_dqn_learner_learnt(&d->learner, env, 1u);
    }
    const uint8_t next = ctrl_dqn_learner_select(&d->learner, s_next, hal_random_u32(env->hal));
    if (learnt) {
        out->iterated = true;
        out->iteration = ctrl_q_actions_iteration(d->iterations, s, s_next, a, next, r_u, d->learner.epsilon);
        out->transition = true;
        out->model_sequence = ctrl_dqn_learner_sequence(&d->learner);
        d->iterations++;
    }
    d->state = s_next;
    d->running = next;
    d->announced = true;
    d->decisions++;
    ctrl_q_actions_act(next, locked, out);
}

static ctrl_counters_t da_counters(const void *state)
{
    const ctrl_dqn_actions_t *d = state;
    return (ctrl_counters_t){ .decisions = d->decisions, .rx_refused = d->rx_refused, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_dqn_actions_ops = {
    .name = "dqn:actions",
    .iteration_ms = CTRL_Q_ITERATION_MS,
    .beacons = true,
    .valid = da_valid,
    .init = da_init,
    .step = da_step,
    .interval_end = da_interval_end,
    .counters = da_counters,
};
