/* The action primitive (action.h): the bins of Eq. 5.2 and the behaviour
 * that executes the one its controller chose. */
#include "behaviours/action.h"

#include <stddef.h>

#include "swarmhh/hal/robot_facts.h"

typedef struct action_bins {
    uint8_t v;                  /* action_v_bin_t */
    uint8_t omega;              /* action_omega_bin_t */
    bhv_gripper_cmd_t gripper;
} action_bins_t;

#define ACTION_BINS_(ID, name, v, w, g) [ACTION_##ID] = { (uint8_t)(v), (uint8_t)(w), (g) },
static const action_bins_t action_table[ACTION_COUNT] = { ACTION_LIST(ACTION_BINS_) };
#undef ACTION_BINS_

#define ACTION_NAME_(ID, name, v, w, g) [ACTION_##ID] = #name,
static const char *const action_names[ACTION_COUNT] = { ACTION_LIST(ACTION_NAME_) };
#undef ACTION_NAME_

_Static_assert(ACTION_STOP == 0, "action 0 stands still: a zeroed context and a fresh robot run it");

action_config_t action_default_config(void)
{
    const action_config_t cfg = {
        .v_mps = {
            [ACTION_V_STOP] = 0.0f,
            [ACTION_V_HALF] = 0.5f * HAL_V_MAX_MPS,  /* Table 3.1: V_max / 2 */
            [ACTION_V_FULL] = HAL_V_MAX_MPS,         /* Table 3.1: V_max */
            [ACTION_V_BACK] = -0.5f * HAL_V_MAX_MPS, /* the stall watch's back-off speed */
        },
        .omega_radps = {
            [ACTION_OMEGA_STRAIGHT] = 0.0f,
            [ACTION_OMEGA_LEFT] = HAL_OMEGA_MAX_RADPS,   /* Table 3.1: Ω_max */
            [ACTION_OMEGA_RIGHT] = -HAL_OMEGA_MAX_RADPS,
        },
    };
    return cfg;
}

bool action_decode(const action_config_t *cfg, uint8_t action, action_cmd_t *out)
{
    const bool known = action < ACTION_COUNT;
    const action_bins_t *b = &action_table[known ? action : ACTION_STOP];
    out->twist = (body_twist_t){ .v_mps = cfg->v_mps[b->v], .omega_radps = cfg->omega_radps[b->omega] };
    out->gripper = b->gripper;
    return known;
}

const char *action_name(uint8_t action) { return action < ACTION_COUNT ? action_names[action] : NULL; }

static void action_enter(void *st, const void *cfg, const bhv_ctx_t *ctx)
{
    (void)cfg;
    (void)ctx;
    ((action_state_t *)st)->action = ACTION_STOP;
}

static void action_step(void *st, const void *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    action_state_t *a = st;
    action_cmd_t cmd;
    a->action = action_decode(cfg, ctx->action, &cmd) ? ctx->action : (uint8_t)ACTION_STOP;
    out->cmd = cmd.twist;
    /* The dispatch's defaults: Alg. 5 on; Alg. 4 on, and off while v = 0
     * (BHV_FLAG_TURNS_ON_SPOT). */
    const bool connected = ctx->sense->gripper == HAL_GRIPPER_CONNECTED;
    if (cmd.gripper == BHV_GRIPPER_CONNECT && !connected) {
        out->gripper = BHV_GRIPPER_CONNECT;
    } else if (cmd.gripper == BHV_GRIPPER_RELEASE && connected) {
        out->gripper = BHV_GRIPPER_RELEASE;
    }
}

/* No exit: the registry's default lets go of a partner when the primitive
 * is left (only a console switch leaves it). */
const bhv_ops_t bhv_action_ops = {
    .flags = BHV_FLAG_TURNS_ON_SPOT | BHV_FLAG_PRIMITIVE,
    .enter = action_enter,
    .step = action_step,
};
