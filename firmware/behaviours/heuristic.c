/* The heuristic repository's dispatch: names, ids and the enter/step/exit
 * calls routed to each heuristic's own file. */
#include "behaviours/heuristic.h"

#include <string.h>

static const char *const bhv_names[BHV_COUNT] = {
    [BHV_BRIDGING_H] = "bridging_h",
    [BHV_SWEEPING] = "sweeping",
    [BHV_EXPLORING] = "exploring",
    [BHV_FLOCKING] = "flocking",
    [BHV_CIRCLING] = "circling",
    [BHV_RASTER_H] = "raster_h",
    [BHV_RASTER_V] = "raster_v",
    [BHV_NEIGHBOURHOOD] = "neighbourhood",
    [BHV_BRIDGING_V] = "bridging_v",
};

bhv_config_t bhv_default_config(void)
{
    bhv_config_t cfg = { .exploring = exploring_default_config() };
    return cfg;
}

const char *bhv_name(bhv_id_t id) { return (unsigned)id < BHV_COUNT ? bhv_names[id] : NULL; }

bhv_id_t bhv_from_name(const char *name)
{
    for (unsigned i = 0; i < BHV_COUNT; ++i) {
        if (strcmp(bhv_names[i], name) == 0) {
            return (bhv_id_t)i;
        }
    }
    return BHV_COUNT;
}

bool bhv_implemented(bhv_id_t id) { return id == BHV_EXPLORING; }

bool bhv_enter(bhv_state_t *st, bhv_id_t id, const bhv_ctx_t *ctx)
{
    (void)ctx;
    if (!bhv_implemented(id)) {
        return false;
    }
    st->id = id;
    exploring_enter(&st->u.exploring);
    return true;
}

void bhv_step(bhv_state_t *st, const bhv_ctx_t *ctx, bhv_output_t *out)
{
    out->avoid_collisions = true;
    out->avoid_gaps = true;
    switch (st->id) {
    case BHV_EXPLORING:
        out->cmd = exploring_step(&st->u.exploring, &ctx->cfg->exploring, ctx->drive, ctx->hal,
                                  ctx->sense);
        break;
    default: /* not implemented: stand still (bhv_enter refuses these) */
        out->cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
        break;
    }
}

void bhv_exit(bhv_state_t *st, const bhv_ctx_t *ctx)
{
    (void)st;
    /* No heuristic may leave the robot attached to a partner (issue 4's
     * docking heuristics rely on this). */
    if (ctx->sense->gripper == HAL_GRIPPER_CONNECTED) {
        hal_gripper_disconnect(ctx->hal);
    }
}

bool bhv_locked(const bhv_state_t *st)
{
    (void)st;
    return false;
}
