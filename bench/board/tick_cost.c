/* Instructions per control tick, for each controller, on the mps2-an386
 * board image under QEMU with deterministic instruction counting. Not a
 * test: it prints figures and exits 0 (CONVENTIONS.md, benchmarks).
 *
 * How instructions are counted (bench_clock.h holds the code, which the
 * inference benchmark nn_cost.c shares). `qemu-system-arm -icount shift=0` runs the
 * guest on an instruction counter: QEMU's virtual clock advances exactly
 * 2^shift = 1 ns per guest instruction, and every device model runs on that
 * clock. SysTick (the core's own 24-bit down counter, ARMv7-M ARM B3.3),
 * clocked from the processor clock, which QEMU's mps2-an386 runs at 25 MHz,
 * therefore counts once per 40 instructions. A reading is exact at the
 * instruction that makes it (QEMU ends a translation block at a device
 * access under -icount), so a span's instructions are the counts between
 * two readings times 40, to within one count (±40 instructions) per span.
 * The image checks the scale itself before measuring: a spin loop of a
 * known 2·n instructions, timed the same way (the "calibration" line); run
 * without -icount, the virtual clock follows the host's and that line says
 * the figures are not instruction counts. (No cycle counter helps: QEMU
 * implements no DWT CYCCNT, and semihosting's SYS_ELAPSED reads the host's
 * clock.) Counts are instructions, not cycles: QEMU models no pipeline,
 * wait states or FPU latency.
 *
 * What a tick costs: one robot_step, sense to telemetry, on the board HAL.
 * The board's console echo of every wheel command is off and its radio and
 * telemetry are only counted, so no semihosting output falls inside a
 * tick; the board's sensor model (twelve IR rays cast at the pillar, in
 * floating point) does, and is measured on its own ("board HAL reads"), as
 * the part of every tick that a real robot's drivers would do instead.
 *
 * The image exits 1 if a controller could not run (a spec the grammar
 * refuses, storage it was not given), else 0, whatever the figures.
 *
 * Each controller runs BENCH_TICKS ticks from the same start (the smoke
 * world, the same seed), over the smoke images' three heuristics with a
 * 1 s interval (the Q iteration of §5.5.1; the MAB's T shortened the same
 * way), one robot at a time (DESIGN.md invariant 3). A tick is an
 * interval end when the robot's reward interval closed in it, a decision
 * when the controller's decision count rose in it (the MAB decides a reply
 * window after its interval ends; fixed never decides). */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "bench_clock.h"
#include "board_q_table.h"
#include "console.h"
#include "fmt.h"
#include "hal_board.h"
#include "robot/controller_spec.h"
#include "robot/robot.h"
#include "startup.h"

#ifndef SWARMHH_BENCH_TICKS
#define SWARMHH_BENCH_TICKS 2000 /* CMake passes its SWARMHH_BENCH_TICKS */
#endif
#define BENCH_TICKS ((uint32_t)SWARMHH_BENCH_TICKS) /* control ticks per controller */
#define BENCH_INTERVAL_MS 1000u         /* every controller's interval */
#define BENCH_SET "exploring,circling,neighbourhood"

#define BENCH_HAL_READS 100u              /* rounds of the board HAL's reads averaged */
#define BENCH_RATIO_DECIMALS 2u
#define BENCH_FIRST_COLUMN 51u            /* the spec and the per-tick figure end here */

/* The controllers compared; the first is the reference of the ratio. */
static const char *const bench_specs[] = {
    "fixed:exploring",
    "fixed:circling",
    "fixed:neighbourhood",
    "random:" BENCH_SET,
    "mab:" BENCH_SET,
    "q:" BENCH_SET,
    "q:advise:" BENCH_SET,
};
#define BENCH_SPEC_COUNT (sizeof bench_specs / sizeof bench_specs[0])
#define BENCH_SPEC_MAX 64u /* longest spec above, NUL included */

/* The span's figures: instructions summed over n ticks, and the largest. */
typedef struct bench_stat {
    uint64_t sum;
    uint32_t n;
    uint32_t max;
} bench_stat_t;

static void bench_add(bench_stat_t *s, uint32_t instructions)
{
    s->sum += instructions;
    s->n++;
    if (instructions > s->max) {
        s->max = instructions;
    }
}

