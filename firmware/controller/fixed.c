/* The fixed controller: cfg.heuristic, never switched (see controller/fixed.h). */
#include "controller/fixed.h"

static bool fixed_valid(const ctrl_env_t *env)
{
    return bhv_heuristic(env->heuristic); /* a heuristic, not the action primitive */
}

static bhv_id_t fixed_init(void *state, const ctrl_env_t *env)
{
    ctrl_fixed_t *st = state;
    st->heuristic = env->heuristic;
    return env->heuristic;
}

static void fixed_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    (void)state;
    (void)env;
    (void)locked;
    (void)now_ms;
    (void)out; /* never a switch */
}

static void fixed_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                               uint32_t now_ms, ctrl_answer_t *out)
{
    (void)state;
    (void)env;
    (void)ran;
    (void)f_mps;
    (void)locked;
    (void)now_ms;
    (void)out; /* never a switch */
}

static ctrl_counters_t fixed_counters(const void *state)
{
    (void)state;
    return (ctrl_counters_t){ .decisions = 0u, .rx_refused = 0u, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_fixed_ops = {
    .name = "fixed",
    .valid = fixed_valid,
    .init = fixed_init,
    .step = fixed_step,
    .interval_end = fixed_interval_end,
    .counters = fixed_counters,
};
