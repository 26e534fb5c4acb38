/* The HAL for the mps2-an386 QEMU board: a robot alone in a small, fixed
 * world. Sensors read plausible values computed from a pose that the board
 * integrates from the commanded wheel speeds (so the firmware's commands
 * visibly change what it senses next tick); actuators and the radio record
 * what they are given and echo it over semihosting.
 *
 * The world: one cylindrical obstacle (DESIGN.md: radius 0.67 m) placed
 * ahead-left of the start pose, within R_avoid, so collision avoidance
 * (Alg. 4) acts from the first tick; no gaps; fixed dirt in each camera
 * cone; no other robot, so nothing is ever received and no neighbour is
 * ever aligned with the gripper.
 *
 * Time is a deterministic counter the main loop advances by one control
 * period per tick (hal_board_advance), not SysTick, so a run is a pure
 * function of the configuration and seed (DESIGN.md invariant 4). */
#ifndef SWARMHH_BOARD_MPS2_AN386_HAL_BOARD_H
#define SWARMHH_BOARD_MPS2_AN386_HAL_BOARD_H

#include <stdbool.h>
#include <stdint.h>

#include "swarmhh/hal/hal.h"

typedef struct hal_board_obstacle {
    hal_position_t centre; /* world frame [m] */
    float radius_m;
} hal_board_obstacle_t;

typedef struct hal_board_config {
    uint16_t robot_id;
    uint32_t random_seed;       /* xorshift32 state; 0 is replaced by 1 */

    float body_radius_m;        /* Table 3.1: HAL_BODY_RADIUS_M */
    float wheel_base_m;         /* Table 3.1: L, HAL_WHEEL_BASE_M */
    float wheel_radius_m;       /* Table 3.1: R, HAL_WHEEL_RADIUS_M */
    float wheel_limit_radps;    /* hal.h motor_set: HAL_WHEEL_MAX_RADPS = V_max / R */

    hal_position_t start_position; /* world frame [m] */
    float start_heading_rad;
    hal_board_obstacle_t obstacle;
    float dirt[HAL_DIRT_COUNT]; /* fixed dirty fraction seen by each camera */

    /* The swarm's radio key (hal.h radio_key): the default configuration's
     * comes from the build's SWARMHH_BOARD_RADIO_KEY (32 hex digits; empty,
     * the default: no key, v1 frames). */
    bool radio_key_set;
    uint8_t radio_key[HAL_RADIO_KEY_SIZE];

    uint32_t echo_limit;        /* radio and telemetry frames echoed each, then only counted */
    bool echo_wheels;           /* print every motor_set ("tick N wheels L=.. R=.. mrad/s"); off:
                                 * only counted (a benchmark's ticks then hold no console work) */
} hal_board_config_t;

/* The board's whole state: one instance, in main's stack frame. */
typedef struct hal_board {
    hal_t hal;                  /* bound to this board by hal_board_init */
    hal_board_config_t cfg;

    uint32_t now_ms;            /* hal clock_ms */
    uint32_t tick;              /* control period in progress, from 1 */
    uint32_t random_state;      /* xorshift32 */

    hal_position_t position;    /* integrated pose, world frame */
    float heading_rad;          /* (-π, π], CCW from +x */
    float left_radps;           /* wheel speeds held since the last motor_set, after clamping */
    float right_radps;
    float min_clearance_m;      /* closest the body surface came to the obstacle's */

    hal_led_t led;
    uint32_t motor_calls;
    uint32_t motor_clamped;     /* commands beyond the motor limit */
    uint32_t motor_nonfinite;   /* NaN or infinite commands (the wheels were stopped) */
    uint32_t radio_frames[HAL_RADIO_CHANNEL_COUNT];
    uint32_t radio_bytes;
    uint32_t radio_rejected;    /* sends or receives with arguments out of range */
    uint32_t telemetry_messages;
    uint32_t telemetry_bytes;
    uint32_t gripper_attempts;
} hal_board_t;

/* The smoke-test world described above, with the robot's Table 3.1 body. */
hal_board_config_t hal_board_default_config(void);

/* Reset `board` to `cfg` and bind board->hal to it. */
void hal_board_init(hal_board_t *board, const hal_board_config_t *cfg);

/* End the current control period: move the robot for dt_ms with the held
 * wheel speeds (Eq. 3.1, 3.2 inverted, midpoint heading), advance the clock
 * and the tick, and track the clearance. */
void hal_board_advance(hal_board_t *board, uint32_t dt_ms);

/* Distance between the body surface and the obstacle surface [m];
 * negative while they overlap. */
float hal_board_clearance_m(const hal_board_t *board);

#endif /* SWARMHH_BOARD_MPS2_AN386_HAL_BOARD_H */
