/* The random controller: Simple Random over cfg.set (§4.5.3; see
 * controller/random.h). */
#include "controller/random.h"

#include "hh/hh_random.h"

/* One uniform draw from the set, from the HAL's random source (§4.5.3). */
static bhv_id_t draw(const ctrl_env_t *env)
{
    const uint8_t i = hh_random_select(hal_random_u32(env->hal), env->set->count);
    return env->set->ids[i];
}

static bool random_valid(const ctrl_env_t *env)
{
    return ctrl_set_valid(env->set);
}

static bhv_id_t random_init(void *state, const ctrl_env_t *env)
{
    ctrl_random_t *st = state;
    st->draws = 0u;
    return draw(env);
}

static void random_step(void *state, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    (void)state;
    (void)env;
    (void)locked;
    (void)now_ms;
    (void)out; /* it decides at interval ends only */
}

/* A decision point (T, Table 4.2): a new draw, unless the running heuristic
 * is locked (kept until the next interval's end). The reward is not used. */
static void random_interval_end(void *state, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                                uint32_t now_ms, ctrl_answer_t *out)
{
    ctrl_random_t *st = state;
    (void)ran;
    (void)f_mps;
    (void)now_ms;
    if (locked) {
        return;
    }
    st->draws++;
    out->apply = true;
    out->next = draw(env);
}

static ctrl_counters_t random_counters(const void *state)
{
    const ctrl_random_t *st = state;
    return (ctrl_counters_t){ .decisions = st->draws, .rx_refused = 0u, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_random_ops = {
    .name = "random",
    .valid = random_valid,
    .init = random_init,
    .step = random_step,
    .interval_end = random_interval_end,
    .counters = random_counters,
};
