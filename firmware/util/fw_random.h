/* Random numbers for behaviours, drawn only from the HAL's random source
 * (DESIGN.md invariant 4), so a run is a function of its seed. */
#ifndef SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H
#define SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H

#include "swarmhh/hal/hal.h"

/* Uniform in [0, 1): the top 24 bits of one HAL word, so every value is
 * exactly representable in a float. */
float fw_random_unit(const hal_t *hal);

/* Uniform in [lo, hi). */
float fw_random_range(const hal_t *hal, float lo, float hi);

#endif /* SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H */
