/* Uniform floats from the HAL's 32-bit random words. */
#include "util/fw_random.h"

#include <stdint.h>

#define FW_RANDOM_MANTISSA_SCALE (1.0f / 16777216.0f) /* 2^-24 */

float fw_random_unit(const hal_t *hal)
{
    const uint32_t word = hal_random_u32(hal);
    return (float)(word >> 8) * FW_RANDOM_MANTISSA_SCALE;
}

float fw_random_range(const hal_t *hal, float lo, float hi)
{
    return lo + (hi - lo) * fw_random_unit(hal);
}
