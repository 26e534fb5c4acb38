/* The DQN controller over heuristics: q.c's iteration with the int8
 * network's choice (see controller/dqn.h). */
#include "controller/dqn.h"

static bool dqn_valid(const ctrl_env_t *env)
{
    return env->q != NULL && !env->q->advising && ctrl_set_valid(env->set) &&
           env->set->count <= CTRL_DQN_OUTPUTS_MAX && ctrl_dqn_learner_fits(env);
}

static bhv_id_t dqn_init(void *state, const ctrl_env_t *env)
{
    ctrl_dqn_t *d = state;
    ctrl_q_begin(&d->q, env);
    char text[CTRL_DQN_TEXT_MAX];
    if (!ctrl_q_set_text(env->set, text, sizeof text)) {
        text[0] = '\0'; /* not reached: valid sets' texts fit */
    }
    (void)ctrl_dqn_learner_init(&d->learner, env, NN_BLOB_TARGET_HEURISTICS, text, env->set->count);
    const uint8_t first = ctrl_dqn_learner_select(&d->learner, d->q.state, hal_random_u32(env->hal)); /* Alg. 14 line 5 */
    return ctrl_q_started(&d->q, env, first);
}

/* Alg. 14 lines 11-21 on the robot's side: the team's reward, the
 * transition reported for the trainer, the next choice. */
static void finish(ctrl_dqn_t *d, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_q_outcome_t c;
    ctrl_q_close(&d->q, env, locked, now_ms, &c);
    if (c.stretch > 0u) {
        ctrl_dqn_learner_learnt(&d->learner, env, c.stretch);
    }
    const uint32_t word = hal_random_u32(env->hal);
    const uint8_t next = c.keep ? c.ran : ctrl_dqn_learner_select(&d->learner, c.s_next, word);
    const ctrl_q_advice_seen_t none = { .asked = false, .answers = 0u, .advised = false };
    ctrl_q_chosen(&d->q, env, &c, next, &none, d->learner.epsilon, now_ms, out);
    out->transition = c.stretch > 0u; /* line 18: the trainer stores it */
    out->model_sequence = ctrl_dqn_learner_sequence(&d->learner);
}

static void dqn_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_dqn_t *d = state;
    ctrl_dqn_learner_between_ticks(&d->learner, env);
    if (ctrl_q_poll(&d->q, env, now_ms)) {
        finish(d, env, locked, now_ms, out);
    }
    ctrl_q_transmit(&d->q, env);
}

static void dqn_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                             uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_dqn_t *d = state;
    if (d->q.waiting) {
        finish(d, env, locked, now_ms, out); /* a window longer than the interval: close it first */
    }
    if (ctrl_q_open(&d->q, env, ran, f_mps, locked, now_ms)) {
        finish(d, env, locked, now_ms, out);
        ctrl_q_transmit(&d->q, env);
    }
}

static ctrl_counters_t dqn_counters(const void *state)
{
    const ctrl_dqn_t *d = state;
    return (ctrl_counters_t){ .decisions = d->q.decisions, .rx_refused = d->q.rx_refused, .tx_failed = d->q.tx_failed };
}

const ctrl_ops_t ctrl_dqn_ops = {
    .name = "dqn",
    .iteration_ms = CTRL_Q_ITERATION_MS, /* the Q controller's 1 s (§5.5.1; §6.2 keeps chapter 5's setting) */
    .beacons = true,                     /* Table 5.1's neighbours: every robot is counted */
    .valid = dqn_valid,
    .init = dqn_init,
    .step = dqn_step,
    .interval_end = dqn_interval_end,
    .counters = dqn_counters,
};
