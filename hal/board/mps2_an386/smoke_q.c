/* The Q smoke run (smoke_controller.h): tabular Q over three heuristics
 * (§5.2), its table in the board's .noinit storage (board_q_table.h), one
 * iteration per 1 s interval. Alone on the board it has no team and no one
 * to ask, so every iteration updates Q from its own r_u at the interval's
 * end. The run must show the table learned: an update every interval,
 * N(s) counting them, and Q values moved off their initial value. */
#include "smoke_controller.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "board_q_table.h"
#include "console.h"
#include "fmt.h"
#include "hh/hh_qtable.h"

#define SMOKE_Q_SPEC "q:exploring,circling,neighbourhood"
#define SMOKE_Q_DECIMALS 4u /* Q and ε on the console */

_Static_assert(sizeof SMOKE_Q_SPEC <= SMOKE_SPEC_MAX, "main's parse buffer holds the spec");

const char *smoke_controller_spec(void) { return SMOKE_Q_SPEC; }

ctrl_storage_t smoke_controller_storage(void) { return board_q_table_storage(); }

/* What the table holds after the run. */
typedef struct smoke_q_table_view {
    uint32_t visited_states;      /* N(s) > 0 */
    uint32_t visits;              /* Σ N(s): one per update */
    uint32_t learned;             /* Q(s, h) no longer q_initial */
    uint16_t best_state;          /* argmax over learned Q(s, h) */
    uint8_t best_h;
    float best_q;
} smoke_q_table_view_t;

static smoke_q_table_view_t smoke_q_view(const hh_qtable_t *t, float q_initial)
{
    smoke_q_table_view_t v = { 0 };
    const uint8_t k = hh_qtable_count(t);
    for (uint32_t s = 0u; s < HH_QTABLE_STATES; ++s) {
        const uint16_t n = hh_qtable_visits(t, (uint16_t)s);
        v.visits += n;
        v.visited_states += n > 0u ? 1u : 0u;
        for (uint8_t h = 0u; h < k; ++h) {
            const float q = hh_qtable_q(t, (uint16_t)s, h);
            if (q == q_initial) {
                continue;
            }
            if (v.learned == 0u || q > v.best_q) {
                v.best_q = q;
                v.best_state = (uint16_t)s;
                v.best_h = h;
            }
            v.learned++;
        }
    }
    return v;
}

const char *smoke_controller_finish(const robot_t *robot, const smoke_run_t *run)
{
    if (robot->ctrl.kind != ROBOT_CTRL_Q) {
        return "the robot does not run the Q controller";
    }
    const ctrl_q_t *q = &robot->ctrl.state.q;
    const hh_qtable_t *t = &q->table;
    const ctrl_q_counters_t c = ctrl_q_counts(q);
    const uint8_t k = hh_qtable_count(t);
    const smoke_q_table_view_t v = smoke_q_view(t, robot->cfg.q.table.q_initial);

    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "q table ");
    fmt_u32(&line, (uint32_t)board_q_table_bytes());
    fmt_str(&line, " B in .noinit at ");
    fmt_hex32(&line, (uint32_t)(uintptr_t)robot->storage.values);
    fmt_str(&line, " (room for ");
    fmt_u32(&line, (uint32_t)BOARD_Q_TABLE_HEURISTICS);
    fmt_str(&line, " heuristics; ");
    fmt_u32(&line, k);
    fmt_str(&line, " use ");
    fmt_u32(&line, (uint32_t)HH_QTABLE_BYTES(k));
    fmt_str(&line, " B)");
    console_line(&line);

    fmt_init(&line);
    fmt_str(&line, "q iterations=");
    fmt_u32(&line, c.iterations);
    fmt_str(&line, " table_updates=");
    fmt_u32(&line, hh_qtable_iterations(t));
    fmt_str(&line, " visits=");
    fmt_u32(&line, v.visits);
    fmt_str(&line, " states=");
    fmt_u32(&line, v.visited_states);
    fmt_str(&line, " learned_values=");
    fmt_u32(&line, v.learned);
    fmt_str(&line, " team_updates=");
    fmt_u32(&line, c.team_updates);
    fmt_str(&line, " epsilon=");
    fmt_decimal(&line, hh_qtable_epsilon(t), SMOKE_Q_DECIMALS);
    console_line(&line);

    if (v.learned > 0u) {
        fmt_init(&line);
        fmt_str(&line, "q max Q(s=");
        fmt_u32(&line, v.best_state);
        fmt_str(&line, ", ");
        fmt_str(&line, bhv_name(robot->cfg.set.ids[v.best_h]));
        fmt_str(&line, ")=");
        fmt_decimal(&line, v.best_q, SMOKE_Q_DECIMALS);
        fmt_str(&line, " N(s)=");
        fmt_u32(&line, hh_qtable_visits(t, v.best_state));
        fmt_str(&line, " Q(s, .)=");
        for (uint8_t h = 0u; h < k; ++h) {
            fmt_str(&line, h == 0u ? "" : ",");
            fmt_decimal(&line, hh_qtable_q(t, v.best_state, h), SMOKE_Q_DECIMALS);
        }
        console_line(&line);
    }

    /* An iteration ends at every interval boundary the run crossed; the
     * first tick runs at 0 ms, the last at (ticks - 1) periods. */
    const uint32_t due = (run->ticks - 1u) * run->control_period_ms / run->interval_ms;
    if (c.iterations == 0u || hh_qtable_iterations(t) == 0u) {
        return "the Q controller did no Q updates";
    }
    if (c.iterations < due) {
        return "the Q controller made fewer Q updates than its intervals";
    }
    if (hh_qtable_iterations(t) != c.iterations || v.visits != c.iterations) {
        return "the Q table's update count and N(s) do not match the controller's iterations";
    }
    if (v.learned == 0u) {
        return "no Q value moved off its initial value: the controller learned nothing";
    }
    return NULL;
}
