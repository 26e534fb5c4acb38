/* The sensor snapshot: everything a robot reads from its HAL at the start
 * of a control tick, in one struct, so behaviours are pure functions of it
 * (DESIGN.md invariant 2). */
#ifndef SWARMHH_FIRMWARE_PERCEPTION_SENSE_H
#define SWARMHH_FIRMWARE_PERCEPTION_SENSE_H

#include <stdbool.h>
#include <stdint.h>

#include "swarmhh/hal/hal.h"

typedef struct sense {
    uint32_t now_ms;
    float ir[HAL_IR_COUNT];           /* proximity [0, 1] (hal.h) */
    bool gap[HAL_GAP_COUNT];
    float dirt[HAL_DIRT_COUNT];       /* dirty fraction per cone [0, 1] */
    hal_position_t position;          /* GPS [m] */
    float heading_rad;                /* compass, (-π, π] */
    hal_gripper_state_t gripper;
    hal_led_t gripper_camera;         /* LED of the robot aligned in front */
} sense_t;

/* Read every sensor once. */
void sense_read(const hal_t *hal, sense_t *out);

/* Sum of the four dirt cameras, in [0, 4] ("total detected dirt", Alg. 6). */
float sense_total_dirt(const sense_t *s);

#endif /* SWARMHH_FIRMWARE_PERCEPTION_SENSE_H */
