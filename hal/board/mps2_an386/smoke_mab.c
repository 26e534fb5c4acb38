/* The MAB smoke run (smoke_controller.h): the bandit (§4.2) over three
 * heuristics; alone on the board, each decision proposes on the
 * hyper-heuristic radio, waits out its reply window and decides by itself. */
#include "smoke_controller.h"

#include <stddef.h>

#define SMOKE_MAB_SPEC "mab:exploring,circling,neighbourhood"
#define SMOKE_MAB_DECIDE_MS 500u /* a lone decision takes one 256 ms reply window, within this */

_Static_assert(sizeof SMOKE_MAB_SPEC <= SMOKE_SPEC_MAX, "main's parse buffer holds the spec");

const char *smoke_controller_spec(void) { return SMOKE_MAB_SPEC; }

ctrl_storage_t smoke_controller_storage(void) { return (ctrl_storage_t){ 0 }; }

const char *smoke_controller_finish(const robot_t *robot, const smoke_run_t *run)
{
    const uint32_t run_ms = run->ticks * run->control_period_ms;
    const uint32_t due = run_ms > SMOKE_MAB_DECIDE_MS ? (run_ms - SMOKE_MAB_DECIDE_MS) / run->interval_ms : 0u;
    if (ctrl_counters_of(&robot->ctrl).decisions < due) {
        return "the MAB controller made fewer decisions than its intervals";
    }
    return NULL;
}
