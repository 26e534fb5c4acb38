/* Reading the sensor snapshot from the HAL. */
#include "perception/sense.h"

void sense_read(const hal_t *hal, sense_t *out)
{
    out->now_ms = hal_clock_ms(hal);
    hal_ir_read(hal, out->ir);
    out->gap[HAL_GAP_FRONT] = hal_gap_read(hal, HAL_GAP_FRONT);
    out->gap[HAL_GAP_BACK] = hal_gap_read(hal, HAL_GAP_BACK);
    hal_dirt_read(hal, out->dirt);
    out->position = hal_gps_read(hal);
    out->heading_rad = hal_compass_read(hal);
    out->gripper = hal_gripper_state(hal);
    out->gripper_camera = hal_gripper_camera(hal);
}

float sense_total_dirt(const sense_t *s)
{
    float total = 0.0f;
    for (unsigned i = 0; i < HAL_DIRT_COUNT; ++i) {
        total += s->dirt[i];
    }
    return total;
}
