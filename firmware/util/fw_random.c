/* Uniform floats from a random source of 32-bit words (the HAL's). */
#include "util/fw_random.h"

#include <stdint.h>

#define FW_RANDOM_MANTISSA_SCALE (1.0f / 16777216.0f) /* 2^-24 */

static uint32_t hal_next_u32(const void *ctx) { return hal_random_u32((const hal_t *)ctx); }

fw_rng_t fw_rng_from_hal(const hal_t *hal)
{
    const fw_rng_t rng = { .next_u32 = hal_next_u32, .ctx = hal };
    return rng;
}

float fw_random_unit(const fw_rng_t *rng)
{
    const uint32_t word = fw_random_u32(rng);
    return (float)(word >> 8) * FW_RANDOM_MANTISSA_SCALE;
}

float fw_random_range(const fw_rng_t *rng, float lo, float hi)
{
    return lo + (hi - lo) * fw_random_unit(rng);
}
