/* Eq. 3.4 accumulated per heuristic interval. */
#include "robot/reward.h"

#include <math.h>

reward_config_t reward_default_config(void)
{
    reward_config_t cfg = {
        .interval_ms = 40000u,             /* Table 4.2: T = 40 s */
        .cleaned_m2_per_m = HAL_CLEAN_RATE_MAX_M2PS / HAL_V_MAX_MPS, /* Table 3.1: max cleaning speed / V_max */
        .max_step_m = 0.5f,                /* 20× what V_max covers in a 50 ms tick */
        .credit_min_ms = 5000u,            /* not in the thesis: an eighth of T */
    };
    return cfg;
}

void reward_init(reward_t *r, uint32_t now_ms)
{
    r->has_last = false;
    r->last_position = (hal_position_t){ 0.0f, 0.0f };
    r->interval_start_ms = now_ms;
    r->interval = 0;
    r->sum_ld_m = 0.0f;
    r->credit_start_ld_m = 0.0f;
    r->credit_start_ms = 0u;
}

void reward_heuristic_switched(reward_t *r, uint32_t now_ms)
{
    r->credit_start_ld_m = r->sum_ld_m;
    r->credit_start_ms = now_ms;
}

/* Eq. 3.4's f for the heuristic running at the interval's end: over the
 * part of the interval since it started, when that was within the interval
 * and at least credit_min_ms. Its Σ L·D is recovered from f over T (not
 * over the interval's exact length): the runs' recorded fingerprints rest
 * on this arithmetic. */
static float credited_f_mps(const reward_t *r, const reward_config_t *cfg, const reward_interval_t *done)
{
    const uint32_t since_ms = (uint32_t)(done->end_ms - r->credit_start_ms);
    const uint32_t interval_ms = cfg->interval_ms;
    if (r->credit_start_ms == 0u || since_ms >= interval_ms || since_ms < cfg->credit_min_ms) {
        return done->f_mps;
    }
    const float total_ld_m = done->f_mps * (float)interval_ms * 0.001f;
    const float mine_ld_m = total_ld_m - r->credit_start_ld_m;
    return mine_ld_m > 0.0f ? mine_ld_m / ((float)since_ms * 0.001f) : 0.0f;
}

bool reward_update(reward_t *r, const reward_config_t *cfg, const sense_t *s,
                   reward_interval_t *done)
{
    if (r->has_last) {
        const float dx = s->position.x_m - r->last_position.x_m;
        const float dy = s->position.y_m - r->last_position.y_m;
        const float l_m = sqrtf(dx * dx + dy * dy);
        if (l_m <= cfg->max_step_m) {
            const float d = sense_total_dirt(s) / (float)HAL_DIRT_COUNT; /* D_t */
            r->sum_ld_m += l_m * d;
        }
    }
    r->last_position = s->position;
    r->has_last = true;

    const uint32_t elapsed_ms = (uint32_t)(s->now_ms - r->interval_start_ms);
    if (elapsed_ms < cfg->interval_ms) {
        return false;
    }
    done->interval = r->interval;
    done->end_ms = s->now_ms;
    done->f_mps = r->sum_ld_m / ((float)elapsed_ms * 0.001f);
    done->cleaned_m2 = r->sum_ld_m * cfg->cleaned_m2_per_m;
    done->credited_f_mps = credited_f_mps(r, cfg, done);
    r->interval++;
    r->interval_start_ms = s->now_ms;
    r->sum_ld_m = 0.0f;
    r->credit_start_ld_m = 0.0f;
    r->credit_start_ms = 0u;
    return true;
}
