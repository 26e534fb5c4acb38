/* Reading the IR ring (hal.h): a proximity as a distance, and the one
 * tolerance used when bearings are compared with a sector's edge. */
#ifndef SWARMHH_FIRMWARE_PERCEPTION_IR_H
#define SWARMHH_FIRMWARE_PERCEPTION_IR_H

#include "swarmhh/hal/hal.h"
#include "util/fw_math.h"

/* Bearings are multiples of HAL_IR_SPACING_RAD computed in float; a sensor
 * exactly k spacings off a direction must count as within k spacings. */
#define IR_SECTOR_EPS_RAD 1e-3f

/* Distance [m] from the body surface to what IR sensor reading `proximity`
 * sees (hal.h: linear, 0 = nothing within range, 1 = touching). */
static inline float ir_distance_m(float proximity)
{
    return (1.0f - fw_clampf(proximity, 0.0f, 1.0f)) * HAL_IR_RANGE_M;
}

#endif /* SWARMHH_FIRMWARE_PERCEPTION_IR_H */
