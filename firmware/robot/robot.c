/* The robot's control tick: sensor snapshot → gap avoidance (Alg. 5) →
 * collision avoidance (Alg. 4) → wheel speeds (Eq. 3.1, 3.2) → motors.
 * Until a heuristic is selected the command is a straight cruise. */
#include "robot/robot.h"

robot_config_t robot_default_config(void)
{
    robot_config_t cfg = {
        .drive = diff_drive_default_config(),
        .reach = target_reaching_default_config(),
        .avoid = collision_avoidance_default_config(),
        .gap = gap_avoidance_default_config(),
        .cruise_speed_mps = 0.5f,  /* Table 3.1: V_max */
        .control_period_ms = 50u,  /* 20 Hz control */
    };
    return cfg;
}

void robot_init(robot_t *robot, const hal_t *hal, const robot_config_t *cfg)
{
    robot->hal = hal;
    robot->cfg = *cfg;
    gap_avoidance_init(&robot->gap);
    robot->ticks = 0u;
    robot->last_cmd = (body_twist_t){ .v_mps = 0.0f, .omega_radps = 0.0f };
}

void robot_step(robot_t *robot)
{
    const hal_t *hal = robot->hal;
    const robot_config_t *cfg = &robot->cfg;

    float proximity[HAL_IR_COUNT];
    hal_ir_read(hal, proximity);
    const gap_sensing_t gap_sense = {
        .gap_front = hal_gap_read(hal, HAL_GAP_FRONT),
        .gap_back = hal_gap_read(hal, HAL_GAP_BACK),
        .heading_rad = hal_compass_read(hal),
        .now_ms = hal_clock_ms(hal),
    };

    const body_twist_t cruise = { .v_mps = cfg->cruise_speed_mps, .omega_radps = 0.0f };
    body_twist_t cmd;
    if (!gap_avoidance_step(&robot->gap, &cfg->gap, &cfg->reach, &cfg->drive, hal,
                            &gap_sense, cruise, &cmd)) {
        /* An on-the-spot gap turn is not disturbed by avoidance; otherwise
         * Alg. 4 shapes the command. */
        const obstacle_t nearest = collision_avoidance_nearest(proximity);
        cmd = collision_avoidance_apply(&cfg->avoid, &cfg->drive, &nearest, cmd);
    }
    cmd = diff_drive_saturate(&cfg->drive, cmd);

    const wheel_speeds_t wheels = diff_drive_wheels_from_twist(&cfg->drive, cmd);
    hal_motor_set(hal, wheels.left_radps, wheels.right_radps);

    robot->last_cmd = cmd;
    robot->ticks++;
}
