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

latching_config_t latching_default_config(void)
{
    const latching_config_t cfg = { .connect_at_ms = 0xFFFFFFFFu };
    return cfg;
}

static void latch_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    ((latching_state_t *)st)->connects = 0u;
}

static void latch_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
    if (ctx->sense->now_ms >= ((const latching_config_t *)cfg)->connect_at_ms &&
        ctx->sense->gripper != HAL_GRIPPER_CONNECTED) {
        out->gripper = BHV_GRIPPER_CONNECT;
        ((latching_state_t *)st)->connects++;
    }
}

/* No exit op: the registry's default exit releases a connected gripper. */
const bhv_ops_t bhv_latching_ops = { .flags = 0u, .enter = latch_enter, .step = latch_step };
