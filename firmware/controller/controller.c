/* The controller seam's dispatch: one table, generated from CTRL_LIST, is
 * the only place a controller kind is looked up (see controller/controller.h). */
#include "controller/controller.h"

static const ctrl_ops_t *const ctrl_table[] = {
#define CTRL_ENTRY_(kind, name) [ROBOT_CTRL_##kind] = &ctrl_##name##_ops,
    CTRL_LIST(CTRL_ENTRY_)
#undef CTRL_ENTRY_
};
_Static_assert(sizeof ctrl_table / sizeof ctrl_table[0] == ROBOT_CTRL_COUNT,
               "one ops table per controller kind");
_Static_assert(ROBOT_CTRL_FIXED == 0, "FIXED is the zero of robot_config_t.controller");

const ctrl_ops_t *ctrl_ops_for(robot_controller_t kind)
{
    /* An enum may hold any int: compare as unsigned so negatives fail too. */
    return (unsigned)kind < (unsigned)ROBOT_CTRL_COUNT ? ctrl_table[kind] : NULL;
}

const char *ctrl_name(robot_controller_t kind)
{
    const ctrl_ops_t *ops = ctrl_ops_for(kind);
    return ops != NULL ? ops->name : NULL;
}

uint32_t ctrl_iteration_ms(robot_controller_t kind)
{
    const ctrl_ops_t *ops = ctrl_ops_for(kind);
    return ops != NULL ? ops->iteration_ms : 0u;
}

bool ctrl_beacons(robot_controller_t kind)
{
    const ctrl_ops_t *ops = ctrl_ops_for(kind);
    return ops != NULL && ops->beacons;
}

bool ctrl_valid(robot_controller_t kind, const ctrl_env_t *env)
{
    const ctrl_ops_t *ops = ctrl_ops_for(kind);
    return ops != NULL && ops->valid(env);
}

bool ctrl_init(ctrl_t *c, robot_controller_t kind, const ctrl_env_t *env, bhv_id_t *first)
{
    if (!ctrl_valid(kind, env)) {
        return false;
    }
    c->kind = kind;
    *first = ctrl_table[kind]->init(&c->state, env);
    return true;
}

static ctrl_answer_t no_answer(void)
{
    return (ctrl_answer_t){
        .apply = false, .next = BHV_COUNT, .act = false, .action = 0u, .decided = false, .lead_changed = false,
        .iterated = false, .transition = false, .model_sequence = 0u
    };
}

void ctrl_step(ctrl_t *c, const ctrl_env_t *env, bool locked, uint32_t now_ms, ctrl_answer_t *out)
{
    *out = no_answer();
    ctrl_table[c->kind]->step(&c->state, env, locked, now_ms, out);
}

void ctrl_interval_end(ctrl_t *c, const ctrl_env_t *env, bhv_id_t ran, float f_mps, bool locked,
                       uint32_t now_ms, ctrl_answer_t *out)
{
    *out = no_answer();
    ctrl_table[c->kind]->interval_end(&c->state, env, ran, f_mps, locked, now_ms, out);
}

ctrl_counters_t ctrl_counters_of(const ctrl_t *c)
{
    return ctrl_table[c->kind]->counters(&c->state);
}
