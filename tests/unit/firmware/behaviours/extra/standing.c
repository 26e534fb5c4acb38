/* The test-only Standing heuristic (standing.h). */
#include "standing.h"

standing_config_t standing_default_config(void)
{
    const standing_config_t cfg = { .colour = HAL_LED_BLUE };
    return cfg;
}

static void enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    ((standing_state_t *)st)->ticks = 0u;
}

static void step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    (void)ctx;
    ((standing_state_t *)st)->ticks++;
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    bhv_out_led(out, ((const standing_config_t *)cfg)->colour);
}

const bhv_ops_t bhv_standing_ops = { .flags = 0u, .enter = enter, .step = step };