static uint32_t bench_mean(const bench_stat_t *s)
{
    return s->n == 0u ? 0u : (uint32_t)((s->sum + s->n / 2u) / s->n);
}

/* One controller's run. */
typedef struct bench_result {
    bool ok;
    uint32_t init;                /* robot_init_with */
    bench_stat_t all;             /* every tick */
    bench_stat_t other;           /* ticks with neither of the below */
    bench_stat_t interval_end;    /* the reward interval closed */
    bench_stat_t decision;        /* the controller's decision count rose */
} bench_result_t;

/* `text` right-aligned in `width` columns. */
static void bench_col(fmt_line_t *line, const char *text, size_t width)
{
    size_t len = 0u;
    while (text[len] != '\0') {
        len++;
    }
    for (; len < width; ++len) {
        fmt_char(line, ' ');
    }
    fmt_str(line, text);
}

static void bench_col_u32(fmt_line_t *line, uint32_t value, size_t width)
{
    fmt_line_t cell;
    fmt_init(&cell);
    fmt_u32(&cell, value);
    bench_col(line, fmt_cstr(&cell), width);
}

/* "mean (n)" of a class of ticks, or "-" if none fell in it. */
static void bench_col_stat(fmt_line_t *line, const bench_stat_t *s, size_t width)
{
    fmt_line_t cell;
    fmt_init(&cell);
    if (s->n == 0u) {
        fmt_char(&cell, '-');
    } else {
        fmt_u32(&cell, bench_mean(s));
        fmt_str(&cell, " (");
        fmt_u32(&cell, s->n);
        fmt_char(&cell, ')');
    }
    bench_col(line, fmt_cstr(&cell), width);
}

static void bench_run(const char *spec, const ctrl_storage_t *storage, bench_result_t *out)
{
    *out = (bench_result_t){ 0 };
    hal_board_config_t board_cfg = hal_board_default_config();
    board_cfg.echo_wheels = false; /* no console work inside a tick */
    board_cfg.echo_limit = 0u;
    hal_board_t board;
    hal_board_init(&board, &board_cfg);

    robot_config_t cfg = robot_default_config();
    cfg.reward.interval_ms = BENCH_INTERVAL_MS;
    char why[BENCH_SPEC_MAX + CONTROLLER_SPEC_WHY_EXTRA];
    if (controller_spec_parse(spec, &cfg, why, sizeof why) != CONTROLLER_SPEC_OK) {
        console_str(why);
        return;
    }
    robot_t robot;
    const uint32_t t_init = bench_now();
    const bool ready = robot_init_with(&robot, &board.hal, &cfg, storage);
    out->init = bench_instructions(t_init, bench_now());
    if (!ready) {
        console_str("robot_init_with refused the controller");
        return;
    }

    for (uint32_t tick = 1u; tick <= BENCH_TICKS; ++tick) {
        const int32_t interval_before = robot.last_interval.interval;
        const uint32_t decisions_before = ctrl_counters_of(&robot.ctrl).decisions;
        const uint32_t t0 = bench_now();
        robot_step(&robot);
        const uint32_t t1 = bench_now();
        const uint32_t n = bench_instructions(t0, t1);
        const bool ended = robot.last_interval.interval != interval_before;
        const bool decided = ctrl_counters_of(&robot.ctrl).decisions != decisions_before;
        bench_add(&out->all, n);
        if (ended) {
            bench_add(&out->interval_end, n);
        }
        if (decided) {
            bench_add(&out->decision, n);
        }
        if (!ended && !decided) {
            bench_add(&out->other, n);
        }
        hal_board_advance(&board, cfg.control_period_ms);
    }
    out->ok = true;
}

/* The board HAL's reads of one tick (perception/sense.c's), at the start
 * pose, averaged over BENCH_HAL_READS rounds. */
