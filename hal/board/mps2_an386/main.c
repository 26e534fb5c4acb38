/* The swarmhh smoke images for QEMU mps2-an386: one robot's firmware bound
 * to the board HAL runs a fixed number of control ticks in the board's
 * little world, checks that every tick behaved and that its controller
 * (smoke_controller.h: MAB or Q, one per image) did what the run's length
 * demands, prints what happened and exits 0 ("swarmhh smoke: N ticks OK")
 * or non-zero with the reason. */
#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include "console.h"
#include "robot/controller_spec.h"
#include "fmt.h"
#include "hal_board.h"
#include "robot/robot.h"
#include "smoke_controller.h"
#include "startup.h"

#ifndef SWARMHH_SMOKE_TICKS
#define SWARMHH_SMOKE_TICKS 50 /* CMake passes its SWARMHH_SMOKE_TICKS, which tests/qemu also reads */
#endif
#define SMOKE_TICKS ((uint32_t)SWARMHH_SMOKE_TICKS) /* control ticks the run lasts */
#define SMOKE_POSE_EVERY 5u    /* ticks between pose lines */
#define SMOKE_MILLI 1000.0f    /* console prints SI values ×1000 */
#ifndef SWARMHH_SMOKE_INTERVAL_MS
#define SWARMHH_SMOKE_INTERVAL_MS 1000 /* CMake may pass another (the Q check's canary) */
#endif
/* The controller's interval in this run (the MAB's T, the Q iteration):
 * 1 s, so the short run makes decisions. */
#define SMOKE_INTERVAL_MS ((uint32_t)SWARMHH_SMOKE_INTERVAL_MS)

static void smoke_fmt_pose(fmt_line_t *line, const hal_board_t *board, const robot_t *robot)
{
    fmt_str(line, "pose x=");
    fmt_scaled(line, board->position.x_m, SMOKE_MILLI);
    fmt_str(line, " y=");
    fmt_scaled(line, board->position.y_m, SMOKE_MILLI);
    fmt_str(line, " mm heading=");
    fmt_scaled(line, board->heading_rad, SMOKE_MILLI);
    fmt_str(line, " mrad cmd v=");
    fmt_scaled(line, robot->last_cmd.v_mps, SMOKE_MILLI);
    fmt_str(line, " mm/s w=");
    fmt_scaled(line, robot->last_cmd.omega_radps, SMOKE_MILLI);
    fmt_str(line, " mrad/s clearance=");
    fmt_scaled(line, hal_board_clearance_m(board), SMOKE_MILLI);
    fmt_str(line, " mm");
}

/* Print "swarmhh smoke: FAIL at tick N: <reason>" and return the status. */
static int smoke_fail(uint32_t tick, const char *reason)
{
    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "swarmhh smoke: FAIL at tick ");
    fmt_u32(&line, tick);
    fmt_str(&line, ": ");
    fmt_str(&line, reason);
    console_line(&line);
    return BOARD_EXIT_CHECK_FAILED;
}

/* What must hold after every tick; NULL when it does, else why not. */
static const char *smoke_tick_problem(const robot_t *robot, const hal_board_t *board,
                                      uint32_t tick, uint32_t motor_calls_before)
{
    if (robot->ticks != tick) {
        return "robot.ticks does not count the ticks run";
    }
    if (board->motor_calls == motor_calls_before) {
        return "robot_step did not command the motors";
    }
    if (board->motor_nonfinite != 0u) {
        return "non-finite wheel speed commanded";
    }
    if (!isfinite(robot->last_cmd.v_mps) || !isfinite(robot->last_cmd.omega_radps)) {
        return "non-finite body twist in robot.last_cmd";
    }
    return NULL;
}

