/* The heuristic repository's dispatch (heuristic.h): names, ids, each
 * heuristic's configuration and the ops tables, all from BHV_REPOSITORY,
 * and the stall watch and edge escape around the heuristics that ask. */
#include "behaviours/heuristic.h"

#include <stddef.h>
#include <string.h>

#define BHV_X_NAME(ID, name, cfg_t, cfg_default, state_t, ops) [BHV_##ID] = #name,
static const char *const bhv_names[BHV_COUNT] = { BHV_REPOSITORY(BHV_X_NAME) };
#undef BHV_X_NAME

#define BHV_X_OPS(ID, name, cfg_t, cfg_default, state_t, ops) [BHV_##ID] = &ops,
static const bhv_ops_t *const bhv_table[BHV_COUNT] = { BHV_REPOSITORY(BHV_X_OPS) };
#undef BHV_X_OPS

/* Where each heuristic's configuration lies in bhv_config_t. */
#define BHV_X_CFG_AT(ID, name, cfg_t, cfg_default, state_t, ops) [BHV_##ID] = offsetof(bhv_config_t, name),
static const size_t bhv_cfg_offset[BHV_COUNT] = { BHV_REPOSITORY(BHV_X_CFG_AT) };
#undef BHV_X_CFG_AT

bhv_config_t bhv_default_config(void)
{
#define BHV_X_DEFAULT(ID, name, cfg_t, cfg_default, state_t, ops) .name = cfg_default(),
    const bhv_config_t cfg = { BHV_REPOSITORY(BHV_X_DEFAULT).stall = stall_watch_default_config() };
#undef BHV_X_DEFAULT
    return cfg;
}

const char *bhv_name(bhv_id_t id) { return (unsigned)id < BHV_COUNT ? bhv_names[id] : NULL; }

bhv_id_t bhv_from_name(const char *name)
{
    for (unsigned i = 0; name != NULL && i < BHV_COUNT; ++i) {
        if (bhv_names[i] != NULL && strcmp(bhv_names[i], name) == 0) {
            return (bhv_id_t)i;
        }
    }
    return BHV_COUNT;
}

const bhv_ops_t *bhv_ops_of(bhv_id_t id) { return (unsigned)id < BHV_COUNT ? bhv_table[id] : NULL; }

bool bhv_implemented(bhv_id_t id)
{
    const bhv_ops_t *ops = bhv_ops_of(id);
    return ops != NULL && ops->step != NULL && bhv_names[id] != NULL;
}

bool bhv_heuristic(bhv_id_t id)
{
    return bhv_implemented(id) && (bhv_table[id]->flags & BHV_FLAG_PRIMITIVE) == 0u;
}

static const void *config_of(const bhv_config_t *cfg, bhv_id_t id)
{
    return (const unsigned char *)cfg + bhv_cfg_offset[id];
}

bhv_ctx_t bhv_ctx_for(const bhv_state_t *st, const bhv_ctx_t *base)
{
    bhv_ctx_t ctx = *base;
    ctx.heuristic = (int8_t)st->id;
    return ctx;
}

/* The stall watch applies now: the heuristic asks for it and, if it says
 * when, is roaming (a line heuristic docking or in a line stands still for
 * good reasons). */
static bool watched(const bhv_ops_t *ops, const bhv_state_t *st)
{
    return (ops->flags & BHV_FLAG_STALL_WATCH) != 0u && (ops->roaming == NULL || ops->roaming(&st->u));
}

static void output_reset(bhv_output_t *out, const bhv_ops_t *ops)
{
    *out = (bhv_output_t){ .cmd = { .v_mps = 0.0f, .omega_radps = 0.0f },
                           .avoid_collisions = true,
                           .avoid_gaps = true,
                           .beacon = ops != NULL && (ops->flags & BHV_FLAG_BEACON) != 0u,
                           .beacon_state = 0,
                           .send_control = false,
                           .led_set = false,
                           .led = HAL_LED_OFF,
                           .gripper = BHV_GRIPPER_KEEP };
}

bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_config_t *cfg, const bhv_ctx_t *ctx)
{
    if (!bhv_implemented(id)) {
        return false;
    }
    const bhv_ops_t *ops = bhv_table[id];
    st->id = id;
    stall_watch_reset(&st->stall, ctx->sense);
    if (ops->enter != NULL) {
        const bhv_ctx_t c = bhv_ctx_for(st, ctx);
        ops->enter(&st->u, config_of(cfg, id), &c);
    }
    return true;
}

void bhv_step(bhv_state_t *st, const bhv_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    const bhv_ops_t *ops = bhv_ops_of(st->id);
    output_reset(out, ops);
    if (ops == NULL) { /* no heuristic entered: stand still */
        return;
    }
    const bhv_ctx_t c = bhv_ctx_for(st, ctx);
    const void *own = config_of(cfg, st->id);
    if (watched(ops, st)) {
        bool blocked = false;
        const bool backing = stall_watch_step(&st->stall, &cfg->stall, ctx->sense, &out->cmd, &blocked);
        if (blocked && ops->blocked != NULL) {
            ops->blocked(&st->u, own, &c); /* the heuristic chooses anew */
        }
        if (backing) {
            /* Alg. 4 would scale the back-off by what touches the robot beside
             * and behind it, i.e. stop it in the wedge it is backing out of;
             * Alg. 5 still guards the back edge. */
            out->avoid_collisions = false;
            return;
        }
    } else {
        stall_watch_restart(&st->stall, ctx->sense); /* the window starts when it roams */
    }
    ops->step(&st->u, own, &c, out);
    if (watched(ops, st)) {
        stall_watch_edge_escape(&cfg->stall, ctx->sense, &out->cmd);
    }
    if ((ops->flags & BHV_FLAG_TURNS_ON_SPOT) != 0u) {
        /* Their turns to a new heading are on the spot (v = 0): a round body
         * turning in place sweeps no new ground, and Alg. 4's ω_multi
         * (K_ω = 10 /s, Table 4.2) would overpower the turn's Ω_max and hold
         * the robot facing a wall or a corner for good. */
        out->avoid_collisions = out->cmd.v_mps != 0.0f;
    }
}

void bhv_exit(bhv_state_t *st, const bhv_config_t *cfg, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    const bhv_ops_t *ops = bhv_ops_of(st->id);
    output_reset(out, ops);
    if (ops != NULL && ops->exit != NULL) {
        const bhv_ctx_t c = bhv_ctx_for(st, ctx);
        ops->exit(&st->u, config_of(cfg, st->id), &c, out);
    } else if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
        out->gripper = BHV_GRIPPER_RELEASE; /* no heuristic may leave the robot attached to a partner */
    }
}

bool bhv_locked(const bhv_state_t *st)
{
    const bhv_ops_t *ops = bhv_ops_of(st->id);
    return ops != NULL && ops->locked != NULL && ops->locked(&st->u);
}

bool bhv_engaged(const bhv_state_t *st)
{
    const bhv_ops_t *ops = bhv_ops_of(st->id);
    return ops != NULL && ops->engaged != NULL && ops->engaged(&st->u);
}

bool bhv_cooperative(bhv_id_t id)
{
    const bhv_ops_t *ops = bhv_ops_of(id);
    return ops != NULL && (ops->flags & BHV_FLAG_COOPERATIVE) != 0u;
}

bool bhv_organism(const bhv_state_t *st)
{
    const bhv_ops_t *ops = bhv_ops_of(st->id);
    return ops != NULL && ops->organism != NULL && ops->organism(&st->u);
}