static uint32_t bench_hal_reads(void)
{
    const hal_board_config_t board_cfg = hal_board_default_config();
    hal_board_t board;
    hal_board_init(&board, &board_cfg);
    float ir[HAL_IR_COUNT];
    float dirt[HAL_DIRT_COUNT];
    float sink = 0.0f;
    const uint32_t t0 = bench_now();
    for (uint32_t i = 0u; i < BENCH_HAL_READS; ++i) {
        hal_ir_read(&board.hal, ir);
        hal_dirt_read(&board.hal, dirt);
        const hal_position_t p = hal_gps_read(&board.hal);
        sink += ir[0] + dirt[0] + p.x_m + hal_compass_read(&board.hal);
        sink += hal_gap_read(&board.hal, HAL_GAP_FRONT) ? 1.0f : 0.0f;
        sink += hal_gap_read(&board.hal, HAL_GAP_BACK) ? 1.0f : 0.0f;
        sink += (float)hal_clock_ms(&board.hal);
    }
    const uint32_t n = bench_instructions(t0, bench_now());
    __asm__ volatile("" : : "r"(sink)); /* keep the reads */
    return (n + BENCH_HAL_READS / 2u) / BENCH_HAL_READS;
}

int main(void)
{
    bench_systick_start();

    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "swarmhh tick cost: mps2-an386, ");
    fmt_u32(&line, BENCH_TICKS);
    fmt_str(&line, " ticks of 50 ms per controller, interval ");
    fmt_u32(&line, BENCH_INTERVAL_MS);
    fmt_str(&line, " ms, instructions counted by SysTick x ");
    fmt_u32(&line, BENCH_INSTRUCTIONS_PER_COUNT);
    fmt_str(&line, " (QEMU -icount shift=0)");
    console_line(&line);

    const uint32_t expected = 2u * BENCH_CALIBRATION_LOOPS;
    const uint32_t t0 = bench_now();
    bench_spin(BENCH_CALIBRATION_LOOPS);
    const uint32_t measured = bench_instructions(t0, bench_now());
    const uint32_t off = measured > expected ? measured - expected : expected - measured;
    fmt_init(&line);
    fmt_str(&line, "calibration: a ");
    fmt_u32(&line, expected);
    fmt_str(&line, "-instruction loop measured ");
    fmt_u32(&line, measured);
    fmt_str(&line, off <= BENCH_CALIBRATION_TOLERANCE
                       ? " (OK: instruction counts)"
                       : " (WRONG SCALE: not run with -icount shift=0? the figures below are not instruction counts)");
    console_line(&line);

    fmt_init(&line);
    fmt_str(&line, "board HAL reads (IR rays, dirt, GPS, compass, gaps, clock) per tick: ");
    fmt_u32(&line, bench_hal_reads());
    fmt_str(&line, " instructions, inside every tick below");
    console_line(&line);

    const ctrl_storage_t storage = board_q_table_storage();
    console_str("controller                                 per tick  ordinary tick  interval end (n)"
                "   decision (n)   max tick       init  x fixed");
    uint32_t reference = 0u;
    bool all_ran = true;
    for (size_t i = 0u; i < BENCH_SPEC_COUNT; ++i) {
        bench_result_t r;
        bench_run(bench_specs[i], &storage, &r);
        fmt_init(&line);
        fmt_str(&line, bench_specs[i]);
        if (!r.ok) {
            fmt_str(&line, ": FAILED to run");
            console_line(&line);
            all_ran = false;
            continue;
        }
        const uint32_t mean = bench_mean(&r.all);
        if (i == 0u) {
            reference = mean;
        }
        bench_col_u32(&line, mean, line.len < BENCH_FIRST_COLUMN ? BENCH_FIRST_COLUMN - line.len : 1u);
        bench_col_u32(&line, bench_mean(&r.other), 15u);
        bench_col_stat(&line, &r.interval_end, 18u);
        bench_col_stat(&line, &r.decision, 15u);
        bench_col_u32(&line, r.all.max, 11u);
        bench_col_u32(&line, r.init, 11u);
        fmt_line_t cell;
        fmt_init(&cell);
        fmt_decimal(&cell, reference == 0u ? 0.0f : (float)mean / (float)reference, BENCH_RATIO_DECIMALS);
        bench_col(&line, fmt_cstr(&cell), 9u);
        console_line(&line);
    }

    fmt_init(&line);
    fmt_str(&line, "stack=");
    fmt_u32(&line, (uint32_t)board_stack_used_bytes());
    fmt_char(&line, '/');
    fmt_u32(&line, (uint32_t)board_stack_size_bytes());
    fmt_str(&line, " B, Q table ");
    fmt_u32(&line, (uint32_t)board_q_table_bytes());
    fmt_str(&line, " B (.noinit)");
    console_line(&line);
    return all_ran ? BOARD_EXIT_OK : BOARD_EXIT_CHECK_FAILED;
}