int main(void)
{
    /* The whole run lives in this frame: one board, one robot
     * (DESIGN.md invariant 3: the board build has exactly one). */
    const hal_board_config_t board_cfg = hal_board_default_config();
    hal_board_t board;
    hal_board_init(&board, &board_cfg);

    /* The image's controller (smoke_controller.h), in the grammar the
     * simulator takes (robot/controller_spec.h), with a 1 s interval, on
     * the memory the board gives it (the Q table's, or none). */
    robot_config_t robot_cfg = robot_default_config();
    robot_cfg.reward.interval_ms = SMOKE_INTERVAL_MS;
    char why[SMOKE_SPEC_MAX + CONTROLLER_SPEC_WHY_EXTRA];
    const bool spec_ok =
        controller_spec_parse(smoke_controller_spec(), &robot_cfg, why, sizeof why) == CONTROLLER_SPEC_OK;
    const ctrl_storage_t storage = smoke_controller_storage();
    robot_t robot;
    const bool robot_ready = spec_ok && robot_init_with(&robot, &board.hal, &robot_cfg, &storage);

    fmt_line_t line;
    fmt_init(&line);
    fmt_str(&line, "swarmhh smoke: mps2-an386, robot ");
    fmt_u32(&line, board_cfg.robot_id);
    fmt_str(&line, ", ");
    fmt_u32(&line, SMOKE_TICKS);
    fmt_str(&line, " ticks of ");
    fmt_u32(&line, robot_cfg.control_period_ms);
    fmt_str(&line, " ms, obstacle at x=");
    fmt_scaled(&line, board_cfg.obstacle.centre.x_m, SMOKE_MILLI);
    fmt_str(&line, " y=");
    fmt_scaled(&line, board_cfg.obstacle.centre.y_m, SMOKE_MILLI);
    fmt_str(&line, " r=");
    fmt_scaled(&line, board_cfg.obstacle.radius_m, SMOKE_MILLI);
    fmt_str(&line, " mm");
    console_line(&line);

    if (!spec_ok) {
        return smoke_fail(0u, why);
    }
    if (!robot_ready) {
        return smoke_fail(0u, "robot_init_with refused the controller (a heuristic, or its storage)");
    }

    /* The controller as text, written back from the configuration. */
    char controller[CONTROLLER_SPEC_TEXT_MAX];
    fmt_init(&line);
    fmt_str(&line, "controller: ");
    fmt_str(&line, controller_spec_format(&robot_cfg, controller, sizeof controller) ? controller : "(no spec)");
    console_line(&line);
    if (robot_cfg.control_period_ms == 0u) {
        return smoke_fail(0u, "control_period_ms is 0: time would not advance");
    }

    float max_turn_radps = 0.0f; /* largest |ω| commanded: avoidance at work */
    for (uint32_t tick = 1u; tick <= SMOKE_TICKS; ++tick) {
        const uint32_t motor_calls_before = board.motor_calls;
        robot_step(&robot);
        const char *problem = smoke_tick_problem(&robot, &board, tick, motor_calls_before);
        if (problem != NULL) {
            return smoke_fail(tick, problem);
        }
        const float turn = fabsf(robot.last_cmd.omega_radps);
        if (turn > max_turn_radps) {
            max_turn_radps = turn;
        }

        hal_board_advance(&board, robot_cfg.control_period_ms);
        if (hal_board_clearance_m(&board) <= 0.0f) {
            return smoke_fail(tick, "the robot drove into the obstacle (collision avoidance, Alg. 4)");
        }

        if (tick % SMOKE_POSE_EVERY == 0u) {
            fmt_init(&line);
            fmt_str(&line, "tick ");
            fmt_u32(&line, tick);
            fmt_char(&line, ' ');
            smoke_fmt_pose(&line, &board, &robot);
            console_line(&line);
        }
    }

    fmt_init(&line);
    fmt_str(&line, "summary motor_calls=");
    fmt_u32(&line, board.motor_calls);
    fmt_str(&line, " clamped=");
    fmt_u32(&line, board.motor_clamped);
    fmt_str(&line, " radio_hh=");
    fmt_u32(&line, board.radio_frames[HAL_RADIO_HH]);
    fmt_str(&line, " radio_control=");
    fmt_u32(&line, board.radio_frames[HAL_RADIO_CONTROL]);
    fmt_str(&line, " radio_rejected=");
    fmt_u32(&line, board.radio_rejected);
    fmt_str(&line, " decisions=");
    fmt_u32(&line, ctrl_counters_of(&robot.ctrl).decisions);
    fmt_str(&line, " telemetry=");
    fmt_u32(&line, board.telemetry_messages);
    fmt_str(&line, " clock=");
    fmt_u32(&line, board.now_ms);
    fmt_str(&line, " ms");
    console_line(&line);

    fmt_init(&line);
    fmt_str(&line, "summary min_clearance=");
    fmt_scaled(&line, board.min_clearance_m, SMOKE_MILLI);
    fmt_str(&line, " mm max_turn=");
    fmt_scaled(&line, max_turn_radps, SMOKE_MILLI);
    fmt_str(&line, " mrad/s stack=");
    fmt_u32(&line, (uint32_t)board_stack_used_bytes());
    fmt_char(&line, '/');
    fmt_u32(&line, (uint32_t)board_stack_size_bytes());
    fmt_str(&line, " B (robot_t ");
    fmt_u32(&line, (uint32_t)sizeof robot);
    fmt_str(&line, " B, hal_board_t ");
    fmt_u32(&line, (uint32_t)sizeof board);
    fmt_str(&line, " B)");
    console_line(&line);

    const smoke_run_t run = {
        .ticks = SMOKE_TICKS,
        .control_period_ms = robot_cfg.control_period_ms,
        .interval_ms = robot_cfg.reward.interval_ms,
    };
    const char *controller_problem = smoke_controller_finish(&robot, &run);
    if (controller_problem != NULL) {
        return smoke_fail(SMOKE_TICKS, controller_problem);
    }
    if (board.radio_rejected != 0u) {
        return smoke_fail(SMOKE_TICKS, "the firmware made radio calls with invalid arguments");
    }
    if (board_stack_used_bytes() >= board_stack_size_bytes()) {
        return smoke_fail(SMOKE_TICKS, "the main stack reserve was exhausted");
    }

    fmt_init(&line);
    fmt_str(&line, "swarmhh smoke: ");
    fmt_u32(&line, SMOKE_TICKS);
    fmt_str(&line, " ticks OK");
    console_line(&line);
    return BOARD_EXIT_OK;
}
