/* Random numbers for the firmware, drawn only from the HAL's random source
 * (DESIGN.md invariant 4), so a run is a function of its seed. Behaviours
 * get a random source (fw_rng_t), not the HAL: the robot binds it to its
 * HAL's random_u32, a test to a fake. */
#ifndef SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H
#define SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H

#include <stdint.h>

#include "swarmhh/hal/hal.h"

/* A source of uniformly distributed 32-bit words. */
typedef struct fw_rng {
    uint32_t (*next_u32)(const void *ctx);
    const void *ctx;
} fw_rng_t;

/* A source that draws from `hal`'s random_u32; valid while `hal` is. */
fw_rng_t fw_rng_from_hal(const hal_t *hal);

/* One 32-bit word. */
static inline uint32_t fw_random_u32(const fw_rng_t *rng) { return rng->next_u32(rng->ctx); }

/* Uniform in [0, 1): the top 24 bits of one word, so every value is
 * exactly representable in a float. */
float fw_random_unit(const fw_rng_t *rng);

/* Uniform in [lo, hi). */
float fw_random_range(const fw_rng_t *rng, float lo, float hi);

#endif /* SWARMHH_FIRMWARE_UTIL_FW_RANDOM_H */
