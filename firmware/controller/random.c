/* The random controller: Simple Random over cfg.set (§4.5.3; see
 * controller/random.h). */
#include "controller/random.h"

#include "controller/controller.h"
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

static bhv_id_t random_init(ctrl_t *c, const ctrl_env_t *env)
{
    c->random.draws = 0u;
    return draw(env);
}

static void random_step(ctrl_t *c, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    (void)c;
    (void)env;
    (void)locked;
    (void)now_ms;
    (void)out; /* it decides at interval ends only */
}

/* A decision point (T, Table 4.2): a new draw, unless the running heuristic
 * is locked (kept until the next interval's end). The reward is not used. */
static void random_interval_end(ctrl_t *c, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                                uint32_t now_ms, ctrl_answer_t *out)
{
    (void)ran;
    (void)f_mps;
    (void)now_ms;
    if (locked) {
        return;
    }
    c->random.draws++;
    out->apply = true;
    out->next = draw(env);
}

static ctrl_counters_t random_counters(const ctrl_t *c)
{
    return (ctrl_counters_t){ .decisions = c->random.draws, .rx_refused = 0u, .tx_failed = 0u };
}

const ctrl_ops_t ctrl_random_ops = {
    .name = "random",
    .valid = random_valid,
    .init = random_init,
    .step = random_step,
    .interval_end = random_interval_end,
    .counters = random_counters,
};
